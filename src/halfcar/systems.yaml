# The suspension systems: one row each, the one source of truth for the
# library, the pipeline's wildcards, the figures, the ledger and the register.
#
#   id          file slug and key in every table
#   label       how tables and figures name it
#   plant       passive | slow_active | fully_active   (halfcar.models)
#   wheelbase   none | pade | exact: wheelbase preview (front-rear correlation)
#               none:  designed for independent front and rear inputs (eq 59-61)
#               pade:  the rear input is modelled as the Padé-delayed front one (eq 62-72)
#               exact: no delay model; the rear white noise is previewed over
#                      tau + t_p from the front road (the optimal finite-preview law)
#   pade_order  order of the Padé delay model (pade only; default: the reading pade_order, 2 as eq 65)
#   look_ahead  true: look-ahead preview of the road ahead over t_p (eq 83)
#   colour, linestyle   how figures draw it
#   figures     the figures (workflow/figures.yaml ids) that show it
#
# A new variant is one row here: it appears in rms_v20.csv and in every figure it names.

- {id: passive, label: Passive, plant: passive, wheelbase: none, look_ahead: false, colour: "#000000", linestyle: "-", figures: [fig4, fig6, fig7, fig9, exact_speed]}

- {id: sa_ic, label: SA+IC, plant: slow_active, wheelbase: none, look_ahead: false, colour: "#1f77b4", linestyle: "--", figures: [fig4, fig5, fig6, fig7, fig9_table, exact_speed]}
- {id: sa_ic_cr, label: SA+IC+Cr, plant: slow_active, wheelbase: pade, look_ahead: false, colour: "#2ca02c", linestyle: "-", figures: [fig5, fig6, fig7, exact_speed]}
- {id: sa_ic_la, label: SA+IC+LA, plant: slow_active, wheelbase: none, look_ahead: true, colour: "#ff7f0e", linestyle: "-.", figures: [fig7]}
- {id: sa_ic_cr_la, label: SA+IC+Cr+LA, plant: slow_active, wheelbase: pade, look_ahead: true, colour: "#d62728", linestyle: "-", figures: [fig5, fig7, fig8, fig9, exact_time]}

- {id: fa_ic, label: FA+IC, plant: fully_active, wheelbase: none, look_ahead: false, colour: "#9467bd", linestyle: "--", figures: [fig4, fig5, fig6, fig9_table, exact_speed]}
- {id: fa_ic_cr, label: FA+IC+Cr, plant: fully_active, wheelbase: pade, look_ahead: false, colour: "#8c564b", linestyle: "-", figures: [fig5, fig6, exact_speed]}
- {id: fa_ic_la, label: FA+IC+LA, plant: fully_active, wheelbase: none, look_ahead: true, colour: "#e377c2", linestyle: "-.", figures: []}
- {id: fa_ic_cr_la, label: FA+IC+Cr+LA, plant: fully_active, wheelbase: pade, look_ahead: true, colour: "#17becf", linestyle: "-", figures: [fig5, fig9, exact_time]}

# Beyond the paper: wheelbase preview with the exact delay.
- {id: sa_ic_crx, label: SA+IC+Crx, plant: slow_active, wheelbase: exact, look_ahead: false, colour: "#2ca02c", linestyle: ":", figures: [exact_speed]}
- {id: sa_ic_crx_la, label: SA+IC+Crx+LA, plant: slow_active, wheelbase: exact, look_ahead: true, colour: "#d62728", linestyle: ":", figures: [exact_time]}
- {id: fa_ic_crx, label: FA+IC+Crx, plant: fully_active, wheelbase: exact, look_ahead: false, colour: "#8c564b", linestyle: ":", figures: [exact_speed]}
- {id: fa_ic_crx_la, label: FA+IC+Crx+LA, plant: fully_active, wheelbase: exact, look_ahead: true, colour: "#17becf", linestyle: ":", figures: [exact_time]}
