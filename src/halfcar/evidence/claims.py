"""The claims ledger: our value and a computed verdict for every checkable statement of the paper.

Claims are data (``data/paper/claims.yaml``). Each names a ``kind`` (which
quantity is computed, by one checker below, from the pipeline's tables) and a
``rule`` (how the paper's words are judged, :mod:`halfcar.evidence.wording`).
Kinds that depend on the evaluation road give one row per evaluation mode
(``<id>@paper``, ``@pade``, ``@exact``). Claims a calibration of the file was
fitted to (the slow-active rho_R, the seat side) are ``calibrated`` and the
rest ``validated``; only validated rows count as evidence. Every system, speed
and preview time a checker reads comes from its claim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..model.criteria import CRITERIA
from ..model.frames import read_table
from ..model.road import EVALUATION_MODES
from ..model.systems import System
from .claims_file import calibrations, id_list
from .wording import NOT, PARTLY, REPRODUCED, VERDICTS, Case, Judgement, Rules, combine, fmt, judge_cases, judge_value, requirement

# unit: of reproduced_value (empty when the value's text carries its units); margin_unit: of the margin, the rule's own
# evidence: the case that decides the verdict in words, with what the rule needs of it; evidence_value its value in
# evidence_unit; verdict_previous: the verdict under the rules' previous revision (the report's before and after)
CLAIM_COLUMNS = ["id", "claim", "paper_value", "reproduced_value", "unit", "tolerance", "verdict", "basis", "margin", "margin_unit",
                 "note", "rule", "cases", "evidence", "evidence_value", "evidence_unit", "verdict_previous"]
DIMENSIONLESS = "-"  # the claims file's word for a ratio without unit
CALIBRATED, VALIDATED = "calibrated", "validated"


@dataclass
class Tables:
    """The pipeline's tables, indexed for the checkers (built once per ledger)."""

    table4: pd.DataFrame
    table5: pd.DataFrame
    rms: dict  # (system, mode) -> {criterion: rms}
    psd: dict  # (system, mode) -> (f_hz, {criterion: psd})
    speed: dict  # system -> mode -> (speeds, {criterion: rms})
    preview: dict  # (system, mode) -> (preview_s, {criterion: rms})
    bump: dict  # (system, signal) -> row
    systems: Mapping[str, System]
    band_hz: tuple[float, float] = (0.1, 30.0)

    @classmethod
    def from_frames(cls, systems, table4=None, table5=None, rms=None, psd=None, speed: Mapping[str, pd.DataFrame] | None = None,
                    preview=None, bump=None) -> "Tables":
        """Index the tables (``None`` for a table no claim at hand reads)."""
        empty = pd.DataFrame(columns=["system", "mode", "preview_s", "signal", *CRITERIA])
        rms, psd, preview, bump = (empty if t is None else t for t in (rms, psd, preview, bump))
        rms_d = {(r.system, r.mode): {c: float(getattr(r, c)) for c in CRITERIA} for r in rms.itertuples(index=False)}
        psd_d = {}
        for (sid, mode), sub in psd.groupby(["system", "mode"], sort=False):
            psd_d[(sid, mode)] = (sub.f_hz.to_numpy(), {c: sub[c].to_numpy() for c in CRITERIA})
        speed_d = {}
        for sid, df in (speed or {}).items():
            speed_d[sid] = {}
            for mode, sub in df.groupby("mode", sort=False):
                sub = sub.sort_values("speed")
                speed_d[sid][mode] = (sub.speed.to_numpy(), {c: sub[c].to_numpy() for c in CRITERIA})
        prev_d = {}
        for key, sub in preview.groupby(["system", "mode"], sort=False):
            sub = sub.sort_values("preview_s")
            prev_d[key] = (sub.preview_s.to_numpy(), {c: sub[c].to_numpy() for c in CRITERIA})
        bump_d = {(r["system"], r["signal"]): r for r in bump.to_dict("records")}
        f = next(iter(psd_d.values()))[0] if psd_d else np.array([0.1, 30.0])  # the analysis band
        return cls(table4, table5, rms_d, psd_d, speed_d, prev_d, bump_d, systems, (float(f[0]), float(f[-1])))

    @classmethod
    def from_files(cls, systems, table4, table5, rms, psd, speed: list, preview: list, bump) -> "Tables":
        """Index the pipeline's tables (CSV or ``.npz`` files; ``speed``: the speed sweeps, one file per system)."""
        read = read_table
        sweeps = {}
        for path in speed:
            df = read(path)
            sweeps[str(df.system.iloc[0])] = df
        previews = pd.concat([read(p) for p in preview], ignore_index=True)
        return cls.from_frames(systems, read(table4), read(table5), read(rms), read(psd), sweeps, previews, read(bump))


