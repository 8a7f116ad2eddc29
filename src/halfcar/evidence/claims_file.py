"""The claims file checked before any job runs: every claim names a known kind and rule, and only its kind's keys.

Kept apart from :mod:`halfcar.evidence.claims` so that checking the file at
start-up imports no numerics.
"""

from __future__ import annotations

from typing import Any, Mapping

from ..criteria import CRITERIA
from ..params import InputError, did_you_mean, unknown_key
from ..systems import System
from .wording import RULE_PARAMETERS, Rules

# What the claims read from the sweeps, whatever the figures show (the pipeline computes these too).
SA_WHEELBASE = ("passive", "sa_ic", "sa_ic_cr")  # the systems of the Fig 6 / conclusion 1 statements
PREVIEW_SYSTEM, PREVIEW_BASELINE = "sa_ic_cr_la", "sa_ic"  # Fig 8: combined preview against no preview
SPEED_7P5 = 7.5  # conclusion 1
BAND_7_10 = (7.0, 10.0)  # Fig 6: "from 7 to 10 m/s"

COMMON = {"id", "where", "claim", "kind", "rule"}
BAND = {"band_hz", "band"}
KINDS: dict[str, tuple[set[str], set[str]]] = {  # kind -> (required keys, optional keys)
    "table_value": ({"table", "select", "column", "paper_value", "unit"}, set()),
    "psd_band": ({"systems", "reference", "criterion", "relation"}, BAND | {"strength"}),
    "band_rms": ({"systems", "reference", "criterion"}, BAND | {"one_sided"}),
    "peak_count": ({"systems", "criterion", "count"}, BAND),
    "rms_pairs": ({"better", "than", "criteria"}, {"pairs"}),
    "rms_best_other": ({"system", "others", "criteria"}, {"one_sided"}),
    "speed_metric": ({"metric", "unit"}, {"paper_value", "range", "criterion"}),
    "preview_gain": ({"criteria", "preview_s"}, {"paper_value"}),
    "preview_saturation": ({"criteria", "from_s"}, {"one_sided"}),
    "bump": ({"better", "than", "measure"}, {"signals", "pairs"}),
}
SYSTEM_KEYS = ("systems", "reference", "better", "than", "system", "others")
CALIBRATION_KEYS = {"parameter", "fit", "held_out"}


def _systems_named(value: Any) -> list[str]:
    if isinstance(value, str):
        return [] if value.startswith("tag:") else [value]
    return [v for v in value] if isinstance(value, list) else []


def check_document(document: Any, rules: Rules, systems: Mapping[str, System], source: str) -> None:
    """Raise an :class:`InputError` naming ``source``, the claim id and the key of the first problem."""
    if not isinstance(document, Mapping) or not isinstance(document.get("claims"), list):
        raise InputError(source, "claims", "<missing>", "must hold a list of claims")
    for key in document:
        if key not in ("claims", "calibration"):
            raise InputError(source, str(key), document[key], unknown_key(key, ("calibration", "claims")))
    seen: set[str] = set()
    for i, claim in enumerate(document["claims"]):
        if not isinstance(claim, Mapping) or not isinstance(claim.get("id"), str):
            raise InputError(source, f"claims[{i}].id", claim.get("id") if isinstance(claim, Mapping) else claim, "every claim needs an id")
        cid = claim["id"]
        if cid in seen:
            raise InputError(source, f"{cid}.id", cid, "must be unique (another claim has this id)")
        seen.add(cid)
        if "rule" not in claim:
            raise InputError(source, f"{cid}.rule", "<missing>", f"every claim names a wording rule: one of {sorted(RULE_PARAMETERS)}")
        if claim["rule"] not in rules.params:
            raise InputError(source, f"{cid}.rule", claim["rule"], f"must be a rule of {rules.source}: one of {sorted(rules.params)}")
        kind = claim.get("kind")
        if kind not in KINDS:
            raise InputError(source, f"{cid}.kind", kind, f"must be one of {sorted(KINDS)}")
        required, optional = KINDS[kind]
        for key in claim:
            if key not in COMMON | required | optional:
                raise InputError(source, f"{cid}.{key}", claim[key],
                                 f"unknown key for kind {kind};{did_you_mean(key, COMMON | required | optional)} "
                                 f"allowed keys are {sorted(COMMON | required | optional)}")
        for key in sorted(COMMON | required):
            if key not in claim:
                raise InputError(source, f"{cid}.{key}", "<missing>", f"required key for kind {kind} is missing")
        if BAND <= set(optional) and kind != "band_rms" and not (BAND & set(claim)):
            raise InputError(source, f"{cid}.band", "<missing>", "give band_hz: [low, high] or band: <named band>")
        if "band" in claim and claim["band"] not in rules.bands:
            raise InputError(source, f"{cid}.band", claim["band"], f"must be a named band of {rules.source}: {sorted(rules.bands)}")
        for key in SYSTEM_KEYS:
            for sid in _systems_named(claim.get(key, [])):
                if sid not in systems:
                    raise InputError(source, f"{cid}.{key}", sid, f"is not a system of the systems table ({sorted(systems)})")
        for key in ("criterion", "criteria", "signals"):
            names = claim.get(key, [])
            for c in ([names] if isinstance(names, str) else names):
                if c not in CRITERIA:
                    raise InputError(source, f"{cid}.{key}", c, f"must be one of {list(CRITERIA)}")
    calibration = document.get("calibration", {})
    for key in calibration:
        if key not in CALIBRATION_KEYS:
            raise InputError(source, f"calibration.{key}", calibration[key], unknown_key(key, CALIBRATION_KEYS))
    for key in ("fit", "held_out"):
        for cid in calibration.get(key, []):
            if cid not in seen:
                raise InputError(source, f"calibration.{key}", cid, "names no claim of this file")


def required_sweep_points(document: Mapping[str, Any]) -> dict[str, set[float]]:
    """The preview times the claims read from the preview sweep (s)."""
    times: set[float] = set()
    for claim in document["claims"]:
        for key in ("preview_s", "from_s"):
            if key in claim:
                times.add(float(claim[key]))
    return {"preview_times": times}
