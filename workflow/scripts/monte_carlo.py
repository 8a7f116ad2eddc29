"""Time-domain Monte Carlo of every system by two routes on a random exact-delay road, against the frequency-domain RMS."""
import sys

import pandas as pd

from halfcar.evaluation import designs_for
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.montecarlo import MonteCarloSettings, monte_carlo_tables
from halfcar.systems import load_systems


def main(sm, log):
    p = sm.params
    case = case_of(sm.input, p)
    systems = load_systems()
    exact = pd.read_csv(sm.input.rms).query("mode == 'exact'").set_index("system")

    def progress(text):
        log.info(text)
        print(f"halfcar: monte_carlo: {text}", file=sys.stderr)

    tables = monte_carlo_tables(case, systems, designs_for(systems.values(), case, p.speed), exact.to_dict("index"),
                                p.speed, p.preview_time, MonteCarloSettings(**p.monte_carlo), progress)
    for key in ("table", "replicates", "coverage", "actuators"):
        write_csv(sm.output[key], tables[key])


job(snakemake, main)  # noqa: F821