# --------------------------------------------------------------------------- helpers


def pairs_of(claim: Mapping, systems: Mapping[str, System]) -> list[tuple[str, str]]:
    """The (better, than) pairs a sentence covers: every combination with ``pairs: all``, else matched by position."""
    better, than = id_list(claim["better"]), id_list(claim["than"])
    if claim.get("pairs") == "all":
        return [(b, t) for b in better for t in than if b != t]
    if len(better) != len(than):
        raise ValueError(f"claim {claim['id']}: 'better' and 'than' lists differ in length ({better} vs {than})")
    return list(zip(better, than))


def label(sid: str, systems: Mapping[str, System]) -> str:
    return systems[sid].label if sid in systems else sid


def band_of(claim: Mapping, rules: Rules) -> tuple[tuple[float, float], bool]:
    """The claim's band (Hz) and whether its edges are stated by the paper (named bands have no stated edges)."""
    if "band_hz" in claim:
        return (float(claim["band_hz"][0]), float(claim["band_hz"][1])), True
    return rules.bands[claim["band"]], False


def band_mean_square(f: np.ndarray, S: np.ndarray, band: tuple[float, float]) -> float:
    """``integral S dw`` over ``band`` (Hz; trapezoid on the grid's points inside, ends interpolated)."""
    inside = (f > band[0]) & (f < band[1])
    grid = np.concatenate([[band[0]], f[inside], [band[1]]])
    return float(np.trapezoid(np.interp(grid, f, S), 2.0 * np.pi * grid))


def row(claim: Mapping, suffix: str, j: Judgement, unit: str, note: str, value_unit: str | None = None) -> dict:
    """One ledger row; ``unit`` is the margin's (the rule's own), ``value_unit`` the value's when it differs. Its
    evidence is the judgement's deciding case (:meth:`~halfcar.evidence.wording.Judgement.deciding`)."""
    value_unit = unit if value_unit is None else value_unit
    deciding = j.deciding()
    evidence = {"evidence": f"{deciding.text}; {deciding.need}" if deciding.need else deciding.text,
                "evidence_value": deciding.value, "evidence_unit": "" if deciding.unit == DIMENSIONLESS else deciding.unit} \
        if deciding is not None else {"evidence": "", "evidence_value": math.nan, "evidence_unit": ""}
    return {"id": claim["id"] + suffix, "claim": claim["claim"], "paper_value": j.paper, "reproduced_value": j.value,
            "unit": "" if value_unit == DIMENSIONLESS else value_unit, "tolerance": j.tolerance, "verdict": j.verdict, "basis": "",
            "margin": j.margin, "margin_unit": "" if unit == DIMENSIONLESS else unit,
            "note": f"{claim.get('where', '')}. {note}".strip(), "rule": claim["rule"], "cases": j.holding, **evidence,
            "verdict_previous": ""}


def single(rules: Rules, rule: str, value: float, paper, label: str, text: str, unit: str, one_sided: str | None = None) -> Judgement:
    """The judgement of a claim with one value (``unit`` the value's): one case, worded ``text``."""
    verdict, margin, tolerance, paper_text = judge_value(rules, rule, value, paper, one_sided)
    case = Case(label, value, verdict, margin, text, need=requirement(rules, rule, paper, one_sided, unit), unit=unit)
    return Judgement(verdict, margin, tolerance, paper_text, fmt(value), [case])


def case_note(j: Judgement) -> str:
    return "; ".join(f"{c.text} ({c.verdict})" for c in j.cases) if len(j.cases) > 1 else ""


def suffix(mode: str | None) -> str:
    return f"@{mode}" if mode else ""


# --------------------------------------------------------------------------- checkers


def check_table_value(claim, T: Tables, rules: Rules, mode=None) -> dict:
    table = T.table4 if claim["table"] == "table4" else T.table5
    sel = table
    for k, v in claim["select"].items():
        sel = sel[sel[k] == v]
    if len(sel) != 1:
        raise KeyError(f"claim {claim['id']}: selection {claim['select']} matches {len(sel)} rows of {claim['table']}")
    value = float(sel[claim["column"]].iloc[0])
    unit = "" if claim["unit"] == DIMENSIONLESS else f" {claim['unit']}"
    error = 100 * (value / claim["paper_value"] - 1)
    j = single(rules, claim["rule"], value, claim["paper_value"], claim["id"],
               f"ours {fmt(value)}{unit} against the paper's {claim['paper_value']:g}{unit} ({error:+.2f} %)", claim["unit"])
    return row(claim, "", replace(j, paper=f"{claim['paper_value']:g}"), claim["unit"], f"error {error:+.2f} %")


