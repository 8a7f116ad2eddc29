"""The claims file checked before any job runs, and what the pipeline must compute for it.

Every claim names a known kind and rule, and only its kind's keys. The systems, speeds and preview times a
claim reads are written in the claim (``data/paper/claims.yaml``): the pipeline's sweeps and the settings'
checks ask this module which ones (:func:`swept_systems`, :func:`required_sweep_points`), so no id or
speed of the paper is typed into the code.

Kept apart from :mod:`halfcar.evidence.claims` so that checking the file at start-up imports no numerics.
"""

from __future__ import annotations

from typing import Any, Iterable, Mapping

from ..model.criteria import CRITERIA
from ..model.params import InputError, check_keys, did_you_mean, unknown_key
from ..model.systems import System
from .wording import RULE_PARAMETERS, Rules

COMMON = {"id", "name", "where", "claim", "kind", "rule"}
BAND = {"band_hz", "band"}
WHEELBASE = {"preview", "baseline", "reference"}  # the speed claims: the design with Cr, the one without, the passive car
KINDS: dict[str, tuple[set[str], set[str]]] = {  # kind -> (required keys, optional keys)
    "table_value": ({"table", "select", "column", "paper_value", "unit"}, set()),
    "psd_band": ({"systems", "reference", "criterion", "relation"}, BAND | {"strength"}),
    "band_rms": ({"systems", "reference", "criterion"}, BAND | {"one_sided"}),
    "peak_count": ({"systems", "criterion", "count"}, BAND | {"peaks_in", "dominant"}),
    "rms_pairs": ({"better", "than", "criteria"}, {"pairs"}),
    "rms_best_other": ({"system", "others", "criteria"}, {"one_sided"}),
    "speed_metric": ({"metric", "unit"} | WHEELBASE, {"paper_value", "range", "criterion", "criteria", "at_speed", "over_speeds"}),
    "preview_gain": ({"system", "baseline", "criteria", "preview_s"}, {"paper_value"}),
    "preview_saturation": ({"system", "criteria", "from_s"}, {"one_sided"}),
    "bump": ({"better", "than", "measure"}, {"signals", "pairs"}),
}
# What each speed metric needs besides the systems (halfcar.evidence.claims.SPEED_METRICS computes them).
SPEED_METRICS = {"limit_speed": {"criterion"}, "peak_improvement": {"criterion", "over_speeds"}, "peak_speed": {"criterion"},
                 "gain_at_speed": {"criterion", "at_speed"}, "loss_at_speed": {"criterion", "at_speed"},
                 "change_at_speed": {"criteria", "at_speed"}, "lead_at_speed": {"criterion", "at_speed"}}
SYSTEM_KEYS = ("systems", "reference", "better", "than", "system", "others", "preview", "baseline")
CALIBRATION_KEYS = {"entry", "parameter", "how", "fit", "held_out"}
SEARCHED_PARAMETER = "slow_active.rhoR"  # the calibration the pipeline searches (the others were chosen by hand)


def id_list(value: Any) -> list[str]:
    """One id or a list of ids (a claim's systems or criteria) as a list; anything else (absent) as none."""
    return [value] if isinstance(value, str) else list(value) if isinstance(value, (list, tuple)) else []


