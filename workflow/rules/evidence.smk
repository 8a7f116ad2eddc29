# The reading search's tracked snapshot (make diagnosis): the paper run copies its diagnosis beside the ledger,
# matched to today's verdicts. Named runs (another car) have no reading search of their own.
from halfcar.glue.snapshots import folder as snapshot_folder

READINGS_SNAPSHOT = str(snapshot_folder("readings"))
_have_diagnosis = LAYOUT.run == "paper" and os.path.isfile(f"{READINGS_SNAPSHOT}/provenance.json")
DIAGNOSIS_SNAPSHOT = {key: ancient(f"{READINGS_SNAPSHOT}/{name}.csv") for key, name in
                      (("snap_diagnosis", "diagnosis"), ("snap_profile", "rho_r_profile"), ("snap_joint", "rho_r_joint"),
                       ("snap_effects", "diagnosis_readings"))} if _have_diagnosis else {}
if _have_diagnosis:
    DIAGNOSIS_SNAPSHOT["snap_provenance"] = ancient(f"{READINGS_SNAPSHOT}/provenance.json")
DIAGNOSIS_TABLES = {key: PLAN.path(key) for key in ("diagnosis", "rho_r_profile", "rho_r_joint", "diagnosis_readings")
                    } if _have_diagnosis else {}
REPORT_TABLES.update(DIAGNOSIS_TABLES)


EVIDENCE_FILES = dict(claims=DATA["claims"], wording_rules=DATA["wording_rules"])


CALIBRATION_PARAMS = dict(**settings("band_hz", "readings", "speeds", "search_n_freq"), candidates=config["rho_r_candidates"],
                          **design_params(PLAN.calibration_systems))


rule calibration:
    """Fit the slow-active rho_R to the calibration claims, and the held-out check (ambiguity A1)."""
    priority: 10  # the longest job the report waits for: before the figure jobs, which nothing waits for
    message:
        "rho_R calibration (ambiguity A1)"
    input:
        code=code_of("calibration"),
        preflight=PREFLIGHT,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        **EVIDENCE_FILES,
    output:
        search=REPORT_TABLES["rho_search"],
        check=REPORT_TABLES["calibration_check"],
        rows=PLAN.path("calibration_rows"),
    params:
        **CALIBRATION_PARAMS,
    log:
        f"{LOGS}/calibration.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/calibration.py"
