"""The claims ledger: our value and a computed verdict for every checkable statement of the paper.

Claims are data (``data/paper/claims.yaml``). Each names a ``kind`` (which
quantity is computed, by one checker below, from the pipeline's tables) and a
``rule`` (how the paper's words are judged, :mod:`halfcar.evidence.wording`).
Kinds that depend on the evaluation road give one row per evaluation mode
(``<id>@paper``, ``@pade``, ``@exact``). Claims in the calibration subset of
the file are ``calibrated`` (the slow-active rho_R was fitted to them) and the
rest ``validated``; only validated rows count as evidence.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..criteria import CRITERIA
from ..road import EVALUATION_MODES
from ..systems import System, with_tag
from .claims_file import BAND_7_10, PREVIEW_BASELINE, PREVIEW_SYSTEM, SPEED_7P5
from .wording import NOT, PARTLY, REPRODUCED, VERDICTS, Case, Judgement, Rules, combine, fmt, judge_cases, judge_value

CLAIM_COLUMNS = ["id", "claim", "paper_value", "reproduced_value", "unit", "tolerance", "verdict", "basis", "margin", "note",
                 "rule", "cases"]
CALIBRATED, VALIDATED = "calibrated", "validated"


@dataclass
class Tables:
    """The pipeline's tables, indexed for the checkers (built once per ledger)."""

    table4: pd.DataFrame
    table5: pd.DataFrame
    rms: dict  # (system, mode) -> {criterion: rms}
    psd: dict  # (system, mode) -> (f_hz, {criterion: psd})
    speed: dict  # system -> mode -> (speeds, {criterion: rms})
    preview: dict  # mode -> (preview_s, {criterion: rms})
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
        preview = preview[preview.system == PREVIEW_SYSTEM] if "system" in preview else preview
        for mode, sub in preview.groupby("mode", sort=False):
            sub = sub.sort_values("preview_s")
            prev_d[mode] = (sub.preview_s.to_numpy(), {c: sub[c].to_numpy() for c in CRITERIA})
        bump_d = {(r["system"], r["signal"]): r for r in bump.to_dict("records")}
        f = next(iter(psd_d.values()))[0] if psd_d else np.array([0.1, 30.0])  # the analysis band
        return cls(table4, table5, rms_d, psd_d, speed_d, prev_d, bump_d, systems, (float(f[0]), float(f[-1])))

    @classmethod
    def from_files(cls, systems, table4, table5, rms, psd, speed: list, preview: list, bump) -> "Tables":
        """Index the pipeline's CSV files (``speed``: the speed sweeps, one file per system)."""
        read = pd.read_csv
        sweeps = {}
        for path in speed:
            df = read(path)
            sweeps[str(df.system.iloc[0])] = df
        previews = pd.concat([read(p) for p in preview], ignore_index=True)
        return cls.from_frames(systems, read(table4), read(table5), read(rms), read(psd), sweeps, previews, read(bump))


# --------------------------------------------------------------------------- helpers


def resolve(spec: str | Sequence[str], systems: Mapping[str, System]) -> list[str]:
    """System ids of a claim's list: ids, or ``"tag:<figure> [plant]"`` for the systems a figure shows."""
    if isinstance(spec, str):
        parts = spec.split()
        if not parts[0].startswith("tag:"):
            return [spec]
        tag, plant = parts[0][4:], parts[1] if len(parts) > 1 else None
        return [s.id for s in with_tag(tag, systems) if s.controlled and (plant is None or s.plant == plant)]
    return list(spec)


def pairs_of(claim: Mapping, systems: Mapping[str, System]) -> list[tuple[str, str]]:
    """The (better, than) pairs a sentence covers: all combinations, or matched (by preview configuration
    when the lists come from figure tags, by position otherwise)."""
    better, than = resolve(claim["better"], systems), resolve(claim["than"], systems)
    if claim.get("pairs") == "all":
        return [(b, t) for b in better for t in than if b != t]
    if isinstance(claim["better"], str) and isinstance(claim["than"], str):
        key = lambda sid: (systems[sid].wheelbase, systems[sid].pade_order, systems[sid].look_ahead)  # noqa: E731
        by_key = {key(t): t for t in than}
        return [(b, by_key[key(b)]) for b in better if key(b) in by_key]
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


