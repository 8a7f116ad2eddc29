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
from ..evidence.sensitivity import coherent_readings
from ..evidence.statements import readable
from ..evidence.statements import summary as statement_summary
from ..model.params import load_weights, read_yaml_document
from ..presentation.document import render
from ..presentation.report import caption_text, context
from ..model.systems import load_systems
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


def edited_label(git: Mapping[str, Any]) -> str:
    """``modified: vehicle.yaml``, naming the paper's data files a build read that differ from the commit
    (``git["edited"]``, :func:`halfcar.glue.provenance.edited_files`), or ``""``."""
    edited = git.get("edited") or []
    return f"modified: {', '.join(Path(p).name for p in edited)}" if edited else ""


def figure_records(figures: list[Mapping[str, str]], report_folder: str) -> list[dict]:
    """The figures of the figure table with their captions and paths relative to the report."""
    return [{"id": f["id"], "path": os.path.relpath(f["png"], report_folder),
             "caption": caption_text(Path("workflow/report") / f"{f['file']}.rst")} for f in figures]


def setting_differences(data: Mapping[str, str], settings: Mapping[str, Any], paper_config_path: str = "workflow/config.yaml") -> list[dict]:
    """What a run changes from the paper replication: every key of its vehicle, road and weights files and every
    setting whose value differs, as ``kind`` (vehicle, road, weights, bump or setting), ``what, key, paper, yours``."""
    paper = read_yaml_document(paper_config_path, "config")
    rows = []
    for kind in ("vehicle", "road", "weights", "bump"):
        mine, theirs = read_yaml_document(data[kind], kind), read_yaml_document(paper[kind], kind)
        flat = lambda d, pre="": {f"{pre}{k}": v for k, v in d.items() if not isinstance(v, dict)} | {  # noqa: E731
            f"{pre}{k}.{k2}": v2 for k, v in d.items() if isinstance(v, dict) and k != "source" for k2, v2 in v.items() if k2 != "source"}
        a, b = flat(theirs), flat(mine)
        for key in sorted(set(a) | set(b)):
            if a.get(key) != b.get(key) and key != "source":
                rows.append({"kind": kind, "what": f"{kind} (`{data[kind]}`)", "key": f"`{key}`", "paper": str(a.get(key, "–")),
                             "yours": str(b.get(key, "–"))})
    for key, value in settings.items():
        if key in paper and paper[key] != value:
            rows.append({"kind": "setting", "what": "setting", "key": f"`{key}`", "paper": str(paper[key]), "yours": str(value)})
    return rows


def write_report(inputs, params, outputs, log) -> None:
    """The report of the run: ``report.md``, ``report.tex``, ``provenance.json`` and ``tables/datapackage.json``."""
    tables = {key: pd.read_csv(path) for key, path in params.tables.items()}
    document = read_yaml_document(inputs.claims, "claims")
    rules = read_yaml_document(inputs.wording_rules, "wording rules")
    tables["statements"] = readable(tables["statements"])
    evidence = {**ledger_summary(tables["claims"], rules, document), "statements": statement_summary(tables["statements"]),
                "hpa_tried": len(coherent_readings(tables["hpa_readings"]))}
    record = provenance(params.run, params.data, params.settings, params.git)
    write_json(outputs.provenance, record)
    package = descriptor(Path(outputs.datapackage).parent, inputs.dictionary)
    write_json(outputs.datapackage, package)
    extras: dict[str, Any] = {
        "bench": {p.stem: json.loads(p.read_text()) for p in map(Path, inputs.bench)},
        "snapshots": {s["name"]: {**s, "text": describe(s, commit=False), "with_commit": describe(s)} for s in statuses()},
        "study": pd.read_csv(inputs.study[0]) if inputs.study else None,
        "study_settings": json.loads(Path(inputs.study_provenance[0]).read_text())["settings"].get("study")
        if inputs.study_provenance else None,
        "rho_in_use": load_weights(params.data["weights"])["slow_active"].rhoR,
        "datapackage": package,
    }
    figures = figure_records(params.figures, params.layout["report"])
    if params.run != "paper":
        from ..evidence.compare import verdict_changes
        from ..model.params import load_road, load_vehicle, speed_caveat
        from ..presentation.report import conclusion_rows, run_context

        paper_road = load_road(read_yaml_document("workflow/config.yaml", "config")["road"])
        caveat = speed_caveat(params.speed, load_vehicle(params.data["vehicle"]).wheelbase)
        changes = verdict_changes(conclusion_rows(tables["claims"]), conclusion_rows(tables["paper_claims"]))
        ctx = run_context(tables, figures, params.settings, load_systems(), record, setting_differences(params.data, params.settings),
                          document, {"alpha": paper_road.alpha, "sigma2": paper_road.sigma2}, changes, caveat)
        edited = edited_label(params.git)
        doc = render(Path(inputs.template).with_name("run.j2"), ctx, f"halfcar-preview run {params.run}: {Path(params.data['vehicle']).name}"
                     + (f" (paper data {edited})" if edited else ""))
        write_text(outputs.md, doc.markdown())
        write_text(outputs.tex, doc.latex(LATEX_PREAMBLE, "your car beside the paper's, by the same code and the same rules"))
        return
    if inputs.get("snap_figure"):  # the reading search's rho_R profile, from its snapshot
        figures.append({"id": "rho_r_profile", "path": os.path.relpath(inputs.snap_figure, params.layout["report"]),
                        "caption": caption_text(Path("workflow/report") / "fig_rho_r_profile.rst")})
    ctx = context(tables, figures, params.settings, load_systems(), evidence,
                  record, extras, document, rules, label_text)
    run = f"run {params.run}" + (f", {edited_label(params.git)}" if edited_label(params.git) else "")
    doc = render(inputs.template, ctx, f"{PAPER_TITLE} ({run})" if params.git.get("edited") else PAPER_TITLE)
    write_text(outputs.md, doc.markdown())
    write_text(outputs.tex, doc.latex(LATEX_PREAMBLE, f"{run}: every number is read from a file the pipeline wrote"))
    log.info("validated %s, calibrated %s", evidence["validated"], evidence["calibrated"])
