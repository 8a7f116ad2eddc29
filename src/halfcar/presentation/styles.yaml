# How figures draw each system of the systems table (src/halfcar/model/systems.yaml): presentation only.
# A colour or line style edit reruns the figures and the report, no computation. A system
# without a row here is drawn in grey, dashed.
#   id: the system; colour: "#rrggbb"; linestyle: one of "-", "--", "-.", ":"

- {id: passive, colour: "#000000", linestyle: "-"}
- {id: sa_ic, colour: "#1f77b4", linestyle: "--"}
- {id: sa_ic_cr, colour: "#2ca02c", linestyle: "-"}
- {id: sa_ic_la, colour: "#ff7f0e", linestyle: "-."}
- {id: sa_ic_cr_la, colour: "#d62728", linestyle: "-"}
- {id: fa_ic, colour: "#9467bd", linestyle: "--"}
- {id: fa_ic_cr, colour: "#8c564b", linestyle: "-"}
- {id: fa_ic_la, colour: "#e377c2", linestyle: "-."}
- {id: fa_ic_cr_la, colour: "#17becf", linestyle: "-"}
- {id: sa_ic_crx, colour: "#2ca02c", linestyle: ":"}
- {id: sa_ic_crx_la, colour: "#d62728", linestyle: ":"}
- {id: fa_ic_crx, colour: "#8c564b", linestyle: ":"}
- {id: fa_ic_crx_la, colour: "#17becf", linestyle: ":"}
