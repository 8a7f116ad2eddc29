# Shared names, paths and parameters of the rules (no rules here): every path comes from the run's plan.
import glob
import sys
import shutil

from halfcar.glue.dag import Plan
from halfcar.glue.provenance import git_state
from halfcar.glue.settings import DATA_FILE_KEYS, LAYOUT_ONLY, PAPER_RUN
from halfcar.params import read_yaml_document

PLAN = Plan(config)
LAYOUT = PLAN.layout
V = PLAN.v
DATA = {key: config[key] for key in DATA_FILE_KEYS}
LOGS = PLAN.derived("logs")
PREFLIGHT = PLAN.derived("preflight.json")

# The config values a rule reads, as its params: a change of one reruns exactly the rules that read it.
settings = lambda *keys: {key: config[key] for key in keys}  # noqa: E731
CASE = settings("band_hz", "n_freq", "readings")
NOMINAL = settings("speed", "preview_time")
BUMP = settings("bump_speed", "bump_preview_time", "bump_duration")
# The run's settings as provenance records them; the job layout (LAYOUT_ONLY: run name, fan-out) is not one.
SETTINGS = {k: v for k, v in config.items() if k not in DATA_FILE_KEYS and k not in LAYOUT_ONLY}

# The code each wing runs, as rule inputs: editing the science reruns the computations,
# editing the plotting reruns only the figures.
LIB = "src/halfcar"
# The ISO 8608 road classes and ISO 2631-1's Wk are the science's reference data (halfcar.params.load_road,
# halfcar.iso2631 read them).
SCIENCE_CODE = sorted(glob.glob(f"{LIB}/*.py") + [f"{LIB}/systems.yaml"] + glob.glob(f"{LIB}/schemas/*.json")
                      + ["data/standards/iso8608.yaml", "data/standards/iso2631_wk.yaml"])
# (The command line, glue/cli.py, runs no job: editing it reruns nothing.)
GLUE_CODE = sorted(p for p in glob.glob(f"{LIB}/glue/*.py") if not p.endswith("/cli.py"))
EVIDENCE_CODE = sorted(glob.glob(f"{LIB}/evidence/*.py"))
# What every computing job runs of the glue: the job wrapper and the atomic writes.
COMPUTE_CODE = SCIENCE_CODE + [f"{LIB}/glue/__init__.py", f"{LIB}/glue/io.py", f"{LIB}/glue/job.py"]
PLOT_CODE = [f"{LIB}/presentation/__init__.py", f"{LIB}/presentation/figures.py", f"{LIB}/criteria.py", f"{LIB}/systems.py",
             f"{LIB}/systems.yaml", f"{LIB}/glue/io.py", f"{LIB}/glue/job.py", f"{LIB}/glue/dag.py", "workflow/figures.yaml"]
REPORT_CODE = sorted(glob.glob(f"{LIB}/presentation/*.py")) + GLUE_CODE

# The tables of the report (and of `snakemake --report`), by key.
REPORT_TABLES = {
    "table4": PLAN.table("table4_passive_modes.csv"),
    "table4_compare": PLAN.table("table4_compare.csv"),
    "shapes": PLAN.table("table4_mode_shapes.csv"),
    "table5": PLAN.table("table5_passive_rms.csv"),
    "table5_compare": PLAN.table("table5_compare.csv"),
    "cross_check": PLAN.table("passive_cross_check.csv"),
    "rms": PLAN.table(f"rms_v{V}.csv"),
    "design_checks": PLAN.table("design_checks.csv"),
    "exact_preview": PLAN.table(f"exact_preview_v{V}.csv"),
    "bump_peaks": PLAN.table("bump_peaks.csv"),
    "bump_integrator": PLAN.table("bump_integrator_check.csv"),
    "rho_search": PLAN.table("rho_r_search.csv"),
    "calibration_check": PLAN.table("calibration_check.csv"),
    "claims": PLAN.table("claims.csv"),
    "ambiguities": PLAN.table("ambiguities.csv"),
    "hpa_readings": PLAN.table("hpa_readings.csv"),
    "pade_order": PLAN.table(f"pade_order_v{V}.csv"),
    "actuator_cost": PLAN.table(f"actuator_cost_v{V}.csv"),
    "monte_carlo": PLAN.table(f"monte_carlo_v{V}.csv"),
    "monte_carlo_replicates": PLAN.table(f"monte_carlo_replicates_v{V}.csv"),
    "monte_carlo_coverage": PLAN.table(f"monte_carlo_coverage_v{V}.csv"),
    "actuator_mc": PLAN.table(f"actuator_monte_carlo_v{V}.csv"),
    "iso2631_wk": PLAN.table("iso2631_wk.csv"),
}
# The paper replication's settings and data files (workflow/config.yaml as written), which a named run compares with.
PAPER_CONFIG = read_yaml_document("workflow/config.yaml", "config")
if config["run"] != PAPER_RUN:  # a named run's report may show what its road is (rule road)
    REPORT_TABLES["road"] = PLAN.data("road")[0]
ROAD_PSD_POINTS = 400  # the road PSD figure's grid over band_hz
HAVE_PDFLATEX = shutil.which("pdflatex") is not None and shutil.which("latexmk") is not None
REPORT_OUTPUTS = [f"{LAYOUT.report}/report.md", f"{LAYOUT.report}/report.tex", f"{LAYOUT.report}/provenance.json"]
REPORT_OUTPUTS += [f"{LAYOUT.report}/report.pdf"] if HAVE_PDFLATEX else []
if not HAVE_PDFLATEX:
    print("halfcar: pdflatex/latexmk not found, building report.md and report.tex only. For the PDF: "
          "apt-get install texlive-latex-base texlive-latex-recommended latexmk lmodern", file=sys.stderr)
GIT = git_state(workflow.basedir)
# The pipeline's software for --software-deployment-method conda (pinned like requirements.lock).
CONDA_ENV = "../envs/halfcar.yaml"
# The weights study's tracked snapshot (make fronts): the paper run copies its pareto table and point designs into
# its tables (rule fair_comparison) and answers the fair comparison from them; without the snapshot there is none.
FRONTS_TABLES = {"pareto": PLAN.data("pareto")[0], "pareto_points": PLAN.data("pareto_points")[0],
                 "pareto_convergence": PLAN.table(f"pareto_convergence_v{V}.csv"),
                 "fair_comparison": PLAN.table(f"fair_comparison_v{V}.csv")} if PLAN.has_fronts else {}
REPORT_TABLES.update(FRONTS_TABLES)
