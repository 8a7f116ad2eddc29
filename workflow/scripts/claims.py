"""The claims ledger from the generated tables."""
import pandas as pd
import yaml

from halfcar.claims import check_claims, verdict_counts
from halfcar.io import markdown_table, write_csv, write_text
from halfcar.pipeline import job, weights


def main(sm, log):
    i = sm.input
    speed = {}
    for path in i.speed:
        df = pd.read_csv(path)
        speed[df.system.iloc[0]] = df
    tables = {"table4": pd.read_csv(i.table4), "table5": pd.read_csv(i.table5), "rms": pd.read_csv(i.rms), "psd": pd.read_csv(i.psd),
              "speed": speed, "preview": pd.read_csv(i.preview), "bump": pd.read_csv(i.bump), "rho_search": pd.read_csv(i.rho_search),
              "weights": weights(i)}
    ledger = check_claims(yaml.safe_load(open(i.claims))["claims"], tables)
    write_csv(sm.output.csv, ledger)
    write_text(sm.output.md, markdown_table(ledger[["id", "paper_value", "reproduced_value", "unit", "verdict"]]) + "\n")
    log.info("verdicts %s", verdict_counts(ledger))


job(snakemake, main)  # noqa: F821
