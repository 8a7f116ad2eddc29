# Figures as data: one row per figure. A new figure is a row here, its
# plotting function (halfcar/presentation/figures.py, registered by name) and
# its caption (workflow/report/<file>.rst); it then appears in snakemake
# --report and in both report formats, in its section.
#
#   id        the figure's name
#   file      figures/<file>.png and .pdf (paths figure_png, figure_pdf of workflow/paths.yaml)
#   function  a name registered in halfcar.presentation.figures.FIGURES
#   inputs    table keys of workflow/paths.yaml; sweeps are read for the figure's own systems
#   systems   optional: the systems it shows (ids of src/halfcar/model/systems.yaml, drawn in that table's
#             order), or all; none by default. Colours and line styles: src/halfcar/presentation/styles.yaml
#   params    passed to the function; "{speed}" etc. in a title take the run settings
#   section   where the report shows it
#   runs      optional: named draws it in named runs only (report/runs/<run>/), paper in the paper run only (when
#             the tracked snapshots it reads are there), all (the default) in every run

- id: fig_passive_psd
  file: fig_passive_psd
  function: passive_psd
  inputs: [passive_psd]
  section: table5
  params: {title: "Passive half car: output PSDs at {speed:g} m/s, exact wheelbase delay against independent front and rear inputs"}
- id: road_psd
  file: fig_road_psd
  function: road_psd
  inputs: [road_psd, road]
  section: table5
  runs: named
  params: {title: "The road of this run at {speed:g} m/s: the paper's first-order filter against ISO 8608's straight line of the same $G_d(n_0)$"}
- id: fig4
  file: fig4_psd_passive_active
  function: psd_panels
  inputs: [psd_nominal]
  section: fig45
  systems: [passive, sa_ic, fa_ic]
  params: {criteria: [FTD, FSD, HPA], title: "Fig 4: passive, slow-active and fully active PSDs at {speed:g} m/s (rows: evaluation modes)"}
- id: fig5
  file: fig5_rms_improvements
  function: improvement_bars
  inputs: [rms]
  section: fig45
  systems: [sa_ic, sa_ic_cr, sa_ic_cr_la, fa_ic, fa_ic_cr, fa_ic_cr_la]
  params: {title: "Fig 5: RMS improvement of active systems over passive, {band}, at {speed:g} m/s"}
- id: fig6
  file: fig6_rsd_vs_speed
  function: improvement_vs_speed
  inputs: [speed_sweeps]
  section: fig6
  systems: [passive, sa_ic, sa_ic_cr, fa_ic, fa_ic_cr]
  params: {criterion: RSD, shade: [[7, 10]], marks: [17], title: "Fig 6: rear suspension deflection against speed, wheelbase preview (shaded 7-10 m/s, dotted 17 m/s)"}
- id: fig7
  file: fig7_psd_preview
  function: psd_panels
  inputs: [psd_nominal]
  section: fig78
  systems: [passive, sa_ic, sa_ic_cr, sa_ic_la, sa_ic_cr_la]
  params: {criteria: [RTD, RSD, HPA], title: "Fig 7: slow-active with preview at {speed:g} m/s, $t_p$ = {preview_time:g} s (rows: evaluation modes)"}
- id: fig8
  file: fig8_improvement_vs_preview_time
  function: improvement_vs_preview
  inputs: [preview_sweeps, rms]
  section: fig78
  systems: [sa_ic_cr_la]
  params: {title: "Fig 8: SA+IC+Cr+LA against preview time at {speed:g} m/s (solid: paper, dashed: Padé road, dotted: exact delay)"}
- id: fig9
  file: fig9_bump_response
  function: bump_histories
  inputs: [bump_histories]
  section: fig9
  systems: [passive, sa_ic_cr_la, fa_ic_cr_la]
  params: {t_max: 3.0, title: "Fig 9: sine bump at {bump_speed:g} m/s, $t_p$ = {bump_preview_time:g} s (first 3 s of the run)"}
- id: exact_speed
  file: fig_exact_preview_speed
  function: improvement_vs_speed
  inputs: [speed_sweeps]
  section: beyond
  systems: [passive, sa_ic, sa_ic_cr, fa_ic, fa_ic_cr, sa_ic_crx, fa_ic_crx]
  params: {criterion: RSD, modes: [pade, exact], title: "Beyond the paper: RSD against speed, Padé (Cr, solid) and exact-delay (Crx, dotted) wheelbase preview"}
- id: exact_time
  file: fig_exact_preview_time
  function: improvement_vs_preview
  inputs: [preview_sweeps, rms]
  section: beyond
  systems: [sa_ic_cr_la, fa_ic_cr_la, sa_ic_crx_la, fa_ic_crx_la]
  params: {modes: [pade, exact], title: "Beyond the paper: combined preview against preview time, Padé (solid) and exact-delay (dotted) wheelbase preview"}
- id: pade_order
  file: fig_pade_order
  function: pade_order
  inputs: [pade_order]
  section: beyond
  params: {title: "Beyond the paper: RMS on the exact-delay road of the Padé designs of order 1-6, relative to the exact-delay design (dotted), {speed:g} m/s"}
- id: monte_carlo
  file: fig_monte_carlo
  function: monte_carlo
  inputs: [monte_carlo]
  section: beyond
  systems: all
  params: {title: "Beyond the paper: time-domain Monte Carlo RMS of two simulation routes against the frequency-domain RMS (exact road, {speed:g} m/s), pooled intervals at confidence {confidence}"}
- id: actuators
  file: fig_actuator_cost
  function: actuator_cost
  inputs: [actuator_cost]
  section: beyond
  systems: all
  params: {title: "Beyond the paper: what the actuators cost at {speed:g} m/s on the exact-delay road (covariance)"}
- id: fronts
  file: fig_fronts
  function: fronts
  inputs: [pareto_fronts, pareto_points]
  section: fair
  runs: paper
  systems: all
  params: {title: "The fair comparison: trade-off fronts of the weights study, {speed:g} m/s, exact-delay road"}
