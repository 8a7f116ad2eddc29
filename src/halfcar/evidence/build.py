"""The evidence job's tables, from its input files: the claims ledger, the ambiguity register with the HPA
readings and the sensitivity runs, and (beside the reading search's snapshot) its diagnosis matched to today's
ledger."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ..model.case import Case
from ..model.params import load_bump, read_yaml_document
from ..model.systems import load_systems
from .claims import Tables, check_claims_and_previous
from .diagnosis import matched_to_ledger
from .statements import statements
from .register import Context, build_register
from .sensitivity import hpa_readings
from .wording import load_rules

# The tables the register reads, by input name.
REGISTER_INPUTS = ("rho_search", "calibration_check", "shapes", "rms", "bump_peaks", "actuator_cost")
# The reading search's snapshot, by input name, and the table each becomes beside the ledger.
SNAPSHOT_TABLES = {"snap_profile": "rho_r_profile", "snap_joint": "rho_r_joint", "snap_effects": "diagnosis_readings"}


def evidence_tables(files: Mapping[str, Any], case: Case, speed: float, preview_time: float, bump_speed: float,
                    bump_preview_time: float) -> dict[str, pd.DataFrame]:
    """The ledger (``claims``, with each row's verdict under the rules' previous revision), the statements
    (``statements``: one row per statement of the paper), the register (``register``, ``sensitivity``, ``hpa``)
    and, when ``files`` holds the reading search's snapshot (``snap_diagnosis`` ...), the diagnosis tables. ``files``: the evidence rule's inputs
    by name (``table4``, ``rms``, ``speed`` and ``preview`` lists of sweep files, ``claims``, ``entries`` ...);
    speeds in m/s, preview times in s."""
    systems = load_systems()
    tables = Tables.from_files(systems, files["table4"], files["table5"], files["rms"], files["psd"], list(files["speed"]),
                               list(files["preview"]), files["bump_peaks"])
    document = read_yaml_document(files["claims"], "claims")
    ledger = check_claims_and_previous(document, tables, load_rules(files["wording_rules"]))
    reference = read_yaml_document(files["reference"], "reference")
    paper_pitch = next(m["wn_rad_s"] for m in reference["table4"]["modes"] if m["mode"] == "body_pitch")
    hpa = hpa_readings(case, speed, reference["table5"]["rms"]["HPA"]["value"], paper_pitch)
    read = {key: pd.read_csv(files[key]) for key in REGISTER_INPUTS}
    ctx = Context(case, load_bump(files["bump"]), systems, speed, preview_time, bump_speed, bump_preview_time,
                  {**read, "hpa_readings": hpa})
    register, runs = build_register(read_yaml_document(files["entries"], "ambiguity register"), ctx)
    out = {"claims": ledger, "register": register, "sensitivity": runs, "hpa": hpa}
    if "snap_diagnosis" in files.keys():
        out["diagnosis"] = matched_to_ledger(pd.read_csv(files["snap_diagnosis"]), ledger)
        out.update({table: pd.read_csv(files[snap]) for snap, table in SNAPSHOT_TABLES.items()})
    out["statements"] = statements(ledger, document, out.get("diagnosis"))
    return out
