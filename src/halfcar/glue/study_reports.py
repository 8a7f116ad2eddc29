"""The study jobs' aggregation (rule ``study_<name>``, workflow/scripts/study.py): a population of cars, the reading
search or a weights study, each to its tables, figures, report and provenance.

Apart from :mod:`halfcar.glue.reporting` and :mod:`halfcar.glue.fronts` because these jobs draw figures: the rules
whose scripts import this module take the plotting code as a code input, and the report job and the weights study's
chunks, which draw nothing, do not.
"""

from __future__ import annotations

from typing import Any, Mapping

from ..evidence.diagnosis import label_text
from ..model.params import read_yaml_document
from ..model.systems import load_systems
from ..presentation.document import render
from .io import read_tables, write_json, write_text
from .provenance import provenance


def study_record(name: str, inputs, params, study: Mapping[str, Any]) -> dict:
    """A study's provenance: the study file and every data file of the run, with their SHA-256 (so a snapshot of
    it can be checked against today's files), the settings and the study's own, the commit."""
    files = {"study": inputs.study, **{key: inputs[key] for key in params.data_keys}}
    return provenance(f"study {name}", files, {**params.settings, "study": {k: v for k, v in study.items() if k != "cars"}}, params.git)


def write_study(inputs, params, outputs, log) -> None:
    """Aggregate a study of kind ``params.kind`` (halfcar.glue.studies.STUDY_KINDS): a population of cars
    (:func:`write_study_report`), the reading search (:func:`write_diagnosis_report`) or a weights study
    (:func:`write_fronts_report`)."""
    writers = {"cars": write_study_report, "readings": write_diagnosis_report, "weights": write_fronts_report}
    writers[params.kind](inputs, params, outputs, log)


def write_study_report(inputs, params, outputs, log) -> None:
    """A population of cars: the robustness table, the distributions, the grid check, the figures and the report."""
    from ..evidence.robustness import study_tables
    from ..presentation.figures import FIGURES
    from ..presentation.studies import study_context
    from .io import save_figure, write_csv
    from .job import case_of
    from .studies import load_study

    study = load_study(inputs.study, {**params, **{k: inputs[k] for k in ("vehicle", "road", "weights", "ambiguities")}})
    tables = study_tables(read_tables(inputs.verdicts),
                          read_tables(inputs.cars), case_of(inputs, params),
                          read_yaml_document(inputs.claims, "claims"), params.speed, params.preview_time, study["n_freq"],
                          params.n_freq, tuple(params.band_hz))
    table, cars, dist, convergence = (tables[k] for k in ("robustness", "cars", "distributions", "convergence"))
    for key in ("robustness", "distributions", "convergence"):
        write_csv(outputs[key], tables[key])
    write_csv(outputs.cars, cars, allow_missing=True)
    title = f"Study {params.name}: {study.get('description', '')}"
    save_figure(FIGURES["study_fractions"]({"claims_robustness": table}, [], {"title": title}), [outputs.png, outputs.pdf])
    shown = dist[["car", *[c for c in dist.columns if c.endswith(("RSD_impr_pct", "HPA_impr_pct"))]]]
    save_figure(FIGURES["study_distributions"]({"distributions": shown}, [], {"title": title}),
                [outputs.dist_png, outputs.dist_pdf])
    record = study_record(params.name, inputs, params, study)
    write_json(outputs.provenance, record)
    ctx = study_context(params.name, study, table, cars, dist, convergence, record, load_systems(), params.n_freq)
    doc = render(inputs.template, ctx, f"halfcar-preview study {params.name}")
    write_text(outputs.md, doc.markdown())
    log.info("\n%s", table.to_string())


