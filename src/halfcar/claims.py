"""The claims ledger: our value and a verdict for every claim of the paper.

Claims are data (``data/paper/claims.yaml``); each ``kind`` has one checker
that reads the pipeline's generated tables and returns our value, the verdict
and a note. Claims that depend on the evaluation road give one row per mode
(``<id>@paper``, ``<id>@exact``).

Verdict rules (the same for every claim of a kind):

* numeric (``paper_value`` with ``tolerance``): reproduced if within the
  tolerance, partly if within twice it, else not reproduced;
* threshold ("more than X"): reproduced if every value exceeds it, partly if
  every value at least has the stated sign, else not reproduced;
* band and comparison claims: reproduced if the statement holds on at least
  90 % of the band (or for every compared pair), partly if on at least half.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
import pandas as pd

from .ambiguity import best_rho_r, wheelbase_metrics
from .evaluation import EVALUATION_MODES
from .frequency import CRITERIA
from .systems import get

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"
CLAIM_COLUMNS = ["id", "claim", "paper_value", "reproduced_value", "unit", "tolerance", "verdict", "note"]
BAND_REPRODUCED, BAND_PARTLY = 0.9, 0.5
ALL_SIGNALS = ("FTD", "RTD", "FSD", "RSD", "HPA")


def _numeric_verdict(value: float, paper: float, tol: float, relative: bool) -> tuple[str, float]:
    err = (value - paper) / paper if relative else value - paper
    if abs(err) <= tol:
        return REPRODUCED, err
    return (PARTLY if abs(err) <= 2 * tol else NOT), err


def _fraction_verdict(fraction: float) -> str:
    return REPRODUCED if fraction >= BAND_REPRODUCED else PARTLY if fraction >= BAND_PARTLY else NOT


def _threshold_verdict(values: list[float], threshold: float) -> str:
    if all(v > threshold for v in values):
        return REPRODUCED
    return PARTLY if all(v > 0 for v in values) else NOT


def _as_list(x) -> list:
    return list(x) if isinstance(x, (list, tuple)) else [x]


def _row(claim: dict, suffix: str, paper_value, value, unit, tolerance, verdict, note) -> dict:
    return {"id": claim["id"] + suffix, "claim": claim["claim"], "paper_value": paper_value, "reproduced_value": value,
            "unit": unit, "tolerance": tolerance, "verdict": verdict, "note": f"{claim['where']}. {note}".strip()}


def _fmt(x: float) -> str:
    return f"{x:.4g}"


def check_table_value(claim, t, mode=None):
    table = t[claim["table"]]
    sel = table
    for k, v in claim["select"].items():
        sel = sel[sel[k] == v]
    if len(sel) != 1:
        raise KeyError(f"claim {claim['id']}: selection {claim['select']} matches {len(sel)} rows of {claim['table']}")
    value = float(sel[claim["column"]].iloc[0])
    rel = bool(claim.get("relative", False))
    verdict, err = _numeric_verdict(value, claim["paper_value"], claim["tolerance"], rel)
    tol = f"{100 * claim['tolerance']:g} %" if rel else f"{claim['tolerance']:g} {claim['unit']}"
    note = f"error {100 * err:+.2f} %" if rel else f"error {err:+.3g} {claim['unit']}"
    return [_row(claim, "", claim["paper_value"], _fmt(value), claim["unit"], tol, verdict, note)]


def check_psd_band(claim, t, mode):
    psd = t["psd"]
    f1, f2 = claim["band_hz"]
    fracs = []
    ref = psd[(psd.system == claim["reference"]) & (psd["mode"] == mode)]
    ref = ref[(ref.f_hz >= f1) & (ref.f_hz <= f2)]
    for sid in _as_list(claim["system"]):
        sub = psd[(psd.system == sid) & (psd["mode"] == mode)]
        sub = sub[(sub.f_hz >= f1) & (sub.f_hz <= f2)]
        ratio = sub[claim["criterion"]].to_numpy() / ref[claim["criterion"]].to_numpy()
        rel = claim["relation"]
        holds = {"below": lambda: ratio < 1, "above": lambda: ratio > 1,
                 "within": lambda: np.abs(np.log(ratio)) <= np.log(claim["factor"]),
                 "not_above": lambda: ratio <= claim["factor"]}[rel]()
        fracs.append(float(holds.mean()))
    frac = min(fracs)
    who = ", ".join(get(s).label for s in _as_list(claim["system"]))
    rel_text = {"below": "below", "above": "above", "within": f"within x{claim.get('factor', 1):g} of",
                "not_above": f"at most x{claim.get('factor', 1):g}"}[claim["relation"]]
    note = f"{who} {rel_text} {get(claim['reference']).label} on {100 * frac:.0f} % of {f1:g}-{f2:g} Hz (log grid)"
    return [_row(claim, f"@{mode}", "holds", f"{100 * frac:.0f} % of band", "% of band", f">= {100 * BAND_REPRODUCED:.0f} %",
                 _fraction_verdict(frac), note)]


def _impr(t, sid, mode):
    rms = t["rms"]
    row = rms[(rms.system == sid) & (rms["mode"] == mode)].iloc[0]
    return {c: float(row[f"{c}_impr_pct"]) for c in CRITERIA}


def check_rms_compare(claim, t, mode):
    diffs = []
    for c in claim["criteria"]:
        for b in claim["better"]:
            for w in claim["worse"]:
                diffs.append((c, b, w, _impr(t, b, mode)[c] - _impr(t, w, mode)[c]))
    margin = claim.get("margin_pct")
    ok = [(0 <= d <= margin) if margin is not None else d > 0 for *_, d in diffs]
    frac = sum(ok) / len(ok)
    verdict = REPRODUCED if all(ok) else PARTLY if frac >= 0.5 else NOT
    note = "; ".join(f"{c}: {get(b).label} {d:+.1f} pp vs {get(w).label}" for c, b, w, d in diffs)
    value = ", ".join(f"{d:+.1f}" for *_, d in diffs)
    tol = f"0..{margin:g} pp" if margin is not None else "> 0 pp"
    return [_row(claim, f"@{mode}", "holds", value, "pp difference", tol, verdict, note)]


def _speed_rows(t, sid, mode):
    df = t["speed"][sid]
    df = df[df["mode"] == mode].sort_values("speed")
    return df.speed.to_numpy(), [dict(zip(CRITERIA, r)) for r in df[list(CRITERIA)].to_numpy()]


def check_speed_metric(claim, t, mode):
    speeds, passive = _speed_rows(t, "passive", mode)
    s_ic, ic = _speed_rows(t, "sa_ic", mode)
    s_cr, cr = _speed_rows(t, "sa_ic_cr", mode)
    if not (np.array_equal(speeds, s_ic) and np.array_equal(speeds, s_cr)):
        raise ValueError("speed sweeps of passive, sa_ic and sa_ic_cr use different speeds")
    value = wheelbase_metrics(speeds, passive, ic, cr)[claim["metric"]]
    unit = claim["unit"]
    if "paper_range" in claim:
        lo, hi = claim["paper_range"]
        tol = claim["tolerance"]
        verdict = REPRODUCED if lo <= value <= hi else PARTLY if lo - tol <= value <= hi + tol else NOT
        return [_row(claim, f"@{mode}", f"{lo:g}-{hi:g}", _fmt(value), unit, f"range, +-{tol:g} for partly", verdict, "")]
    if "threshold" in claim:
        verdict = _threshold_verdict([value], claim["threshold"])
        return [_row(claim, f"@{mode}", f"> {claim['threshold']:g}", _fmt(value), unit, "threshold", verdict, "")]
    verdict, err = _numeric_verdict(value, claim["paper_value"], claim["tolerance"], False)
    return [_row(claim, f"@{mode}", claim["paper_value"], _fmt(value), unit, f"+-{claim['tolerance']:g} {unit}", verdict,
                 f"error {err:+.2f} {unit}")]


def _preview_impr(t, mode, tp):
    sweep = t["preview"]
    sub = sweep[(sweep["mode"] == mode) & np.isclose(sweep.preview_s, tp)]
    if len(sub) != 1:
        raise KeyError(f"preview sweep has no row at t_p = {tp:g} s ({mode})")
    row = sub.iloc[0]
    rms = t["rms"]
    base = rms[(rms.system == "sa_ic") & (rms["mode"] == mode)].iloc[0]
    return {c: 100.0 * (1.0 - row[c] / base[c]) for c in CRITERIA}


def check_preview_gain(claim, t, mode):
    impr = _preview_impr(t, mode, claim["preview_s"])
    values = [impr[c] for c in claim["criteria"]]
    value = ", ".join(f"{c} {impr[c]:.1f}" for c in claim["criteria"])
    if "paper_value" in claim:
        verdict, err = _numeric_verdict(values[0], claim["paper_value"], claim["tolerance"], False)
        return [_row(claim, f"@{mode}", claim["paper_value"], _fmt(values[0]), "%", f"+-{claim['tolerance']:g} %", verdict,
                     f"improvement over SA+IC at t_p = {claim['preview_s']:g} s, error {err:+.1f} pp")]
    verdict = _threshold_verdict(values, claim["threshold"])
    return [_row(claim, f"@{mode}", f"> {claim['threshold']:g}", value, "%", "threshold", verdict,
                 f"improvement over SA+IC at t_p = {claim['preview_s']:g} s")]


def check_preview_saturation(claim, t, mode):
    a, b = _preview_impr(t, mode, claim["from_s"]), _preview_impr(t, mode, claim["to_s"])
    gains = {c: b[c] - a[c] for c in claim["criteria"]}
    worst = max(gains.values())
    tol = claim["tolerance"]
    verdict = REPRODUCED if worst <= tol else PARTLY if worst <= 3 * tol else NOT
    note = "gain from {:g} to {:g} s: ".format(claim["from_s"], claim["to_s"]) + ", ".join(f"{c} {g:+.2f} pp" for c, g in gains.items())
    return [_row(claim, f"@{mode}", f"< {tol:g}", _fmt(worst), "pp", f"{tol:g} pp", verdict, note)]


def check_rms_best(claim, t, mode):
    rms = t["rms"]
    def val(sid, c):
        return float(rms[(rms.system == sid) & (rms["mode"] == mode)][c].iloc[0])
    rel = {c: 100.0 * (1.0 - val(claim["system"], c) / min(val(o, c) for o in claim["others"])) for c in claim["criteria"]}
    if "no_further_pct" in claim:
        lim = claim["no_further_pct"]
        ok = [abs(r) <= lim or r < 0 for r in rel.values()]
        tol = f"gain <= {lim:g} %"
    else:
        ok = [r >= -1e-9 for r in rel.values()]
        tol = "gain >= 0"
    verdict = REPRODUCED if all(ok) else PARTLY if sum(ok) >= len(ok) / 2 else NOT
    note = f"{get(claim['system']).label} vs best of " + ", ".join(get(o).label for o in claim["others"]) + ": " + \
        ", ".join(f"{c} {r:+.1f} %" for c, r in rel.items())
    return [_row(claim, f"@{mode}", "holds", ", ".join(f"{r:+.1f}" for r in rel.values()), "% gain", tol, verdict, note)]


def check_bump(claim, t, mode=None):
    peaks = t["bump"].set_index(["system", "signal"])
    signals = claim.get("signals", ALL_SIGNALS)
    ok, parts = [], []
    for sid in claim["systems"]:
        for sig in signals:
            a, b = peaks.loc[(sid, sig), claim["measure"]], peaks.loc[(claim["reference"], sig), claim["measure"]]
            ok.append(a < b if claim["relation"] == "below" else a > b)
            parts.append(f"{get(sid).label} {sig} {a:.3g} vs {b:.3g}")
    frac = sum(ok) / len(ok)
    verdict = REPRODUCED if all(ok) else PARTLY if frac >= 0.5 else NOT
    return [_row(claim, "", "holds", f"{sum(ok)}/{len(ok)}", "signals", "all", verdict,
                 f"{claim['measure']} vs {get(claim['reference']).label}: " + "; ".join(parts))]


def check_search_best(claim, t, mode=None):
    best = best_rho_r(t["rho_search"])
    used = t["weights"]["slow_active"].rhoR
    verdict = REPRODUCED if np.isclose(best, used) else NOT
    return [_row(claim, "", "-", f"{used:g} (best {best:g})", "m^-2", "equal", verdict, "consistency of the chosen reading")]


CHECKERS: dict[str, tuple[Callable, bool]] = {
    "table_value": (check_table_value, False),
    "psd_band": (check_psd_band, True),
    "rms_compare": (check_rms_compare, True),
    "speed_metric": (check_speed_metric, True),
    "preview_gain": (check_preview_gain, True),
    "preview_saturation": (check_preview_saturation, True),
    "rms_best": (check_rms_best, True),
    "bump": (check_bump, False),
    "search_best": (check_search_best, False),
}


def check_claims(claims: list[dict], tables: dict) -> pd.DataFrame:
    """The ledger (DESIGN.md columns) for ``claims`` against the generated ``tables``.

    ``tables`` keys: table4, table5, rms, psd, speed (dict system -> sweep),
    preview, bump, rho_search, weights.
    """
    rows = []
    seen = set()
    for claim in claims:
        if claim["id"] in seen:
            raise ValueError(f"duplicate claim id {claim['id']}")
        seen.add(claim["id"])
        try:
            checker, per_mode = CHECKERS[claim["kind"]]
        except KeyError:
            raise ValueError(f"claim {claim['id']}: unknown kind {claim['kind']!r}; known are {sorted(CHECKERS)}") from None
        for mode in (EVALUATION_MODES if per_mode else (None,)):
            rows.extend(checker(claim, tables, mode))
    return pd.DataFrame(rows, columns=CLAIM_COLUMNS)


def verdict_counts(ledger: pd.DataFrame) -> dict:
    return {v: int((ledger.verdict == v).sum()) for v in (REPRODUCED, PARTLY, NOT)}

