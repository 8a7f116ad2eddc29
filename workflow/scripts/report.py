"""Render the report (Markdown and LaTeX) from the generated tables, figures and provenance."""
import json
import os
from pathlib import Path

import pandas as pd

from halfcar.evidence.claims import ledger_summary
from halfcar.glue.dag import Plan
from halfcar.glue.io import write_json, write_text
from halfcar.glue.job import job
from halfcar.glue.provenance import provenance
from halfcar.glue.snapshots import describe, statuses
from halfcar.params import read_yaml_document
from halfcar.presentation.report import context, render


def caption(path: Path) -> str:
    return " ".join(line.strip() for line in path.read_text().splitlines() if line.strip())


def main(sm, log):
    plan = Plan(sm.config)
    tables = {key: pd.read_csv(sm.input[key]) for key in sm.params.tables}
    ledger = tables["claims"]
    evidence = ledger_summary(ledger, read_yaml_document(sm.input.wording_rules, "wording rules"), read_yaml_document(sm.input.claims_file, "claims"),
                              tables.get("diagnosis"))
    folder = sm.params.layout["report"]
    figures = [{"file": f.file, "section": f.section, "caption": caption(Path(f"workflow/report/{f.file}.rst")),
                "path": os.path.relpath(plan.figure_paths(f)[0], folder)} for f in plan.figures]
    extras = {"bench": {p.stem: json.loads(p.read_text()) for p in map(Path, sm.input.bench)},
              "snapshots": {s["name"]: {**s, "text": describe(s)} for s in statuses()},
              "study": pd.read_csv(sm.input.study[0]) if sm.input.study else None,
              "study_settings": json.loads(Path(sm.input.study_provenance[0]).read_text())["settings"]["study"]
              if sm.input.study_provenance else None}
    labels = {sid: s.label for sid, s in plan.systems.items()}
    record = provenance(sm.params.run, sm.params.data, sm.params.settings, sm.params.git)
    write_json(sm.output.provenance, record)
    ctx = context(tables, figures, sm.params.settings, labels, evidence, record, extras)
    write_text(sm.output.md, render(sm.input.md_template, ctx, "md"))
    write_text(sm.output.tex, render(sm.input.tex_template, ctx, "tex"))
    log.info("validated %s, calibrated %s", evidence["validated"], evidence["calibrated"])


job(snakemake, main)  # noqa: F821
