# The tracked snapshot of the 1,000-car study (make study), quoted by the report when present.
STUDY_SNAPSHOT = str(snapshot_folder("table1_pm10"))  # snapshot_folder: evidence.smk
# What the ledger and the register read, and their tables: rule report writes them first, then the report.
EVIDENCE_INPUTS = dict(
    preflight=PREFLIGHT,
    vehicle=DATA["vehicle"],
    road=DATA["road"],
    weights=DATA["weights"],
    bump=DATA["bump"],
    reference=DATA["reference"],
    entries=DATA["ambiguities"],
    **EVIDENCE_FILES,
    table4=REPORT_TABLES["table4"],
    table5=REPORT_TABLES["table5"],
    rms=REPORT_TABLES["rms"],
    psd=PLAN.path("psd_nominal"),
    speed=PLAN.files("speed_sweeps"),
    preview=PLAN.files("preview_sweeps"),
    bump_peaks=REPORT_TABLES["bump_peaks"],
    rho_search=REPORT_TABLES["rho_search"],
    calibration_check=REPORT_TABLES["calibration_check"],
    shapes=REPORT_TABLES["shapes"],
    actuator_cost=REPORT_TABLES["actuator_cost"],
    **DIAGNOSIS_SNAPSHOT,
)
EVIDENCE_OUTPUTS = dict(
    **DIAGNOSIS_TABLES,
    claims=report(REPORT_TABLES["claims"], caption="../report/claims.rst", category="Claims ledger"),
    claims_md=PLAN.path("claims_md"),
    statements=report(REPORT_TABLES["statements"], caption="../report/statements.rst", category="Claims ledger"),
    register=report(REPORT_TABLES["ambiguities"], caption="../report/ambiguities.rst", category="Ambiguity register"),
    register_md=PLAN.path("ambiguities_md"),
    hpa=REPORT_TABLES["hpa_readings"],
    sensitivity=PLAN.path("sensitivity"),
)

# The report's tables that its own job writes first (the ledger's and the register's).
LEDGER_PATHS = {str(path) for path in EVIDENCE_OUTPUTS.values()}
# (Named apart from the ledger's inputs, some of which are the same files: the report reads params.tables.)
REPORT_INPUT_TABLES = {f"table_{key}": path for key, path in REPORT_TABLES.items() if path not in LEDGER_PATHS}
REPORT_PARAMS = dict(
    **CASE,
    **NOMINAL,
    **settings("bump_speed", "bump_preview_time"),
    figures=[{"id": f.id, "file": f.file, "png": PLAN.figure_paths(f)[0]} for f in PLAN.figures],
    tables=REPORT_TABLES,
    data=DATA,
    run=config["run"],
    git=GIT,
    settings=SETTINGS,
    layout=vars(LAYOUT),
)


# The tracked files the report quotes (the benchmarks, the studies' snapshots), by input name.
REPORT_SNAPSHOT_FILES = dict(
    bench=glob.glob("report/benchmarks/*.json"),
    study=glob.glob(f"{STUDY_SNAPSHOT}/claims_robustness.csv"),
    study_provenance=glob.glob(f"{STUDY_SNAPSHOT}/provenance.json"),
    snapshots=glob.glob("report/snapshots/*/provenance.json"),
    **({"snap_figure": f"{READINGS_SNAPSHOT}/rho_r_profile.png"} if DIAGNOSIS_TABLES else {}),
)


rule report:
    """The claims ledger (our value and a computed verdict for every checkable statement of the paper) and the
    ambiguity register (generated effects, the HPA readings, the sensitivity runs), then the Markdown and LaTeX
    report, every number read from generated files, and the run's provenance: every data file with its SHA-256,
    the effective settings, the git commit and the versions. One job: the report is the ledger's only reader and
    a job start costs 0.4 s. The figures are not its inputs: it names their files from the figure table and
    reads none of them, so it is written while the last figures are drawn (`all` and the PDF wait for them)."""
    message:
        "claims ledger, ambiguity register and the report (Markdown, LaTeX, provenance)"
    input:
        code=code_of("report"),
        **EVIDENCE_INPUTS,
        **REPORT_INPUT_TABLES,
        data=list(DATA.values()),
        template="report/templates/report.j2",
        run_template="report/templates/run.j2",
        dictionary="workflow/tables.yaml",
        captions=[f"workflow/report/{f.file}.rst" for f in PLAN.figures],
        **{key: ancient(files) for key, files in REPORT_SNAPSHOT_FILES.items()},
    output:
        **EVIDENCE_OUTPUTS,
        md=PLAN.path("report_md"),
        tex=PLAN.path("report_tex"),
        provenance=report(PLAN.path("provenance"), caption="../report/provenance.rst", category="Provenance"),
        datapackage=PLAN.path("datapackage"),
    params:
        **REPORT_PARAMS,
        snapshots_read=tracked(REPORT_SNAPSHOT_FILES.values()),
    log:
        f"{LOGS}/report.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/report.py"


rule pdf:
    """Compile the LaTeX report (needs pdflatex and latexmk)."""
    message:
        "report PDF (latexmk)"
    input:
        tex=PLAN.path("report_tex"),
        figures=PLAN.all_figures(),
    output:
        PLAN.path("report_pdf"),
    params:
        folder=lambda wc, input: os.path.dirname(input.tex),
    log:
        f"{LOGS}/pdf.log",
    conda:
        CONDA_ENV
    shell:
        "( cd {params.folder} && SOURCE_DATE_EPOCH=${{SOURCE_DATE_EPOCH:-1700000000}} FORCE_SOURCE_DATE=1 "
        "latexmk -pdf -interaction=nonstopmode -halt-on-error -outdir=build report.tex ) > {log} 2>&1 "
        "&& mv {params.folder}/build/report.pdf {output}"
