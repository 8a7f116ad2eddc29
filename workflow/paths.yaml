# Every file the pipeline writes, declared once: key: path. The rules and the figure table name files by
# these keys only (halfcar.glue.dag.Plan.path); no script builds a path.
#
#   {tables} {figures} {report} {derived}   the run's layout: the paper run writes report/tables, figures,
#                                           report and data/derived; a named run the same under its own
#                                           report/runs/<run>/ and data/derived/runs/<run>/
#   {v}                                     the nominal speed (m/s) as in rms_v20.csv
#   {system} {study} {chunk} {name}         a system id, a study name, a chunk number, a figure file
#
# Every table under {tables} is described, column by column, in the data dictionary (workflow/tables.yaml).

# rule passive
preflight: "{derived}/preflight.json"
table4: "{tables}/table4_passive_modes.csv"
table4_md: "{tables}/table4_passive_modes.md"
shapes: "{tables}/table4_mode_shapes.csv"
table4_compare: "{tables}/table4_compare.csv"
table5: "{tables}/table5_passive_rms.csv"
table5_md: "{tables}/table5_passive_rms.md"
table5_compare: "{tables}/table5_compare.csv"
passive_psd: "{derived}/spectra/passive_psd.npz"
cross_check: "{tables}/passive_cross_check.csv"
# rule road
road_psd: "{derived}/spectra/road_psd.csv"
road: "{tables}/road.csv"
# rule paper_car (named runs only): the paper's car on the run's road, and the road's own effect
paper_table4: "{tables}/paper_car_table4.csv"
paper_table5: "{tables}/paper_car_table5.csv"
paper_rms: "{tables}/paper_car_rms_v{v}.csv"
paper_claims: "{tables}/paper_car_claims.csv"
road_effect: "{tables}/road_effect.csv"
# rule nominal
rms: "{tables}/rms_v{v}.csv"
rms_md: "{tables}/rms_v{v}.md"
psd_nominal: "{derived}/spectra/psd_v{v}.npz"
eigenvalues: "{tables}/closed_loop_eigenvalues.csv"
design_checks: "{tables}/design_checks.csv"
exact_preview: "{tables}/exact_preview_v{v}.csv"
pade_order: "{tables}/pade_order_v{v}.csv"
actuator_cost: "{tables}/actuator_cost_v{v}.csv"
# rules speed_sweep(s), preview_sweep(s): one file per swept system
speed_sweeps: "{derived}/sweeps/speed_{system}.csv"
preview_sweeps: "{derived}/sweeps/preview_{system}.csv"
# rule simulate
bump_histories: "{derived}/sim/bump_histories.csv"
bump_peaks: "{tables}/bump_peaks.csv"
bump_integrator: "{tables}/bump_integrator_check.csv"
# rule calibration
rho_search: "{tables}/rho_r_search.csv"
calibration_check: "{tables}/calibration_check.csv"
calibration_rows: "{tables}/calibration_rows.csv"
# rule report (the ledger and the register, written first)
claims: "{tables}/claims.csv"
statements: "{tables}/statements.csv"
claims_md: "{tables}/claims.md"
ambiguities: "{tables}/ambiguities.csv"
ambiguities_md: "{tables}/ambiguities.md"
hpa_readings: "{tables}/hpa_readings.csv"
sensitivity: "{tables}/sensitivity.csv"
diagnosis: "{tables}/diagnosis.csv"
rho_r_profile: "{tables}/rho_r_profile.csv"
rho_r_joint: "{tables}/rho_r_joint.csv"
diagnosis_readings: "{tables}/diagnosis_readings.csv"
# rule monte_carlo
monte_carlo: "{tables}/monte_carlo_v{v}.csv"
monte_carlo_replicates: "{tables}/monte_carlo_replicates_v{v}.csv"
monte_carlo_coverage: "{tables}/monte_carlo_coverage_v{v}.csv"
actuator_mc: "{tables}/actuator_monte_carlo_v{v}.csv"
# rule passive (ISO 2631-1 Wk at the one-third-octave centres)
iso2631_wk: "{tables}/iso2631_wk.csv"
# rule fair_comparison (the paper run, from the weights study's snapshot)
pareto: "{tables}/pareto_v{v}.csv"
pareto_points: "{tables}/pareto_points_v{v}.csv"
pareto_convergence: "{tables}/pareto_convergence_v{v}.csv"
pareto_resolution: "{tables}/pareto_resolution_v{v}.csv"
pareto_fronts: "{tables}/pareto_fronts_v{v}.csv"
fair_comparison: "{tables}/fair_comparison_v{v}.csv"
# rules figure_<id>: one PNG and one PDF per row of workflow/figures.yaml
figure_png: "{figures}/{name}.png"
figure_pdf: "{figures}/{name}.pdf"
# rules report, pdf
report_md: "{report}/report.md"
report_tex: "{report}/report.tex"
report_pdf: "{report}/report.pdf"
provenance: "{report}/provenance.json"
datapackage: "{tables}/datapackage.json"
# rules study_chunk (populations of cars, the reading search), fronts_chunk (weights studies): a study's chunks
study_verdicts: "{derived}/studies/{study}/chunk_{chunk}_verdicts.csv"
study_designs: "{derived}/studies/{study}/chunk_{chunk}_designs.csv"
study_cars: "{derived}/studies/{study}/chunk_{chunk}_cars.csv"
# rule study_<name>: a study's results in report/studies/<name>/, by output name: study.* for every study, then
# <kind>.* for its kind (halfcar.glue.studies.STUDY_KINDS: cars, readings or weights)
study.md: "report/studies/{study}/report.md"
study.provenance: "report/studies/{study}/provenance.json"
cars.robustness: "report/studies/{study}/claims_robustness.csv"
cars.cars: "report/studies/{study}/cars.csv"
cars.distributions: "report/studies/{study}/distributions.csv"
cars.convergence: "report/studies/{study}/convergence.csv"
cars.png: "report/studies/{study}/fractions.png"
cars.pdf: "report/studies/{study}/fractions.pdf"
cars.dist_png: "report/studies/{study}/distributions.png"
cars.dist_pdf: "report/studies/{study}/distributions.pdf"
readings.diagnosis: "report/studies/{study}/diagnosis.csv"
readings.effects: "report/studies/{study}/diagnosis_readings.csv"
readings.profile: "report/studies/{study}/rho_r_profile.csv"
readings.joint: "report/studies/{study}/rho_r_joint.csv"
readings.variants: "report/studies/{study}/variants.csv"
readings.verdicts: "report/studies/{study}/verdicts.csv"
readings.png: "report/studies/{study}/rho_r_profile.png"
readings.pdf: "report/studies/{study}/rho_r_profile.pdf"
weights.pareto: "report/studies/{study}/pareto_v{v}.csv"
weights.points: "report/studies/{study}/points_v{v}.csv"
weights.designs: "report/studies/{study}/designs.csv"
weights.convergence: "report/studies/{study}/convergence.csv"
weights.resolution: "report/studies/{study}/resolution.csv"
weights.png: "report/studies/{study}/fronts.png"
weights.pdf: "report/studies/{study}/fronts.pdf"
# every rule's log
logs: "{derived}/logs"
