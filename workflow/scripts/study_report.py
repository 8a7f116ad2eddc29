"""Aggregate a study: the robustness of each validated claim, the distributions, a figure and a short report."""
from pathlib import Path

import pandas as pd

from halfcar.evaluation import grid_convergence
from halfcar.evidence.robustness import robustness
from halfcar.glue.io import save_figure, write_csv, write_json, write_text
from halfcar.glue.job import case_of, job
from halfcar.glue.provenance import provenance
from halfcar.glue.studies import load_study
from halfcar.presentation.figures import FIGURES
from halfcar.presentation.tables import markdown_table
from halfcar.systems import load_systems


def main(sm, log):
    i, p = sm.input, sm.params
    study = load_study(i.study, {**p, **{k: i[k] for k in ("vehicle", "road", "weights", "ambiguities")}})
    verdicts = pd.concat([pd.read_csv(f) for f in i.verdicts], ignore_index=True)
    cars = pd.concat([pd.read_csv(f) for f in i.cars], ignore_index=True)
    cars["reason"] = cars["reason"].astype(object).fillna("")  # all empty: read as float NaN
    table = robustness(verdicts)
    write_csv(sm.output.robustness, table)
    write_csv(sm.output.cars, cars, allow_missing=True)
    headline = [c for c in cars.columns if c.endswith("_impr_pct")]
    ok = cars[cars.status == "ok"]
    dist = ok[["car", *headline]]
    write_csv(sm.output.distributions, dist)
    fig = FIGURES["study_fractions"]({"claims_robustness": table, "distributions": dist[[c for c in headline if c.endswith(("RSD_impr_pct", "HPA_impr_pct"))]]},
                                     [], {"title": f"Study {p.name}: {study.get('description', '')}; {len(ok)} cars evaluated",
                                          "_table": load_systems()})
    save_figure(fig, [sm.output.png, sm.output.pdf])
    record = provenance(f"study {p.name}", {"study": i.study, **{k: i[k] for k in ("vehicle", "road", "bump", "weights", "claims", "wording_rules")}},
                        {**p.settings, "study": {k: v for k, v in study.items() if k not in ("cars",)}}, p.git)
    write_json(sm.output.provenance, record)
    # The study's coarser frequency grid against the pipeline's, on the paper's car (the study's base car).
    convergence = grid_convergence(p.shown, case_of(i, p), p.speed, p.preview_time, study["n_freq"], p.n_freq, tuple(p.band_hz))
    write_csv(sm.output.convergence, convergence)
    worst = convergence.loc[convergence.rel_diff.abs().idxmax()]
    quantiles = dist[headline].quantile([0.025, 0.5, 0.975]).T.reset_index().rename(columns={"index": "improvement", 0.025: "p2.5", 0.5: "median", 0.975: "p97.5"})
    failed = cars[cars.status != "ok"][["car", "reason"]]
    lines = [f"# Study {p.name}", "", study.get("description", ""), "",
             f"{len(cars)} cars, {len(ok)} evaluated, {len(failed)} failed; slow-active rho_R {study['rho_r']}; "
             f"{study['n_freq']} frequency points; the ledger's own checker code judged every car.", "",
             f"Frequency grid: on the paper's car, the RMS of the Fig 5 systems on the study's {study['n_freq']}-point grid differ from "
             f"the pipeline's {p.n_freq}-point grid by at most {100 * abs(worst.rel_diff):.2g} % ({worst['system']}, {worst['mode']}, "
             f"{worst['criterion']}; every value in `convergence.csv`), and every evaluation checks its own grid's convergence.", "",
             "## Validated claims: the fraction of cars for which each holds", "", markdown_table(table, spec=".3g"), "",
             "## Headline improvements over passive (exact road, %): 2.5 %, 50 % and 97.5 % quantiles", "",
             markdown_table(quantiles, spec=".3g"), "", f"![fractions]({Path(sm.output.png).name})", ""]
    if len(failed):
        lines += ["## Cars whose evaluation failed", "", markdown_table(failed), ""]
    lines += ["## Provenance", "", f"git commit {record['git']['commit'] or '(not a git checkout)'}"
              f"{' with uncommitted changes' if record['git']['dirty'] else ''}", "",
              "| file | path | SHA-256 |", "|---|---|---|"]
    lines += [f"| {k} | `{v['path']}` | `{v['sha256']}` |" for k, v in record["data_files"].items()]
    lines += ["", "Versions: " + ", ".join(f"{k} {v}" for k, v in record["versions"].items()) + ".", ""]
    write_text(sm.output.md, "\n".join(lines))
    log.info("\n%s", table.to_string())


job(snakemake, main)  # noqa: F821
