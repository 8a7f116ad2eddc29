"""The claims ledger and the ambiguity register (with the HPA readings and the sensitivity runs)."""
import pandas as pd

from halfcar.evidence.claims import Tables, check_claims, verdict_counts
from halfcar.evidence.diagnosis import matched_to_ledger
from halfcar.evidence.register import Context, build_register
from halfcar.evidence.sensitivity import hpa_readings
from halfcar.evidence.wording import load_rules
from halfcar.glue.io import write_csv, write_text
from halfcar.glue.job import case_of, job
from halfcar.params import load_bump, read_yaml_document
from halfcar.presentation.tables import markdown_table
from halfcar.systems import load_systems


def main(sm, log):
    p, i = sm.params, sm.input
    systems = load_systems()
    tables = Tables.from_files(systems, i.table4, i.table5, i.rms, i.psd, list(i.speed), list(i.preview), i.bump_peaks)
    ledger = check_claims(read_yaml_document(i.claims, "claims"), tables, load_rules(i.wording_rules))
    write_csv(sm.output.claims, ledger)
    write_text(sm.output.claims_md, markdown_table(ledger[["id", "paper_value", "reproduced_value", "unit", "verdict", "basis", "margin"]]) + "\n")
    log.info("validated %s, calibrated %s", verdict_counts(ledger), verdict_counts(ledger, "calibrated"))
    case = case_of(i, p)
    reference = read_yaml_document(i.reference, "reference")
    paper_pitch = next(m["wn_rad_s"] for m in reference["table4"]["modes"] if m["mode"] == "body_pitch")
    hpa = hpa_readings(case, p.speed, reference["table5"]["rms"]["HPA"]["value"], paper_pitch)
    write_csv(sm.output.hpa, hpa)
    read = {key: pd.read_csv(i[key]) for key in ("rho_search", "calibration_check", "shapes", "rms", "bump_peaks", "actuator_cost")}
    ctx = Context(case, load_bump(i.bump), systems, p.speed, p.preview_time, p.bump_speed, p.bump_preview_time, {**read, "hpa_readings": hpa})
    register, runs = build_register(read_yaml_document(i.entries, "ambiguity register"), ctx)
    write_csv(sm.output.register, register)
    write_csv(sm.output.sensitivity, runs)
    write_text(sm.output.register_md, markdown_table(register[["id", "reading_chosen", "effect"]]) + "\n")
    if "diagnosis" in sm.output.keys():  # the paper run, beside the reading search's snapshot
        write_csv(sm.output.diagnosis, matched_to_ledger(pd.read_csv(i.snap_diagnosis), ledger), allow_missing=True)
        for key, snap in (("rho_r_profile", "snap_profile"), ("rho_r_joint", "snap_joint"), ("diagnosis_readings", "snap_effects")):
            write_csv(sm.output[key], pd.read_csv(i[snap]), allow_missing=True)


job(snakemake, main)  # noqa: F821