def _transition(f: np.ndarray, holds: np.ndarray, edge: float, upward: bool) -> float:
    """Where the relation stops holding near a stated edge: the frequency of the change of ``holds`` nearest
    the edge on the side away from the band (``upward``: an upper edge)."""
    k = int(np.searchsorted(f, edge))
    k = min(max(k, 0), f.size - 1)
    inside = holds[k]
    step = 1 if upward else -1
    i = k
    # from the edge, walk away from the band while it holds, or into the band while it does not
    direction = step if inside else -step
    while 0 <= i + direction < f.size and holds[i + direction] == inside:
        i += direction
    return float(f[i])


def relation_holds(ratio: np.ndarray, relation: str, rules: Rules, cid: str, visible_pct: float = 0.0) -> np.ndarray:
    """Where a PSD ratio (system / reference) satisfies the claim's relation: below or above, the amplitude
    spectra (square roots of the PSDs) apart by more than ``visible_pct`` (%; 0: any difference), or comparable
    (the amplitude spectra within the ``comparable`` tolerance)."""
    amplitude = np.sqrt(ratio)
    if relation == "below":
        return amplitude < 1.0 - visible_pct / 100.0
    if relation == "above":
        return amplitude > 1.0 + visible_pct / 100.0
    if relation == "comparable":
        return np.abs(amplitude - 1.0) <= rules["comparable"]["tolerance_pct"] / 100.0
    raise ValueError(f"claim {cid}: relation {relation!r} is not below, above or comparable")


def frequency_range_case(who: str, f: np.ndarray, holds: np.ndarray, band: tuple[float, float], stated: bool,
                         analysis_band: tuple[float, float], rules: Rules) -> Case:
    """One system's ``frequency_range`` test, coverage and edges together (one case, as the rule defines it).

    Passes as stated when the relation holds on at least ``min_fraction`` of the band (log-spaced points) and
    every stated edge inside the analysis band lies within a factor ``edge_factor`` of where the relation
    stops holding; half as demanding: half the fraction and the factor squared (twice the distance in octaves).
    The margin, in % of the band's log width, is the smaller of the coverage's and the worst edge's.
    """
    p = rules["frequency_range"]
    f1, f2 = band
    inside = (f >= f1) & (f <= f2)
    frac = 100.0 * float(holds[inside].mean())
    need = 100.0 * p["min_fraction"]
    coverage = Case(f"{who} coverage", frac, REPRODUCED if frac >= need else PARTLY if frac >= need / 2 else NOT, frac - need,
                    f"{who}: holds on {frac:.0f} % of {f1:g}-{f2:g} Hz", need=f"needed at least {need:.0f} %", unit="% of band")
    octaves = math.log2(f2 / f1)
    allowed = math.log2(p["edge_factor"])
    parts = [coverage]
    for edge, upward in ((f1, False), (f2, True)):
        if not stated or edge <= analysis_band[0] * 1.0001 or edge >= analysis_band[1] * 0.9999:
            continue  # named bands state no edges; an edge at the end of the analysis band is the plot's end
        g = _transition(f, holds, edge, upward)
        off = abs(math.log2(g / edge))
        verdict = REPRODUCED if off <= allowed else PARTLY if off <= 2 * allowed else NOT
        lo, hi = edge / p["edge_factor"], edge * p["edge_factor"]
        parts.append(Case(f"{who} edge {edge:g} Hz", g, verdict, 100.0 * (allowed - off) / octaves,
                          f"{who}: the edge stated at {edge:g} Hz is at {g:.3g} Hz", need=f"needed {lo:.3g} to {hi:.3g} Hz", unit="Hz"))
    verdict, margin = combine(parts)
    return Case(who, frac, verdict, margin, f"{who}: " + "; ".join(c.text.split(": ", 1)[1] for c in parts), tuple(parts),
                unit="% of band")


