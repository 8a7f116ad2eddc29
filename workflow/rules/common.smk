# Shared names, paths and parameters of the rules (no rules here): every path comes from the run's plan
# (halfcar.glue.dag.Plan), which reads it from the path table workflow/paths.yaml.
import glob
import os
import sys
import shutil

from halfcar.glue.code import code_inputs
from halfcar.glue.dag import Plan
from halfcar.glue.drawing import SEPARATOR, figure_jobs, figure_params, figure_settings
from halfcar.glue.provenance import edited_files, git_state, sha256
from halfcar.glue.settings import DATA_FILE_KEYS, LAYOUT_ONLY, PAPER_RUN
from halfcar.model.params import load_vehicle, load_weights, read_yaml_document, speed_caveat
from halfcar.model.systems import PREFLIGHT_SYSTEMS

PLAN = Plan(config)
# Any speed > 0 is computed (the sweeps keep their grid, the nominal point is this speed); one outside the paper's
# range earns a warning with its reason.
SPEED_CAVEAT = speed_caveat(config["speed"], load_vehicle(config["vehicle"]).wheelbase)
if SPEED_CAVEAT:
    print(f"halfcar: warning: the run's speed, {config['speed']:g} m/s, is {SPEED_CAVEAT}", file=sys.stderr)
LAYOUT = PLAN.layout
V = PLAN.v
DATA = {key: config[key] for key in DATA_FILE_KEYS}
PAPER_DATA = "data/paper/"  # the paper's own data files, as the config names them
LOGS = PLAN.path("logs")
PREFLIGHT = PLAN.path("preflight")
WEIGHTS = load_weights(DATA["weights"])

# The config values a rule reads, as its params (Snakemake's params trigger reruns exactly the rules whose params
# change).
settings = lambda *keys: {key: config[key] for key in keys}  # noqa: E731
CASE = settings("band_hz", "n_freq", "readings")
NOMINAL = settings("speed", "preview_time")
BUMP = settings("bump_speed", "bump_preview_time", "bump_duration")
# The run's settings as provenance records them; the job layout (LAYOUT_ONLY: run name, fan-out) is not one.
SETTINGS = {k: v for k, v in config.items() if k not in DATA_FILE_KEYS and k not in LAYOUT_ONLY}

# The tables of the report (and of `snakemake --report`), by key of workflow/paths.yaml.
REPORT_TABLES = {key: PLAN.path(key) for key in (
    "table4", "table4_compare", "shapes", "table5", "table5_compare", "cross_check", "rms", "design_checks",
    "exact_preview", "bump_peaks", "bump_integrator", "rho_search", "calibration_check", "claims", "statements", "ambiguities",
    "hpa_readings", "pade_order", "actuator_cost", "monte_carlo", "monte_carlo_replicates", "monte_carlo_coverage",
    "actuator_mc", "iso2631_wk")}
# The paper replication's settings and data files (workflow/config.yaml as written), which a named run compares with.
PAPER_CONFIG = read_yaml_document("workflow/config.yaml", "config")
if config["run"] != PAPER_RUN:  # a named run's report may show what its road is (rule road)
    REPORT_TABLES["road"] = PLAN.path("road")
ROAD_PSD_POINTS = 400  # the road PSD figure's grid over band_hz
HAVE_PDFLATEX = shutil.which("pdflatex") is not None and shutil.which("latexmk") is not None
REPORT_OUTPUTS = [PLAN.path("report_md"), PLAN.path("report_tex"), PLAN.path("provenance")]
REPORT_OUTPUTS += [PLAN.path("report_pdf")] if HAVE_PDFLATEX else []
if not HAVE_PDFLATEX:
    print("halfcar: pdflatex/latexmk not found, building report.md and report.tex only. For the PDF: "
          "apt-get install texlive-latex-base texlive-latex-recommended latexmk lmodern", file=sys.stderr)
