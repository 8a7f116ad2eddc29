"""Draw one figure (the rule name says which) from the generated tables."""
import pandas as pd

from halfcar import plotting
from halfcar.io import save_figure
from halfcar.pipeline import job

SA_PREVIEW = ["passive", "sa_ic", "sa_ic_cr", "sa_ic_la", "sa_ic_cr_la"]
FIG5_SYSTEMS = ["sa_ic", "sa_ic_cr", "sa_ic_cr_la", "fa_ic", "fa_ic_cr", "fa_ic_cr_la"]


def main(sm, log):
    name = sm.rule
    if name == "fig_passive_psd":
        fig = plotting.passive_psd(pd.read_csv(sm.input.psd), sm.params.speed)
    elif name == "fig4_psd_passive_active":
        fig = plotting.psd_panels(pd.read_csv(sm.input.psd), ["passive", "sa_ic", "fa_ic"], ["FTD", "FSD", "HPA"], ["paper", "exact"],
                                  f"Fig 4: passive, slow-active and fully active PSDs at {sm.params.speed:g} m/s")
    elif name == "fig5_rms_improvements":
        fig = plotting.improvement_bars(pd.read_csv(sm.input.rms), FIG5_SYSTEMS)
    elif name == "fig6_rsd_vs_speed":
        sweeps = pd.concat([pd.read_csv(p) for p in sm.input.sweeps], ignore_index=True)
        fig = plotting.rsd_vs_speed(sweeps, ["sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr"])
    elif name == "fig7_psd_preview":
        fig = plotting.psd_panels(pd.read_csv(sm.input.psd), SA_PREVIEW, ["RTD", "RSD", "HPA"], ["paper", "exact"],
                                  f"Fig 7: slow-active with preview at {sm.params.speed:g} m/s, t_p = {sm.params.preview_time:g} s")
    elif name == "fig8_improvement_vs_preview_time":
        rms = pd.read_csv(sm.input.rms)
        fig = plotting.improvement_vs_preview(pd.read_csv(sm.input.sweep), rms[rms["system"] == "sa_ic"])
    elif name == "fig9_bump_response":
        fig = plotting.bump_histories(pd.read_csv(sm.input.histories), ["passive", "sa_ic_cr_la", "fa_ic_cr_la"],
                                      sm.params.bump_speed, sm.params.bump_preview_time)
    else:
        raise ValueError(f"no figure for rule {name}")
    save_figure(fig, list(sm.output))
    log.info("wrote %s", list(sm.output))


job(snakemake, main)  # noqa: F821
