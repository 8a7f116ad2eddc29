# Shared names, paths and parameters of the rules.
import glob
import math
import shutil
from pathlib import Path

DERIVED = "data/derived"
LOGS = f"{DERIVED}/logs"
DATA = {key: config[key] for key in ("vehicle", "road", "bump", "weights", "reference", "claims")}

CONTROLLED = ["sa_ic", "sa_ic_cr", "sa_ic_la", "sa_ic_cr_la", "fa_ic", "fa_ic_cr", "fa_ic_la", "fa_ic_cr_la"]
SPEED_SWEEP_SYSTEMS = ["passive", "sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr"]
PREVIEW_SWEEP_SYSTEMS = ["sa_ic_cr_la", "fa_ic_cr_la"]
BUMP_SYSTEMS = ["passive", "sa_ic", "sa_ic_cr_la", "fa_ic", "fa_ic_cr_la"]

FIGURES = ["fig_passive_psd", "fig4_psd_passive_active", "fig5_rms_improvements", "fig6_rsd_vs_speed",
           "fig7_psd_preview", "fig8_improvement_vs_preview_time", "fig9_bump_response"]
ALL_FIGURES = expand("figures/{name}.{ext}", name=FIGURES, ext=["png", "pdf"])
ALL_TABLES = [
    "report/tables/table4_passive_modes.csv",
    "report/tables/table5_passive_rms.csv",
    "report/tables/rms_v20.csv",
    "report/tables/bump_peaks.csv",
    "report/tables/ambiguities.csv",
    "report/tables/rho_r_search.csv",
    "report/tables/claims.csv",
]
HAVE_PDFLATEX = shutil.which("pdflatex") is not None and shutil.which("latexmk") is not None
PDF_TARGETS = ["report/report.pdf"] if HAVE_PDFLATEX else []
if not HAVE_PDFLATEX:
    print("halfcar: pdflatex/latexmk not found, building report.md and report.tex only. For the PDF: "
          "apt-get install texlive-latex-base texlive-latex-recommended latexmk lmodern", file=sys.stderr)


def settings(*keys):
    """The config values a rule depends on, as params (a change reruns the rule)."""
    return {key: config[key] for key in keys}

# The rho_R search evaluates hundreds of designs; a coarser grid keeps it quick
# (its RMS agree with the full grid to about 1e-4 relative, far below the scores' scale),
# with at least 160 points per decade of the band.
SEARCH_N_FREQ = max(400, math.ceil(160 * math.log10(config["band_hz"][1] / config["band_hz"][0])))

# Library code as rule inputs, so that editing the science reruns the
# computations and editing only the plotting reruns only the figures.
LIB = "src/halfcar"
PLOT_CODE = [f"{LIB}/plotting.py", f"{LIB}/io.py"]
REPORT_CODE = [f"{LIB}/report.py", f"{LIB}/io.py"]
SCIENCE_CODE = sorted(
    f for f in glob.glob(f"{LIB}/*.py") + glob.glob(f"{LIB}/schemas/*.json")
    if Path(f).name not in ("plotting.py", "report.py", "bench.py", "__init__.py")
)