def write_diagnosis_report(inputs, params, outputs, log) -> None:
    """The reading search: the diagnosis, each reading's effect, the rho_R profile, its figure and its report."""
    from ..evidence.diagnosis import search_results
    from ..presentation.figures import FIGURES
    from ..presentation.studies import diagnosis_context
    from .io import save_figure, write_csv
    from .studies import load_study

    verdicts = read_tables(inputs.verdicts).rename(columns={"car": "variant"})
    members = read_tables(inputs.cars).drop(columns="car")
    settings = {**params, **{k: inputs[k] for k in ("vehicle", "road", "weights", "ambiguities", "claims")}}
    results = search_results(verdicts, members, read_yaml_document(inputs.claims, "claims"),
                             read_yaml_document(inputs.ambiguities, "ambiguity register"), inputs.ambiguities, settings, load_systems())
    for key in ("diagnosis", "effects", "profile", "joint", "variants", "verdicts"):
        write_csv(outputs[key], results[key], allow_missing=True)
    title = f"Reading search ({params.name}): the verdict of each slow-active claim against the slow-active rho_R"
    save_figure(FIGURES["rho_r_profile"]({"rho_r_profile": results["profile"]}, [], {"title": title, "rho_in_use": results["summary"]["rho_in_use"]}),
                [outputs.png, outputs.pdf])
    record = study_record(params.name, inputs, params, load_study(inputs.study, settings))
    write_json(outputs.provenance, record)
    doc = render(inputs.template, diagnosis_context(params.name, results, record, label_text), f"halfcar-preview reading search {params.name}")
    write_text(outputs.md, doc.markdown())
    log.info("%s", results["summary"])


def write_fronts_report(inputs, params, outputs, log) -> None:
    """Aggregate a weights study: the pareto table, the point designs, the grid check, the members, figure, report."""
    from ..presentation.document import render
    from ..presentation.figures import FIGURES
    from ..presentation.fronts import fronts_context
    from ..model.systems import load_systems
    from .fronts import MEMBER_COLUMNS, convergence, grids_of, pareto_table, point_designs
    from .io import save_figure, write_csv
    from .studies import load_study
    from .weights_study import DATA_KEYS

    files = {k: inputs[k] for k in DATA_KEYS}
    study = load_study(inputs.study, {**params, **files})
    designs = read_tables(inputs.chunks)
    designs["reason"] = designs["reason"].astype(object).where(designs["reason"].notna(), "")
    pareto, evaluated = pareto_table(designs)
    chosen = study["population"]["systems"]
    case, fine = grids_of(params, files, study["n_freq"])  # the data files read and checked once
    points = point_designs(chosen, case, fine, params)
    grid = convergence(evaluated, points, case, fine, params)
    from ..analysis.fronts import resolution, staircases

    finer = resolution(pareto, points, load_systems(), case, params["speed"], params["preview_time"],
                       study["population"].get("search_evaluations", 0))
    write_csv(outputs.resolution, finer, allow_missing=True)
    write_csv(outputs.designs, designs.reindex(columns=[c for c in MEMBER_COLUMNS if c in designs]), allow_missing=True)
    write_csv(outputs.pareto, pareto, allow_missing=True)
    write_csv(outputs.points, points, allow_missing=True)
    write_csv(outputs.convergence, grid, allow_missing=True)
    systems = load_systems()
    title = f"Study {params.name}: trade-off fronts at {params.speed:g} m/s on the exact-delay road"
    fig = FIGURES["fronts"]({"pareto_fronts": staircases(pareto, points), "pareto_points": points},
                            [systems[s] for s in ["passive", *chosen]],
                            {"title": title})
    save_figure(fig, [outputs.png, outputs.pdf])
    record = study_record(params.name, inputs, params, study)
    write_json(outputs.provenance, record)
    doc = render(inputs.template, fronts_context(params.name, study, designs, pareto, points, grid, record, systems, finer),
                 f"halfcar-preview study {params.name}")
    write_text(outputs.md, doc.markdown())
    log.info("%d designs, %d on a front, %d failed", len(pareto), int(pareto.on_front.sum()), int((designs.status != "ok").sum()))