def check_psd_band(claim, T: Tables, rules: Rules, mode) -> dict:
    p = rules["frequency_range"]
    band, stated = band_of(claim, rules)
    c, rel = claim["criterion"], claim["relation"]
    significant = claim.get("strength") == "significant"  # "remarkable", "significant": a second rule's test, its own case
    visible = rules.visibility_pct(significant)
    cases = []
    for sid in claim["systems"]:
        f, S = T.psd[(sid, mode)]
        _, R = T.psd[(claim["reference"], mode)]
        holds = relation_holds(S[c] / R[c], rel, rules, claim["id"], visible)
        who = label(sid, T.systems)
        cases.append(frequency_range_case(who, f, holds, band, stated, T.band_hz, rules))
        if significant:
            impr = 100.0 * (1.0 - math.sqrt(band_mean_square(f, S[c], band) / band_mean_square(f, R[c], band)))
            v, m, _, _ = judge_value(rules, "significant", impr)
            cases.append(Case(f"{who} band RMS", impr, v, m, f"{who}: band RMS {impr:+.1f} % vs {label(claim['reference'], T.systems)}",
                              need=requirement(rules, "significant", unit="%"), unit="%"))
    verdict, margin = combine(cases)
    seen = f", apart by more than {visible:g} %" if visible and rel != "comparable" else ""
    j = Judgement(verdict, margin, f">= {100 * p['min_fraction']:.0f} % of band, edges within x{p['edge_factor']:g}{seen}",
                  f"{rel} {band[0]:g}-{band[1]:g} Hz", "; ".join(cs.text for cs in cases), cases)
    return row(claim, suffix(mode), j, "% of band", "; ".join(cs.text + f" ({cs.verdict})" for cs in cases), value_unit="")


def check_band_rms(claim, T: Tables, rules: Rules, mode) -> dict:
    band, _ = band_of(claim, rules)
    c = claim["criterion"]
    f, R = T.psd[(claim["reference"], mode)]
    ref = band_mean_square(f, R[c], band)
    values = []
    for sid in claim["systems"]:
        f, S = T.psd[(sid, mode)]
        ratio = math.sqrt(band_mean_square(f, S[c], band) / ref)
        value = 100.0 * (1.0 - ratio) if claim["rule"] == "significant" else 100.0 * (ratio - 1.0)
        values.append((f"{label(sid, T.systems)} vs {label(claim['reference'], T.systems)}", value))
    j = judge_cases(rules, claim["rule"], values, one_sided=claim.get("one_sided"))
    what = "improvement" if claim["rule"] == "significant" else "change"
    return row(claim, suffix(mode), j, "%", f"band RMS {what} over {band[0]:g}-{band[1]:g} Hz: " + case_note(j) if len(j.cases) > 1
               else f"band RMS {what} over {band[0]:g}-{band[1]:g} Hz")


def peaks(y: np.ndarray) -> list[tuple[int, float]]:
    """Every interior local maximum of ``y`` with its topographic prominence (same units), most prominent first:
    the height above the higher of the lowest points between it and the nearest higher point on each side
    (or the end of ``y``)."""
    found = [i for i in range(1, y.size - 1) if y[i] > y[i - 1] and y[i] >= y[i + 1]]
    out = []
    for i in found:
        left = y[:i][::-1]
        higher = np.nonzero(left > y[i])[0]
        lmin = left[: higher[0]].min() if higher.size else left.min()
        right = y[i + 1:]
        higher = np.nonzero(right > y[i])[0]
        rmin = right[: higher[0]].min() if higher.size else right.min()
        out.append((i, float(y[i] - max(lmin, rmin))))
    return sorted(out, key=lambda p: -p[1])


ORDINALS = ("first", "second", "third", "fourth", "fifth")


def _peak_case(who: str, f: np.ndarray, y: np.ndarray, found: list[tuple[int, float]], k: int, need: float,
               dominant: bool) -> Case:
    """One spectrum's peak count: exactly ``k`` peaks of at least ``need`` dB among ``found`` (index, prominence);
    with ``dominant``, the most prominent of them the highest point of ``y`` (dB) as well. Half as demanding: the
    count with the threshold halved. The deciding number is the prominence nearest the threshold on the wrong side:
    the k-th peak's when it is too low, the next one's when it is too high."""
    prom = [p for _, p in found]
    count = sum(p >= need for p in prom)
    half = sum(p >= need / 2 for p in prom)
    kth = prom[k - 1] if len(prom) >= k else 0.0  # a missing peak is a whole threshold short
    margin = kth - need if len(prom) <= k else min(kth - need, need - prom[k])
    verdict = REPRODUCED if count == k else (PARTLY if half == k else NOT)
    shown = ", ".join(f"{p:.2f} dB at {f[i]:.3g} Hz" for i, p in found[: k + 1])
    if len(prom) > k and need - prom[k] < kth - need:
        text, value = f"{who}: a {ORDINALS[k]} peak of {prom[k]:.2f} dB at {f[found[k][0]]:.3g} Hz", prom[k]
        wanted = f"needed below {need:g} dB, exactly {k} peak{'s' if k > 1 else ''}"
    else:
        at = f" at {f[found[k - 1][0]]:.3g} Hz" if len(prom) >= k else ""
        text, value = f"{who}: the {ORDINALS[k - 1]} peak {kth:.2f} dB{at}", kth
        wanted = f"needed at least {need:g} dB"
    count_case = Case(f"{who} count", value, verdict, margin, text + f" (peaks: {shown or 'none'})", need=wanted, unit="dB")
    if not dominant or not found:
        return count_case if found or not dominant else replace(count_case, verdict=NOT)
    top = found[0][0]
    below = float(y.max() - y[top])  # dB under the spectrum's highest point
    dominance = Case(f"{who} dominance", below, REPRODUCED if below <= 0.0 else NOT, -below,
                     f"{who}: the peak at {f[top]:.3g} Hz is {below:.2f} dB below the spectrum's highest point (at {f[int(np.argmax(y))]:.3g} Hz)",
                     need="needed: the highest point", unit="dB")
    parts = (count_case, dominance)
    verdict, margin = combine(parts)
    return Case(who, float(count), verdict, margin, "; ".join(c.text for c in parts), parts, unit="dB")


