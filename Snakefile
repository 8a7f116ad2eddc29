# halfcar-preview: rebuild every table, figure and the report of
# "Preview Control of Slow-active Suspension Systems" from its equations.
#   snakemake -c2                                          everything (the paper's data)
#   snakemake -c2 figures/fig6_rsd_vs_speed.png            one figure and what it needs
#   snakemake -c2 --config vehicle=my_car.yaml run=my_car  your own car, into report/runs/my_car/
#   snakemake -c2 study_smoke                              a population of cars (data/studies/smoke.yaml)
# (`make` is the first; workflow/profiles/default, if you pass it, changes only what is printed.)
import os
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("9.0")

# Jobs run the checkout's own src/halfcar, never another installed copy: the
# path goes first for this parse and, through PYTHONPATH, for every job.
SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
os.environ.update(PYTHONPATH=os.pathsep.join([SRC] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p and p != SRC]))
# Small matrices, jobs side by side: one BLAS thread per job (inherited by every job).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


configfile: "workflow/config.yaml"


report: "workflow/report/workflow.rst"


from halfcar.glue.settings import check_run_settings
from halfcar.model.params import InputError

# Bad input (a data file, the config, the systems or figure table, a study file) ends in one message and exit
# status 1, before any job: Snakemake would print the message with the traceback of the parse.
try:
    # Validates the config, every data file it names and the run name (no model is solved here).
    check_run_settings(config, "workflow/schemas/config.schema.yaml")

    include: "workflow/rules/common.smk"
    include: "workflow/rules/passive.smk"
    include: "workflow/rules/road.smk"
    include: "workflow/rules/nominal.smk"
    include: "workflow/rules/sweeps.smk"
    include: "workflow/rules/simulate.smk"
    include: "workflow/rules/evidence.smk"
    include: "workflow/rules/beyond.smk"
    include: "workflow/rules/report.smk"
    include: "workflow/rules/studies.smk"
    include: "workflow/rules/fair.smk"
    include: "workflow/rules/figures.smk"

except InputError as _exc:
    print(f"halfcar: {_exc}", file=sys.stderr)
    sys.exit(1)


rule all:
    default_target: True
    message:
        f"done: {PLAN.path('report_md')}"
    input:
        PLAN.all_figures(),
        REPORT_TABLES.values(),
        REPORT_OUTPUTS,