def row(claim: Mapping, suffix: str, j: Judgement, unit: str, note: str) -> dict:
    return {"id": claim["id"] + suffix, "claim": claim["claim"], "paper_value": j.paper, "reproduced_value": j.value,
            "unit": unit, "tolerance": j.tolerance, "verdict": j.verdict, "basis": "", "margin": j.margin,
            "note": f"{claim.get('where', '')}. {note}".strip(), "rule": claim["rule"], "cases": j.holding}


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
    verdict, margin, tol, paper = judge_value(rules, claim["rule"], value, claim["paper_value"])
    j = Judgement(verdict, margin, tol, f"{claim['paper_value']:g}", fmt(value))
    return row(claim, "", j, claim["unit"], f"error {100 * (value / claim['paper_value'] - 1):+.2f} %")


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


def check_psd_band(claim, T: Tables, rules: Rules, mode) -> dict:
    p = rules["frequency_range"]
    (f1, f2), stated = band_of(claim, rules)
    c = claim["criterion"]
    cases = []
    for sid in claim["systems"]:
        f, S = T.psd[(sid, mode)]
        _, R = T.psd[(claim["reference"], mode)]
        ratio = S[c] / R[c]
        rel = claim["relation"]
        if rel == "below":
            holds = ratio < 1.0
        elif rel == "above":
            holds = ratio > 1.0
        elif rel == "comparable":
            holds = np.abs(np.sqrt(ratio) - 1.0) <= rules["comparable"]["tolerance_pct"] / 100.0
        else:
            raise ValueError(f"claim {claim['id']}: relation {rel!r} is not below, above or comparable")
        inside = (f >= f1) & (f <= f2)
        frac = 100.0 * float(holds[inside].mean())
        need = 100.0 * p["min_fraction"]
        verdict, margin = (REPRODUCED, frac - need) if frac >= need else ((PARTLY if frac >= need / 2 else NOT), frac - need)
        who = label(sid, T.systems)
        cases.append(Case(f"{who} coverage", frac, verdict, margin, f"{who}: holds on {frac:.0f} % of {f1:g}-{f2:g} Hz"))
        octaves = math.log2(f2 / f1)
        allowed = math.log2(p["edge_factor"])
        for edge, upward in ((f1, False), (f2, True)):
            if not stated or edge <= T.band_hz[0] * 1.0001 or edge >= T.band_hz[1] * 0.9999:
                continue  # named bands state no edges; an edge at the end of the analysis band is the plot's end
            g = _transition(f, holds, edge, upward)
            off = abs(math.log2(g / edge))
            m = 100.0 * (allowed - off) / octaves  # in % of the band's log width, like the coverage
            v = REPRODUCED if off <= allowed else (PARTLY if off <= 2 * allowed else NOT)
            cases.append(Case(f"{who} edge {edge:g} Hz", g, v, m, f"{who}: edge {edge:g} Hz found at {g:.3g} Hz"))
        if claim.get("strength") == "significant":
            impr = 100.0 * (1.0 - math.sqrt(band_mean_square(f, S[c], (f1, f2)) / band_mean_square(f, R[c], (f1, f2))))
            v, m, _, _ = judge_value(rules, "significant", impr)
            cases.append(Case(f"{who} band RMS", impr, v, m, f"{who}: band RMS {impr:+.1f} % vs {label(claim['reference'], T.systems)}"))
    verdict, margin = combine(cases)
    j = Judgement(verdict, margin, f">= {100 * p['min_fraction']:.0f} % of band, edges within x{p['edge_factor']:g}",
                  f"{rel} {f1:g}-{f2:g} Hz", ", ".join(f"{cs.value:.3g}" for cs in cases), cases)
    return row(claim, suffix(mode), j, "% of band", "; ".join(cs.text + f" ({cs.verdict})" for cs in cases))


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


