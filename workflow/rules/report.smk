

REPORT_INPUTS = {
    "rms": "report/tables/rms_v20.csv",
    "claims": "report/tables/claims.csv",
    "table4_compare": "report/tables/table4_compare.csv",
    "table5_compare": "report/tables/table5_compare.csv",
    "hpa_readings": "report/tables/hpa_readings.csv",
    "design_checks": "report/tables/design_checks.csv",
    "bump_peaks": "report/tables/bump_peaks.csv",
    "bump_integrator": "report/tables/bump_integrator_check.csv",
    "cross_check": "report/tables/passive_cross_check.csv",
    "ambiguities": "report/tables/ambiguities.csv",
    "rho_search": "report/tables/rho_r_search.csv",
}
# Committed snapshot of `make bench` (timings vary between runs, so the report
# quotes a fixed record rather than a fresh measurement).
BENCH_SNAPSHOT = {f"bench_{k}": f"report/benchmarks/{k}.json" for k in ("engine", "pipeline", "sweeps")
                  if Path(f"report/benchmarks/{k}.json").is_file()}


rule report:
    """The Markdown and LaTeX report, every number read from generated files."""
    input:
        code=REPORT_CODE,
        **REPORT_INPUTS,
        **BENCH_SNAPSHOT,
        figures=ALL_FIGURES,
        md_template="report/templates/report.md.j2",
        tex_template="report/templates/report.tex.j2",
    output:
        md="report/report.md",
        tex="report/report.tex",
    params:
        tables=list(REPORT_INPUTS) + list(BENCH_SNAPSHOT),
        **settings("speed", "preview_time", "band_hz", "n_freq", "bump_speed", "bump_preview_time"),
    log:
        f"{LOGS}/report.log",
    script:
        "../scripts/report.py"


rule pdf:
    """Compile the LaTeX report (needs pdflatex and latexmk)."""
    input:
        tex="report/report.tex",
        figures=ALL_FIGURES,
    output:
        "report/report.pdf",
    log:
        f"{LOGS}/pdf.log",
    shell:
        "cd report && SOURCE_DATE_EPOCH=${{SOURCE_DATE_EPOCH:-1700000000}} FORCE_SOURCE_DATE=1 "
        "latexmk -pdf -interaction=nonstopmode -halt-on-error -outdir=build report.tex > ../{log} 2>&1 "
        "&& mv build/report.pdf report.pdf"
