rule provenance:
    """What this run used: every data file with its SHA-256, the effective settings, the git commit and the versions."""
    input:
        **DATA,
    output:
        report(f"{LAYOUT.report}/provenance.json", caption="../report/provenance.rst", category="Provenance"),
    params:
        run=config["run"],
        settings=SETTINGS,
        git=GIT,
    log:
        f"{LOGS}/provenance.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/provenance.py"


rule report:
    """The Markdown and LaTeX report, every number read from generated files."""
    input:
        code=REPORT_CODE,
        **REPORT_TABLES,
        provenance=f"{LAYOUT.report}/provenance.json",
        figures=PLAN.all_figures(),
        md_template="report/templates/report.md.j2",
        tex_template="report/templates/report.tex.j2",
        captions=[f"workflow/report/{f.file}.rst" for f in PLAN.figures],
        bench=ancient(glob.glob("report/benchmarks/*.json")),
        study=ancient(glob.glob("report/studies/table1_pm10/claims_robustness.csv")),
    output:
        md=f"{LAYOUT.report}/report.md",
        tex=f"{LAYOUT.report}/report.tex",
    params:
        tables=list(REPORT_TABLES),
        settings=SETTINGS,
        layout=vars(LAYOUT),
    log:
        f"{LOGS}/report.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/report.py"


rule pdf:
    """Compile the LaTeX report (needs pdflatex and latexmk)."""
    input:
        tex=f"{LAYOUT.report}/report.tex",
        figures=PLAN.all_figures(),
    output:
        f"{LAYOUT.report}/report.pdf",
    params:
        folder=LAYOUT.report,
    log:
        f"{LOGS}/pdf.log",
    conda:
        CONDA_ENV
    shell:
        "( cd {params.folder} && SOURCE_DATE_EPOCH=${{SOURCE_DATE_EPOCH:-1700000000}} FORCE_SOURCE_DATE=1 "
        "latexmk -pdf -interaction=nonstopmode -halt-on-error -outdir=build report.tex ) > {log} 2>&1 "
        "&& mv {params.folder}/build/report.pdf {output}"