def peak_prominences(y: np.ndarray) -> np.ndarray:
    """Topographic prominence of each interior local maximum of ``y`` (same units), descending."""
    peaks = [i for i in range(1, y.size - 1) if y[i] > y[i - 1] and y[i] >= y[i + 1]]
    out = []
    for i in peaks:
        left = y[:i][::-1]
        higher = np.nonzero(left > y[i])[0]
        lmin = left[: higher[0]].min() if higher.size else left.min()
        right = y[i + 1:]
        higher = np.nonzero(right > y[i])[0]
        rmin = right[: higher[0]].min() if higher.size else right.min()
        out.append(y[i] - max(lmin, rmin))
    return np.sort(np.array(out))[::-1] if out else np.array([])


def check_peak_count(claim, T: Tables, rules: Rules, mode) -> dict:
    band, _ = band_of(claim, rules)
    need = rules["peak_count"]["min_prominence_db"]
    k = int(claim["count"])
    cases = []
    for sid in claim["systems"]:
        f, S = T.psd[(sid, mode)]
        inside = (f >= band[0]) & (f <= band[1])
        prom = peak_prominences(10.0 * np.log10(S[claim["criterion"]][inside]))
        count = int((prom >= need).sum())
        half = int((prom >= need / 2).sum())
        kth = prom[k - 1] if prom.size >= k else 0.0  # a missing peak is a whole threshold short
        margin = kth - need if prom.size <= k else min(kth - need, need - prom[k])
        verdict = REPRODUCED if count == k else (PARTLY if half == k else NOT)
        shown = ", ".join(f"{x:.1f}" for x in prom[: k + 1])
        cases.append(Case(label(sid, T.systems), count, verdict, margin,
                          f"{label(sid, T.systems)}: {count} peak(s) of >= {need:g} dB (prominences {shown} dB)"))
    verdict, margin = combine(cases)
    j = Judgement(verdict, margin, f"exactly {k} of >= {need:g} dB", f"{k} peak{'s' if k > 1 else ''}",
                  ", ".join(str(int(c.value)) for c in cases), cases)
    return row(claim, suffix(mode), j, "dB", f"{band[0]:g}-{band[1]:g} Hz: " + "; ".join(c.text + f" ({c.verdict})" for c in cases))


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
        values.append((c, 100.0 * (1.0 - T.rms[(claim["system"], mode)][c] / best)))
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


def wheelbase_quantities(T: Tables, mode: str, threshold: float) -> dict:
    """The Fig 6 / conclusion 1 quantities of SA+IC+Cr against SA+IC and passive, from the speed sweeps."""
    sp, passive = _sweep(T, "passive", mode)
    s1, ic = _sweep(T, "sa_ic", mode)
    s2, cr = _sweep(T, "sa_ic_cr", mode)
    if not (np.array_equal(sp, s1) and np.array_equal(sp, s2)):
        raise ValueError("the speed sweeps of passive, sa_ic and sa_ic_cr use different speeds")
    impr = 100.0 * (1.0 - cr["RSD"] / passive["RSD"])
    gains = {c: 100.0 * (1.0 - cr[c] / ic[c]) for c in CRITERIA}
    band = (sp >= BAND_7_10[0]) & (sp <= BAND_7_10[1])
    i75 = np.nonzero(np.isclose(sp, SPEED_7P5))[0]
    if not i75.size:
        raise KeyError(f"the speed sweep has no {SPEED_7P5:g} m/s (conclusion 1)")
    i75 = int(i75[0])
    limit, note = limit_speed(sp, gains["RSD"], threshold)
    return {
        "limit_speed": (limit, note),
        "rsd_peak_7_10": (float(impr[band].max()), f"at {sp[band][np.argmax(impr[band])]:g} m/s"),
        "rsd_peak_speed": (float(sp[int(np.argmax(impr))]), f"best RSD improvement over passive {impr.max():.1f} %"),
        "cr_rsd_gain_7p5": (float(gains["RSD"][i75]), ""),
        "cr_ride_loss_7p5": (float(-gains["HPA"][i75]), ""),
        "gains_7p5": {c: float(g[i75]) for c, g in gains.items()},
    }