def check_peak_count(claim, T: Tables, rules: Rules, mode) -> dict:
    """Revision 3 counts the peaks over the analysis band (only those inside ``peaks_in`` where the sentence places
    them; the highest point with ``dominant``); revision 2 counted them in the claim's ``band``."""
    need = rules["peak_count"]["min_prominence_db"]
    k = int(claim["count"])
    cases, counts = [], []
    for sid in claim["systems"]:
        f, S = T.psd[(sid, mode)]
        y = 10.0 * np.log10(S[claim["criterion"]])
        if rules.plots_as_read:
            window = T.band_hz
            found = peaks(y)
            if "peaks_in" in claim:
                lo, hi = rules.bands[claim["peaks_in"]]
                found = [(i, p) for i, p in found if lo <= f[i] <= hi]
            dominant = bool(claim.get("dominant", False))
        else:
            window, _ = band_of(claim, rules)
            inside = (f >= window[0]) & (f <= window[1])
            f, y = f[inside], y[inside]
            found, dominant = peaks(y), False
        cases.append(_peak_case(label(sid, T.systems), f, y, found, k, need, dominant))
        counts.append(sum(p >= need for _, p in found))
    verdict, margin = combine(cases)
    where = f", in the {claim['peaks_in'].replace('_', ' ')} band" if rules.plots_as_read and "peaks_in" in claim else ""
    j = Judgement(verdict, margin, f"exactly {k} of >= {need:g} dB{where}", f"{k} peak{'s' if k > 1 else ''}",
                  ", ".join(map(str, counts)), cases)
    return row(claim, suffix(mode), j, "dB", f"{window[0]:g}-{window[1]:g} Hz: " + "; ".join(c.text + f" ({c.verdict})" for c in cases),
               value_unit="peaks")


def check_rms_pairs(claim, T: Tables, rules: Rules, mode) -> dict:
    pairs = pairs_of(claim, T.systems)
    rule = claim["rule"]
    rms = {sid: T.rms[(sid, mode)] for pair in pairs for sid in pair}
    if rule == "marginally_greater":
        values = []
        for b, t in pairs:
            adv = max(100.0 * (rms[t][c] / rms[b][c] - 1.0) for c in claim["criteria"])
            values.append((f"{label(b, T.systems)} over {label(t, T.systems)}", adv))
        j = judge_cases(rules, rule, values)
        note = "largest advantage over the criteria: " + "; ".join(f"{n} {v:+.1f} %" for n, v in values)
        return row(claim, suffix(mode), j, "%", note + f" ({j.holding or j.verdict})")
    values = []
    for b, t in pairs:
        for c in claim["criteria"]:
            if rule == "comparable":
                v = 100.0 * (rms[b][c] / rms[t][c] - 1.0)
            else:  # better_than, better_than_all, significant: the relative improvement of b over t
                v = 100.0 * (1.0 - rms[b][c] / rms[t][c])
            values.append((f"{c}: {label(b, T.systems)} vs {label(t, T.systems)}", v))
    j = judge_cases(rules, rule, values)
    return row(claim, suffix(mode), j, "%", f"{len(pairs)} pair(s): " + case_note(j) if len(j.cases) > 1 else case_note(j))


