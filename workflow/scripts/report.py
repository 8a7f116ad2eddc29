"""Render the report (Markdown and LaTeX) from the generated tables, figures and provenance."""
import json
import os
from pathlib import Path

import pandas as pd
import yaml

from halfcar.evidence.claims import CALIBRATED, VALIDATED, verdict_counts
from halfcar.glue.dag import Plan
from halfcar.glue.io import write_json, write_text
from halfcar.glue.job import job
from halfcar.glue.provenance import provenance
from halfcar.presentation.report import context, render


def caption(path: Path) -> str:
    return " ".join(line.strip() for line in path.read_text().splitlines() if line.strip())


def main(sm, log):
    plan = Plan(sm.config)
    tables = {key: pd.read_csv(sm.input[key]) for key in sm.params.tables}
    ledger = tables["claims"]
    rules = yaml.safe_load(open(sm.config["wording_rules"]))
    evidence = {
        "validated": verdict_counts(ledger, VALIDATED), "calibrated": verdict_counts(ledger, CALIBRATED),
        "n_validated": int((ledger.basis == VALIDATED).sum()), "n_calibrated": int((ledger.basis == CALIBRATED).sum()),
        "fragile": ledger[(ledger.basis == VALIDATED) & (ledger.margin.abs() < 0.1 * ledger.margin.abs().median())],
        "rules": pd.DataFrame([{"rule": k, "words": v["words"], "test": v["test"]} for k, v in rules["rules"].items()]),
        "partly": rules["partly"], "tie_pct": rules["tie_pct"],
    }
    folder = sm.params.layout["report"]
    figures = [{"file": f.file, "section": f.section, "caption": caption(Path(f"workflow/report/{f.file}.rst")),
                "path": os.path.relpath(plan.figure_paths(f)[0], folder)} for f in plan.figures]
    extras = {"bench": {p.stem: json.loads(p.read_text()) for p in map(Path, sm.input.bench)},
              "study": pd.read_csv(sm.input.study[0]) if sm.input.study else None}
    labels = {sid: s.label for sid, s in plan.systems.items()}
    record = provenance(sm.params.run, sm.params.data, sm.params.settings, sm.params.git)
    write_json(sm.output.provenance, record)
    ctx = context(tables, figures, sm.params.settings, labels, evidence, record, extras)
    write_text(sm.output.md, render(sm.input.md_template, ctx, "md"))
    write_text(sm.output.tex, render(sm.input.tex_template, ctx, "tex"))
    log.info("validated %s, calibrated %s", evidence["validated"], evidence["calibrated"])


job(snakemake, main)  # noqa: F821