GIT = git_state(workflow.basedir)
# The paper's data files this run reads that differ from the commit: the report's title names them (the build is then
# not the paper's), and the terminal says so once.
GIT["edited"] = edited_files(workflow.basedir, sorted({p for p in DATA.values() if p.startswith(PAPER_DATA)}))
if GIT["edited"]:
    _names = ", ".join(os.path.basename(p) for p in GIT["edited"])
    print(f"halfcar: warning: {' and '.join(GIT['edited'])} {'differs' if len(GIT['edited']) == 1 else 'differ'} from the "
          f"commit, so this build is labelled \"run {config['run']}, modified: {_names}\" (git checkout -- FILE undoes an edit)",
          file=sys.stderr)
# The pipeline's software for --software-deployment-method conda (pinned like requirements.lock).
CONDA_ENV = "../envs/halfcar.yaml"
# The weights study's tracked snapshot (make fronts): the paper run copies its pareto table and point designs into
# its tables (rule fair_comparison) and answers the fair comparison from them; without the snapshot there is none.
FRONTS_TABLES = {key: PLAN.path(key) for key in ("pareto", "pareto_points", "pareto_convergence", "pareto_resolution", "pareto_fronts",
                                              "fair_comparison")
                 } if PLAN.has_fronts else {}
REPORT_TABLES.update(FRONTS_TABLES)


# Helpers of the rules (kept here, apart from the rules: snakemake --lint).
def weights_of(systems):
    """The weights the designs of ``systems`` (ids) read, as params (halfcar.model.params.WeightTable.document): the
    jobs take them from there, not from the weights file, so an edit reruns only the rules that design its system."""
    return WEIGHTS.document(PLAN.systems[s] for s in systems)


def tracked(files):
    """The SHA-256 of tracked files read as ancient() inputs (the snapshots, the benchmarks), as params. A fresh
    clone's file dates rerun nothing, and a new snapshot reruns its readers (Snakemake's params trigger)."""
    flat = sorted({f for item in files for f in ([item] if isinstance(item, str) else item)})
    return {f: sha256(f) for f in flat}


def design_params(systems):
    """The params of the rules whose jobs design ``systems`` (ids): their weights and the file messages name."""
    return {"weights": weights_of(systems), "weights_file": DATA["weights"]}


def code_of(script):
    """The code inputs of the rules that run workflow/scripts/<script>.py: the modules of src/halfcar the script
    imports, directly or not, and the data files they read (halfcar.glue.code). An edit reruns only what runs it."""
    return list(code_inputs(f"workflow/scripts/{script}.py"))


def figure_job_inputs(job):
    """A figure job's input tables, by ``<figure id>__<path key>``."""
    return {f"{f.id}{SEPARATOR}{key}": files for f in job.figures for key, files in PLAN.figure_inputs(f.file).items()}


def figure_job_outputs(job):
    """A figure job's PNGs (in Snakemake's --report, with their captions) and PDFs, by ``<figure id>__png`` and ``__pdf``."""
    out = {}
    for f in job.figures:
        png, pdf = PLAN.figure_paths(f)
        out[f"{f.id}{SEPARATOR}png"] = report(png, caption=f"../report/{f.file}.rst", category="Figures")
        out[f"{f.id}{SEPARATOR}pdf"] = pdf
    return out


def study_chunks(name, key):
    """The chunk files of study ``name`` (``key``: their path key)."""
    return [PLAN.path(key, study=name, chunk=i) for i in range(STUDIES[name]["chunks"])]


def study_outputs(name, how):
    """What study_<name> writes for a study of its kind, its table in Snakemake's --report marked (``how``, the kind's
    halfcar.glue.studies.StudyKind)."""
    out = PLAN.study_outputs(STUDY_KIND[name], name)
    if how.report:
        key, caption = how.report
        out[key] = report(out[key], caption=f"../report/{caption}", category="Studies")
    return out
