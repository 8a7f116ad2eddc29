"""The report job: gather the run's tables, evidence, figures, snapshots and provenance, and write the report.

The replication (the paper run) and a named run (your car) have their own templates; both are rendered by
one document model into Markdown and LaTeX (:mod:`halfcar.presentation.document`), beside the run's
provenance and the data dictionary of its tables.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from ..evidence.claims import ledger_summary
from ..evidence.diagnosis import label_text
from ..params import load_weights, read_yaml_document
from ..presentation.document import render
from ..presentation.report import caption_text, context
from ..systems import load_systems
from .datapackage import descriptor
from .io import write_json, write_text
from .provenance import provenance
from .snapshots import describe, statuses

PAPER_TITLE = 'halfcar-preview: a replication of "Preview Control of Slow-active Suspension Systems"'
LATEX_PREAMBLE = r"""\documentclass[10pt,a4paper]{article}
\pdfinfoomitdate=1
\pdftrailerid{}
\pdfsuppressptexinfo=-1
\usepackage[T1]{fontenc}
\usepackage{lmodern}
\usepackage[margin=1.8cm]{geometry}
\usepackage{amsmath,amssymb}
\usepackage{graphicx}
\usepackage{booktabs}
\usepackage{longtable}
\usepackage{array}
\usepackage[font=small]{caption}
\usepackage{microtype}
\usepackage[hidelinks]{hyperref}
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.45em}
\setlength{\tabcolsep}{3pt}
\setlength{\LTpre}{0.3em}
\setlength{\LTpost}{0.3em}
\emergencystretch=2em
\renewcommand{\textfraction}{0.05}
\renewcommand{\topfraction}{0.95}
\renewcommand{\floatpagefraction}{0.8}
"""


def figure_records(figures: list[Mapping[str, str]], report_folder: str) -> list[dict]:
    """The figures of the figure table with their captions and paths relative to the report."""
    return [{"id": f["id"], "path": os.path.relpath(f["png"], report_folder),
             "caption": caption_text(Path("workflow/report") / f"{f['file']}.rst")} for f in figures]


def write_report(inputs, params, outputs, log) -> None:
    """The report of the run: ``report.md``, ``report.tex``, ``provenance.json`` and ``tables/datapackage.json``."""
    tables = {key: pd.read_csv(inputs[key]) for key in params.tables}
    document = read_yaml_document(inputs.claims_file, "claims")
    rules = read_yaml_document(inputs.wording_rules, "wording rules")
    evidence = ledger_summary(tables["claims"], rules, document, tables.get("diagnosis"))
    record = provenance(params.run, params.data, params.settings, params.git)
    write_json(outputs.provenance, record)
    package = descriptor(Path(outputs.datapackage).parent, inputs.dictionary)
    write_json(outputs.datapackage, package)
    extras: dict[str, Any] = {
        "bench": {p.stem: json.loads(p.read_text()) for p in map(Path, inputs.bench)},
        "snapshots": {s["name"]: {**s, "text": describe(s)} for s in statuses()},
        "study": pd.read_csv(inputs.study[0]) if inputs.study else None,
        "study_settings": json.loads(Path(inputs.study_provenance[0]).read_text())["settings"].get("study")
        if inputs.study_provenance else None,
        "rho_in_use": load_weights(params.data["weights"])["slow_active"].rhoR,
        "datapackage": package,
    }
    figures = figure_records(params.figures, params.layout["report"])
    if inputs.get("snap_figure"):  # the reading search's rho_R profile, from its snapshot
        figures.append({"id": "rho_r_profile", "path": os.path.relpath(inputs.snap_figure, params.layout["report"]),
                        "caption": caption_text(Path("workflow/report") / "fig_rho_r_profile.rst")})
    ctx = context(tables, figures, params.settings, load_systems(), evidence,
                  record, extras, document, rules, label_text)
    doc = render(inputs.template, ctx, PAPER_TITLE)
    write_text(outputs.md, doc.markdown())
    write_text(outputs.tex, doc.latex(LATEX_PREAMBLE, f"run `{params.run}`: every number is read from a file the pipeline wrote"))
    log.info("validated %s, calibrated %s", evidence["validated"], evidence["calibrated"])