def check_rms_best_other(claim, T: Tables, rules: Rules, mode) -> dict:
    values = []
    for c in claim["criteria"]:
        best = min(T.rms[(o, mode)][c] for o in claim["others"])
        values.append((f"{c} gain of {label(claim['system'], T.systems)} over the best other", 100.0 * (1.0 - T.rms[(claim["system"], mode)][c] / best)))
    j = judge_cases(rules, claim["rule"], values, one_sided=claim.get("one_sided"))
    others = ", ".join(label(o, T.systems) for o in claim["others"])
    return row(claim, suffix(mode), j, "%", f"gain of {label(claim['system'], T.systems)} over the best of {others}: " + case_note(j))


def _sweep(T: Tables, sid: str, mode: str):
    try:
        return T.speed[sid][mode]
    except KeyError:
        raise KeyError(f"no speed sweep of {sid} ({mode}) for the wheelbase-preview claims") from None


def limit_speed(speeds: np.ndarray, gain: np.ndarray, threshold: float) -> tuple[float, str]:
    """The highest speed at which ``gain`` (%) is still at least ``threshold`` (interpolated), with a note."""
    ok = gain >= threshold
    if not ok.any():
        return float(speeds[0]), f"the gain never reaches {threshold:g} % (lowest speed shown)"
    i = int(np.nonzero(ok)[0][-1])
    if i == speeds.size - 1:
        return float(speeds[-1]), f"still >= {threshold:g} % at the highest speed (a lower bound)"
    frac = (gain[i] - threshold) / (gain[i] - gain[i + 1])
    return float(speeds[i] + frac * (speeds[i + 1] - speeds[i])), ""


@dataclass(frozen=True)
class WheelbaseSweeps:
    """The speed sweeps a Fig 6 / conclusion 1 claim reads: its design with wheelbase preview, the one without,
    and the passive reference, on one speed grid (m/s)."""

    speeds: np.ndarray
    preview: Mapping[str, np.ndarray]
    baseline: Mapping[str, np.ndarray]
    reference: Mapping[str, np.ndarray]
    names: tuple[str, str, str]

    @classmethod
    def of(cls, claim: Mapping, T: Tables, mode: str) -> "WheelbaseSweeps":
        ids = (claim["preview"], claim["baseline"], claim["reference"])
        grids, values = zip(*(_sweep(T, sid, mode) for sid in ids))
        if not all(np.array_equal(grids[0], g) for g in grids[1:]):
            raise ValueError(f"claim {claim['id']}: the speed sweeps of {', '.join(ids)} use different speeds")
        return cls(grids[0], *values, tuple(label(s, T.systems) for s in ids))

    def gain(self, criterion: str) -> np.ndarray:
        """Improvement of the preview design over the baseline (%)."""
        return 100.0 * (1.0 - self.preview[criterion] / self.baseline[criterion])

    def improvement(self, criterion: str) -> np.ndarray:
        """Improvement of the preview design over the reference (%)."""
        return 100.0 * (1.0 - self.preview[criterion] / self.reference[criterion])

    def at(self, speed: float, claim_id: str) -> int:
        hit = np.nonzero(np.isclose(self.speeds, speed))[0]
        if not hit.size:
            raise KeyError(f"claim {claim_id}: the speed sweep has no {speed:g} m/s")
        return int(hit[0])


def _value_metric(claim, w: WheelbaseSweeps, rules: Rules) -> tuple[float, str]:
    """The single-valued speed metrics: value in the claim's unit and a note."""
    metric, c = claim["metric"], claim["criterion"]
    pre, base, ref = w.names
    if metric == "limit_speed":
        return limit_speed(w.speeds, w.gain(c), rules["significant"]["threshold_pct"])
    if metric == "peak_improvement":
        lo, hi = claim["over_speeds"]
        inside = (w.speeds >= lo) & (w.speeds <= hi)
        impr = w.improvement(c)[inside]
        return float(impr.max()), f"{c} of {pre} over {ref}, best at {w.speeds[inside][np.argmax(impr)]:g} m/s"
    if metric == "peak_speed":
        impr = w.improvement(c)
        return float(w.speeds[int(np.argmax(impr))]), f"best {c} improvement of {pre} over {ref}: {impr.max():.1f} %"
    i = w.at(claim["at_speed"], claim["id"])
    if metric == "gain_at_speed":
        return float(w.gain(c)[i]), f"{c} of {pre} over {base} at {claim['at_speed']:g} m/s"
    if metric == "loss_at_speed":
        return float(-w.gain(c)[i]), f"{c} loss of {pre} against {base} at {claim['at_speed']:g} m/s"
    raise ValueError(f"claim {claim['id']}: speed metric {metric!r} is not single-valued")


