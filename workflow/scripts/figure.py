"""Draw one figure of the figure table (workflow/figures.yaml) from its input tables."""
import pandas as pd

from halfcar.glue.dag import Plan
from halfcar.glue.io import save_figure
from halfcar.glue.job import job
from halfcar.presentation.figures import FIGURES


def main(sm, log):
    plan = Plan(sm.config)
    fig_row = plan.figure_by_file(sm.wildcards.name)
    data = {}
    for key in fig_row.inputs:
        paths = plan.data(key, fig_row)
        data[key] = pd.concat([pd.read_csv(p) for p in paths], ignore_index=True) if len(paths) > 1 else pd.read_csv(paths[0])
    s = sm.params.settings
    params = {**s, "band": f"{s['band_hz'][0]:g}-{s['band_hz'][1]:g} Hz", "confidence": f"{100 * s['confidence']:g} %",
              **fig_row.params, "_table": plan.systems}
    systems = [plan.systems[sid] for sid in plan.figure_systems[fig_row.id]]
    fig = FIGURES[fig_row.function](data, systems, params)
    save_figure(fig, [sm.output.png, sm.output.pdf])
    log.info("wrote %s", list(sm.output))


job(snakemake, main)  # noqa: F821