def check_speed_metric(claim, T: Tables, rules: Rules, mode) -> dict:
    q = wheelbase_quantities(T, mode, rules["significant"]["threshold_pct"])
    metric, rule = claim["metric"], claim["rule"]
    if metric == "cr_handling_change_7p5":
        changes = [(c, -q["gains_7p5"][c]) for c in ("FTD", "RTD")]
        j = judge_cases(rules, rule, changes)
        return row(claim, suffix(mode), j, claim["unit"], "SA+IC+Cr against SA+IC at 7.5 m/s: " + case_note(j))
    if metric == "gains_7p5":
        gains = q["gains_7p5"]
        named = claim["criterion"]
        lead = gains[named] - max(v for c, v in gains.items() if c != named)
        verdict, margin, tol, paper = judge_value(rules, rule, lead)
        shown = ", ".join(f"{c} {v:+.1f}" for c, v in gains.items())
        j = Judgement(verdict, margin, tol, f"mainly {named}", f"{lead:+.1f}")
        return row(claim, suffix(mode), j, claim["unit"], f"gains of SA+IC+Cr over SA+IC at 7.5 m/s: {shown} %; lead of {named} {lead:+.1f} pp")
    value, note = q[metric]
    paper = claim.get("range", claim.get("paper_value"))
    verdict, margin, tol, paper_text = judge_value(rules, rule, value, paper)
    j = Judgement(verdict, margin, tol, paper_text, fmt(value))
    return row(claim, suffix(mode), j, claim["unit"], note)


def _preview_improvement(T: Tables, mode: str, tp: float) -> dict:
    times, rms = T.preview[mode]
    hit = np.nonzero(np.isclose(times, tp))[0]
    if not hit.size:
        raise KeyError(f"the preview sweep has no row at t_p = {tp:g} s ({mode})")
    base = T.rms[(PREVIEW_BASELINE, mode)]
    return {c: 100.0 * (1.0 - rms[c][hit[0]] / base[c]) for c in CRITERIA}


def check_preview_gain(claim, T: Tables, rules: Rules, mode) -> dict:
    impr = _preview_improvement(T, mode, claim["preview_s"])
    j = judge_cases(rules, claim["rule"], [(c, impr[c]) for c in claim["criteria"]], claim.get("paper_value"))
    return row(claim, suffix(mode), j, "%", f"SA+IC+Cr+LA over SA+IC at t_p = {claim['preview_s']:g} s: "
               + ", ".join(f"{c} {impr[c]:+.1f} %" for c in claim["criteria"]))


def check_preview_saturation(claim, T: Tables, rules: Rules, mode) -> dict:
    times, rms = T.preview[mode]
    hit = np.nonzero(np.isclose(times, claim["from_s"]))[0]
    if not hit.size:
        raise KeyError(f"the preview sweep has no row at t_p = {claim['from_s']:g} s ({mode})")
    i = int(hit[0])
    gains = [(c, 100.0 * (1.0 - rms[c][-1] / rms[c][i])) for c in claim["criteria"]]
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
    """Ids of the calibration's ``fit`` (or ``held_out``) claims."""
    return set(document.get("calibration", {}).get(which, []))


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


def verdict_counts(ledger: pd.DataFrame, basis: str | None = VALIDATED) -> dict:
    """``{verdict: count}`` of the rows of ``basis`` (``None``: all rows)."""
    rows = ledger if basis is None else ledger[ledger.basis == basis]
    return {v: int((rows.verdict == v).sum()) for v in VERDICTS}


def ledger_summary(ledger: pd.DataFrame, rules: Mapping[str, Any]) -> dict:
    """What the report says of the ledger: verdict counts by basis and the wording rules
    (``rules``: the parsed wording-rules file) with the printed-value tolerance in %."""
    validated = ledger[ledger.basis == VALIDATED]
    return {
        "validated": verdict_counts(ledger, VALIDATED), "calibrated": verdict_counts(ledger, CALIBRATED),
        "n_validated": len(validated), "n_calibrated": int((ledger.basis == CALIBRATED).sum()),
        "rules": pd.DataFrame([{"rule": k, "words": v["words"], "test": v["test"]} for k, v in rules["rules"].items()]),
        "partly": rules["partly"], "tie_pct": rules["tie_pct"],
        "printed_tolerance_pct": 100.0 * rules["rules"]["printed_value"]["tolerance_rel"],
    }