def check_speed_metric(claim, T: Tables, rules: Rules, mode) -> dict:
    w = WheelbaseSweeps.of(claim, T, mode)
    metric, rule = claim["metric"], claim["rule"]
    pre, base, _ = w.names
    if metric == "change_at_speed":
        i = w.at(claim["at_speed"], claim["id"])
        j = judge_cases(rules, rule, [(f"{c} change of {pre} against {base} at {claim['at_speed']:g} m/s", -float(w.gain(c)[i]))
                                      for c in claim["criteria"]])
        return row(claim, suffix(mode), j, claim["unit"], f"{pre} against {base} at {claim['at_speed']:g} m/s: " + case_note(j))
    if metric == "lead_at_speed":
        i = w.at(claim["at_speed"], claim["id"])
        gains = {c: float(w.gain(c)[i]) for c in CRITERIA}
        named = claim["criterion"]
        lead = gains[named] - max(v for c, v in gains.items() if c != named)
        shown = ", ".join(f"{c} {v:+.1f}" for c, v in gains.items())
        j = replace(single(rules, rule, lead, None, named, f"{named}'s gain ahead of the next criterion's by {lead:+.1f} pp", "pp"),
                    paper=f"mainly {named}", value=f"{lead:+.1f}")
        return row(claim, suffix(mode), j, claim["unit"],
                   f"gains of {pre} over {base} at {claim['at_speed']:g} m/s: {shown} %; lead of {named} {lead:+.1f} pp")
    value, note = _value_metric(claim, w, rules)
    paper = claim.get("range", claim.get("paper_value"))
    unit = "" if claim["unit"] == DIMENSIONLESS else f" {claim['unit']}"
    j = single(rules, rule, value, paper, metric, f"{fmt(value)}{unit} ({note})" if note else f"{fmt(value)}{unit}", claim["unit"])
    return row(claim, suffix(mode), j, claim["unit"], note)


def _preview_curve(T: Tables, claim: Mapping, mode: str, tp: float) -> tuple[np.ndarray, dict, int]:
    try:
        times, rms = T.preview[(claim["system"], mode)]
    except KeyError:
        raise KeyError(f"claim {claim['id']}: no preview sweep of {claim['system']} ({mode})") from None
    hit = np.nonzero(np.isclose(times, tp))[0]
    if not hit.size:
        raise KeyError(f"claim {claim['id']}: the preview sweep has no row at t_p = {tp:g} s ({mode})")
    return times, rms, int(hit[0])


def check_preview_gain(claim, T: Tables, rules: Rules, mode) -> dict:
    _, rms, i = _preview_curve(T, claim, mode, claim["preview_s"])
    base = T.rms[(claim["baseline"], mode)]
    impr = {c: 100.0 * (1.0 - rms[c][i] / base[c]) for c in claim["criteria"]}
    who = f"{label(claim['system'], T.systems)} over {label(claim['baseline'], T.systems)} at t_p = {claim['preview_s']:g} s"
    j = judge_cases(rules, claim["rule"], [(f"{c} gain of {who}", v) for c, v in impr.items()], claim.get("paper_value"))
    return row(claim, suffix(mode), j, "%", f"{label(claim['system'], T.systems)} over {label(claim['baseline'], T.systems)} "
               f"at t_p = {claim['preview_s']:g} s: " + ", ".join(f"{c} {v:+.1f} %" for c, v in impr.items()))


def check_preview_saturation(claim, T: Tables, rules: Rules, mode) -> dict:
    times, rms, i = _preview_curve(T, claim, mode, claim["from_s"])
    span = f"from {claim['from_s']:g} s to {times[-1]:g} s"
    gains = [(f"{c} gain {span}", 100.0 * (1.0 - rms[c][-1] / rms[c][i])) for c in claim["criteria"]]
    j = judge_cases(rules, claim["rule"], gains, one_sided=claim.get("one_sided"))
    return row(claim, suffix(mode), j, "%", f"further gain from {claim['from_s']:g} s to {times[-1]:g} s: " + case_note(j))


def _bump_value(T: Tables, sid: str, signal: str, measure: str) -> tuple[float, bool]:
    """A bump measure and whether it is censored: a settling time the run was too short to see, known only to be
    at least the run's length (which is then the value)."""
    r = T.bump[(sid, signal)]
    censored = measure == "settle_time_s" and bool(r["censored"])
    return (float(r["end_s"]) if censored else float(r[measure])), censored


