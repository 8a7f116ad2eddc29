# halfcar-preview: rebuild every table, figure and the report of
# "Preview Control of Slow-active Suspension Systems" from its equations.
#   snakemake -c2                                  everything
#   snakemake -c2 figures/fig6_rsd_vs_speed.png    one figure and what it needs
#   snakemake -c2 --config vehicle=my_car.yaml     another car
import os

from snakemake.utils import min_version

min_version("9.0")

# Small matrices, jobs side by side: one BLAS thread per job (inherited by every job).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


configfile: "workflow/config.yaml"


report: "workflow/report/workflow.rst"


from halfcar.config import check_run_settings

# Validates the config and every data file it names before any job runs.
READINGS = check_run_settings(config, "workflow/schemas/config.schema.json")


include: "workflow/rules/common.smk"
include: "workflow/rules/models.smk"
include: "workflow/rules/synthesis.smk"
include: "workflow/rules/spectra.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        ALL_FIGURES,
        ALL_TABLES,
        "report/report.md",
        "report/report.tex",
        PDF_TARGETS,
