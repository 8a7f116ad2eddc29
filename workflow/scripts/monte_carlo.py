"""Time-domain Monte Carlo of every system by two routes on a random exact-delay road, against the frequency-domain RMS."""
import pandas as pd

from halfcar.glue.io import write_tables
from halfcar.glue.job import case_of, job, progress
from halfcar.analysis.montecarlo import MonteCarloSettings
from halfcar.analysis.replicate import monte_carlo_results
from halfcar.model.systems import load_systems


def main(sm, log):
    p = sm.params
    write_tables(sm.output, monte_carlo_results(case_of(sm.input, p), load_systems(), p.speed, p.preview_time,
                                                pd.read_csv(sm.input.rms), MonteCarloSettings(**p.monte_carlo),
                                                progress(log).info))


job(snakemake, main)  # noqa: F821