def check_bump(claim, T: Tables, rules: Rules, mode=None) -> dict:
    measure = claim["measure"]
    signals = claim.get("signals", list(CRITERIA))
    values = []
    for b, t in pairs_of(claim, T.systems):
        for sig in signals:
            vb, cb = _bump_value(T, b, sig, measure)
            vt, ct = _bump_value(T, t, sig, measure)
            # a censored time is only known to be at least the run's length: the difference uses that bound,
            # so it is an upper bound when the candidate is censored and a lower bound when the reference is
            d = 100.0 * (1.0 - vb / vt)
            if cb and ct:
                d, extra = 0.0, " (both censored: undecided)"
            else:
                extra = " (censored: an upper bound)" if cb else " (reference censored: a lower bound)" if ct else ""
            values.append((f"{sig}: {label(b, T.systems)} {vb:.3g} vs {label(t, T.systems)} {vt:.3g}{extra}", d))
    j = judge_cases(rules, claim["rule"], values)
    return row(claim, "", j, "%", f"{measure}, relative difference: " + case_note(j))


CHECKERS: dict[str, tuple[Callable, bool]] = {
    "table_value": (check_table_value, False),
    "psd_band": (check_psd_band, True),
    "band_rms": (check_band_rms, True),
    "peak_count": (check_peak_count, True),
    "rms_pairs": (check_rms_pairs, True),
    "rms_best_other": (check_rms_best_other, True),
    "speed_metric": (check_speed_metric, True),
    "preview_gain": (check_preview_gain, True),
    "preview_saturation": (check_preview_saturation, True),
    "bump": (check_bump, False),
}


def calibration_subset(document: Mapping[str, Any], which: str = "fit") -> set[str]:
    """Ids of the claims every calibration of the file was fitted to (``fit``), or predicts (``held_out``)."""
    return {cid for cal in calibrations(document) for cid in cal.get(which, [])}


def check_claims(document: Mapping[str, Any], tables: Tables, rules: Rules, modes: Sequence[str] = EVALUATION_MODES,
                 only: set[str] | None = None, calibrated: set[str] | None = None) -> pd.DataFrame:
    """The ledger (columns :data:`CLAIM_COLUMNS`) of the claims ``document`` against ``tables``.

    ``only`` restricts to those claim ids; ``calibrated`` overrides the
    calibration subset of the document (the held-out check swaps it).
    """
    calibrated = calibration_subset(document) if calibrated is None else calibrated
    rows = []
    for claim in document["claims"]:
        if only is not None and claim["id"] not in only:
            continue
        checker, per_mode = CHECKERS[claim["kind"]]
        for mode in (modes if per_mode else (None,)):
            r = checker(claim, tables, rules, mode)
            r["basis"] = CALIBRATED if claim["id"] in calibrated else VALIDATED
            rows.append(r)
    return pd.DataFrame(rows, columns=CLAIM_COLUMNS)


def check_claims_and_previous(document: Mapping[str, Any], tables: Tables, rules: Rules) -> pd.DataFrame:
    """The ledger under the rules' latest revision, with each row's verdict under the previous one
    (``verdict_previous``): what the latest revision moved, row by row."""
    ledger = check_claims(document, tables, rules)
    previous = check_claims(document, tables, rules.previous())
    return ledger.assign(verdict_previous=previous.set_index("id").verdict.reindex(ledger.id).to_numpy())


def verdict_counts(ledger: pd.DataFrame, basis: str | None = VALIDATED) -> dict:
    """``{verdict: count}`` of the rows of ``basis`` (``None``: all rows)."""
    rows = ledger if basis is None else ledger[ledger.basis == basis]
    return {v: int((rows.verdict == v).sum()) for v in VERDICTS}


def ledger_summary(ledger: pd.DataFrame, rules: Mapping[str, Any], document: Mapping[str, Any]) -> dict:
    """What the report says of the ledger's rows and rules: verdict counts by basis, the wording rules' "partly",
    tie and history (``rules``: the parsed rules file; the report tabulates the rules themselves) and the
    calibrations of the claims ``document``. The statements' counts are :func:`halfcar.evidence.statements.summary`'s."""
    return {
        "validated": verdict_counts(ledger, VALIDATED), "calibrated": verdict_counts(ledger, CALIBRATED),
        "n_validated": int((ledger.basis == VALIDATED).sum()), "n_calibrated": int((ledger.basis == CALIBRATED).sum()),
        "partly": rules["partly"], "tie_pct": rules["tie_pct"], "history": list(rules.get("history", [])),
        "printed_tolerance_pct": 100.0 * rules["rules"]["printed_value"]["tolerance_rel"],
        "calibrations": calibrations(document),
    }