def check_document(document: Any, rules: Rules, systems: Mapping[str, System], source: str) -> None:
    """Raise an :class:`InputError` naming ``source``, the claim id and the key of the first problem."""
    if not isinstance(document, Mapping) or not isinstance(document.get("claims"), list):
        raise InputError(source, "claims", "<missing>", "must hold a list of claims")
    for key in document:
        if key not in ("claims", "calibrations"):
            raise InputError(source, str(key), document[key], unknown_key(key, ("calibrations", "claims")))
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
        if kind == "speed_metric":
            metric = claim["metric"]
            if metric not in SPEED_METRICS:
                raise InputError(source, f"{cid}.metric", metric, f"must be one of {sorted(SPEED_METRICS)};{did_you_mean(metric, SPEED_METRICS)}")
            for key in sorted(SPEED_METRICS[metric]):
                if key not in claim:
                    raise InputError(source, f"{cid}.{key}", "<missing>", f"the metric {metric} needs it")
        if BAND <= set(optional) and kind != "band_rms" and not (BAND & set(claim)):
            raise InputError(source, f"{cid}.band", "<missing>", "give band_hz: [low, high] or band: <named band>")
        for key in ("band", "peaks_in"):
            if key in claim and claim[key] not in rules.bands:
                raise InputError(source, f"{cid}.{key}", claim[key], f"must be a named band of {rules.source}: {sorted(rules.bands)}")
        if "dominant" in claim and not isinstance(claim["dominant"], bool):
            raise InputError(source, f"{cid}.dominant", claim["dominant"], "must be true or false")
        for key in SYSTEM_KEYS:
            for sid in id_list(claim.get(key, [])):
                if sid not in systems:
                    raise InputError(source, f"{cid}.{key}", sid, f"is not a system of the systems table ({sorted(systems)})")
        for key in ("criterion", "criteria", "signals"):
            for c in id_list(claim.get(key, [])):
                if c not in CRITERIA:
                    raise InputError(source, f"{cid}.{key}", c, f"must be one of the paper's criteria {list(CRITERIA)}")
    calibrations = document.get("calibrations", [])
    if not isinstance(calibrations, list):
        raise InputError(source, "calibrations", calibrations, "must be a list of calibrations")
    for i, cal in enumerate(calibrations):
        where = f"calibrations[{i}]"
        if not isinstance(cal, Mapping):
            raise InputError(source, where, cal, "must be a mapping with keys " + ", ".join(sorted(CALIBRATION_KEYS)))
        check_keys(cal, source, where, CALIBRATION_KEYS, ("entry", "parameter", "how", "fit"))
        for key in ("fit", "held_out"):
            for cid in cal.get(key, []):
                if cid not in seen:
                    raise InputError(source, f"{where}.{key}", cid, "names no claim of this file")


def calibrations(document: Mapping[str, Any]) -> list[Mapping[str, Any]]:
    """The file's calibrations (each: entry, parameter, how, fit, held_out)."""
    return list(document.get("calibrations", []))


def searched_calibration(document: Mapping[str, Any]) -> Mapping[str, Any]:
    """The calibration the pipeline searches (the slow-active rho_R)."""
    for cal in calibrations(document):
        if cal["parameter"] == SEARCHED_PARAMETER:
            return cal
    return {"entry": "", "parameter": SEARCHED_PARAMETER, "how": "", "fit": [], "held_out": []}


def calibration_systems(document: Mapping[str, Any]) -> list[str]:
    """The systems the rho_R search designs: those whose speed sweeps its calibration claims (fit and held out) read."""
    cal = searched_calibration(document)
    return swept_systems(document, set(cal["fit"]) | set(cal["held_out"]))["speed"]


def _claims_of(document: Mapping[str, Any], kinds: Iterable[str]) -> list[Mapping[str, Any]]:
    kinds = set(kinds)
    return [c for c in document["claims"] if c["kind"] in kinds]


def swept_systems(document: Mapping[str, Any], only: set[str] | None = None) -> dict[str, list[str]]:
    """The systems whose speed sweep (``speed``), preview sweep (``preview``) and bump response (``bump``) the
    claims read, in file order (``only``: of those claim ids)."""
    def pick(kinds, keys):
        out: list[str] = []
        for c in _claims_of(document, kinds):
            if only is None or c["id"] in only:
                out += [c[k] for k in keys if k in c and c[k] not in out]
        return list(dict.fromkeys(out))

    return {"speed": pick(("speed_metric",), ("reference", "baseline", "preview")),
            "preview": pick(("preview_gain", "preview_saturation"), ("system",)),
            "bump": list(dict.fromkeys(sid for c in _claims_of(document, ("bump",)) if only is None or c["id"] in only
                                       for key in ("better", "than") for sid in id_list(c[key])))}


def required_sweep_points(document: Mapping[str, Any]) -> dict[str, set[float]]:
    """The preview times (s) and speeds (m/s) the claims read from the sweeps."""
    times: set[float] = set()
    speeds: set[float] = set()
    for claim in document["claims"]:
        for key in ("preview_s", "from_s"):
            if key in claim:
                times.add(float(claim[key]))
        if "at_speed" in claim:
            speeds.add(float(claim["at_speed"]))
    return {"preview_times": times, "speeds": speeds}


def compared_systems(document: Mapping[str, Any]) -> list[str]:
    """The systems the claims compare at the nominal speed (``rms_pairs``), in file order: a study's headline."""
    return list(dict.fromkeys(sid for c in _claims_of(document, ("rms_pairs",)) for key in ("better", "than") for sid in id_list(c[key])))
