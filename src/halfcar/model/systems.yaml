# The suspension systems: one row each, the one source of truth for the
# library, the pipeline's wildcards, the figures, the ledger and the register.
#
#   id          file slug and key in every table
#   label       how tables and figures name it
#   plant       passive | slow_active | fully_active   (halfcar.model.models)
#   wheelbase   none | pade | exact: wheelbase preview (front-rear correlation)
#               none:  designed for independent front and rear inputs (eq 59-61)
#               pade:  the rear input is modelled as the Padé-delayed front one (eq 62-72)
#               exact: no delay model; the rear white noise is previewed over
#                      tau + t_p from the front road (the optimal finite-preview law)
#   pade_order  order of the Padé delay model (pade only; default: the reading pade_order, 2 as eq 65)
#   look_ahead  true: look-ahead preview of the road ahead over t_p (eq 83)
#
# How figures draw a system, and which figures show it, is presentation:
# src/halfcar/presentation/styles.yaml and workflow/figures.yaml.
# A new variant is one row here: it appears in rms_v20.csv and every table.

- {id: passive, label: Passive, plant: passive, wheelbase: none, look_ahead: false}

- {id: sa_ic, label: SA+IC, plant: slow_active, wheelbase: none, look_ahead: false}
- {id: sa_ic_cr, label: SA+IC+Cr, plant: slow_active, wheelbase: pade, look_ahead: false}
- {id: sa_ic_la, label: SA+IC+LA, plant: slow_active, wheelbase: none, look_ahead: true}
- {id: sa_ic_cr_la, label: SA+IC+Cr+LA, plant: slow_active, wheelbase: pade, look_ahead: true}

- {id: fa_ic, label: FA+IC, plant: fully_active, wheelbase: none, look_ahead: false}
- {id: fa_ic_cr, label: FA+IC+Cr, plant: fully_active, wheelbase: pade, look_ahead: false}
- {id: fa_ic_la, label: FA+IC+LA, plant: fully_active, wheelbase: none, look_ahead: true}
- {id: fa_ic_cr_la, label: FA+IC+Cr+LA, plant: fully_active, wheelbase: pade, look_ahead: true}

# Beyond the paper: wheelbase preview with the exact delay.
- {id: sa_ic_crx, label: SA+IC+Crx, plant: slow_active, wheelbase: exact, look_ahead: false}
- {id: sa_ic_crx_la, label: SA+IC+Crx+LA, plant: slow_active, wheelbase: exact, look_ahead: true}
- {id: fa_ic_crx, label: FA+IC+Crx, plant: fully_active, wheelbase: exact, look_ahead: false}
- {id: fa_ic_crx_la, label: FA+IC+Crx+LA, plant: fully_active, wheelbase: exact, look_ahead: true}
