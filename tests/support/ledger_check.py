"""The claims ledger recomputed from the raw tables by separate code: the rules file read directly, no import of
halfcar. It covers the kinds most rows use (printed values, RMS pairs, preview gains, frequency ranges, speed
metrics); each function returns the row's verdict and margin as ``data/paper/wording_rules.yaml`` defines them.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import yaml

CRITERIA = ("FTD", "RTD", "FSD", "RSD", "HPA")
OK, HALF, NO = "reproduced", "partly", "not reproduced"


class Rules:
    def __init__(self, path):
        raw = yaml.safe_load(open(path))
        self.p = raw["rules"]
        self.tie = float(raw["tie_pct"])
        self.bands = {k: tuple(v) for k, v in raw["named_bands_hz"].items()}
        # Revision 3 (2026-12-23) reads a frequency range by the visible relation: the amplitude spectra apart by more
        # than the negligible tolerance, or the significant threshold where the sentence says significant.
        self.revision = max(h["revision"] for h in raw["history"])

    def visible(self, significant):
        if self.revision < 3:
            return 0.0
        return float(self.p["significant"]["threshold_pct"] if significant else self.p["negligible"]["tolerance_pct"])


def verdict_of(passes: bool, passes_half: bool) -> str:
    return OK if passes else HALF if passes_half else NO


def sentence(cases):
    """Every case as stated -> reproduced; every case half as demanding -> partly; else not (the rules file)."""
    verdicts = [v for v, _ in cases]
    margin = min(m for _, m in cases)
    if all(v == OK for v in verdicts):
        return OK, margin
    if all(v in (OK, HALF) for v in verdicts):
        return HALF, margin
    return NO, margin


def interval(value, low, high, low2, high2):
    return verdict_of(low <= value <= high, low2 <= value <= high2), min(value - low, high - value)


def printed_value(rules, value, paper):
    t = rules.p["printed_value"]["tolerance_rel"] * abs(paper)
    return interval(value, paper - t, paper + t, paper - 2 * t, paper + 2 * t)


def about(rules, value, paper, rule="about"):
    t = max(rules.p[rule]["tolerance_rel"] * abs(paper), rules.p[rule]["floor"])
    return interval(value, paper - t, paper + t, paper - 2 * t, paper + 2 * t)


def at_least(value, x):
    """More than x (half as demanding: more than x / 2)."""
    return interval(value, x, math.inf, x / 2, math.inf)


def improvement(better, than):
    return 100.0 * (1.0 - better / than)


def rms_pairs(rules, rule, pairs, criteria, rms, mode):
    """Cases over (better, than) pairs and criteria of rms_v20.csv rows (indexed by system, mode)."""
    cases = []
    for b, t in pairs:
        if rule == "marginally_greater":
            adv = max(100.0 * (rms.loc[(t, mode), c] / rms.loc[(b, mode), c] - 1.0) for c in criteria)
            top = rules.p["marginally_greater"]["tolerance_pct"]
            cases.append(interval(adv, rules.tie, top, rules.tie / 2, 2 * top))
            continue
        for c in criteria:
            if rule == "comparable":
                change = 100.0 * (rms.loc[(b, mode), c] / rms.loc[(t, mode), c] - 1.0)
                tol = rules.p["comparable"]["tolerance_pct"]
                cases.append(interval(change, -tol, tol, -2 * tol, 2 * tol))
            elif rule == "significant":
                cases.append(at_least(improvement(rms.loc[(b, mode), c], rms.loc[(t, mode), c]), rules.p["significant"]["threshold_pct"]))
            else:  # better_than, better_than_all: more than a tie
                cases.append(at_least(improvement(rms.loc[(b, mode), c], rms.loc[(t, mode), c]), rules.tie))
    return sentence(cases)


def edge_found(f, holds, edge, upper):
    """Where the relation stops holding nearest a stated edge: walk outwards while it holds at the edge, inwards
    while it does not, and return the last frequency with the edge's state."""
    i = min(max(int(np.searchsorted(f, edge)), 0), f.size - 1)
    state = holds[i]
    step = (1 if upper else -1) * (1 if state else -1)
    while 0 <= i + step < f.size and holds[i + step] == state:
        i += step
    return f[i]


def frequency_range(rules, f, ratio, relation, band, stated, analysis, significant=False):
    """One case: coverage and stated edges together, on the visible relation."""
    p = rules.p["frequency_range"]
    gap = rules.visible(significant) / 100.0
    if relation == "below":
        holds = np.sqrt(ratio) < 1 - gap
    elif relation == "above":
        holds = np.sqrt(ratio) > 1 + gap
    else:
        holds = np.abs(np.sqrt(ratio) - 1) <= rules.p["comparable"]["tolerance_pct"] / 100
    inside = (f >= band[0]) & (f <= band[1])
    frac = 100.0 * holds[inside].mean()
    need = 100.0 * p["min_fraction"]
    ok, half, margin = frac >= need, frac >= need / 2, frac - need
    width, allowed = math.log2(band[1] / band[0]), math.log2(p["edge_factor"])
    for edge, upper in ((band[0], False), (band[1], True)):
        if not stated or edge <= analysis[0] * 1.0001 or edge >= analysis[1] * 0.9999:
            continue
        off = abs(math.log2(edge_found(f, holds, edge, upper) / edge))
        ok, half = ok and off <= allowed, half and off <= 2 * allowed
        margin = min(margin, 100.0 * (allowed - off) / width)
    return verdict_of(ok, half), margin


def band_rms_improvement(f, s, r, band):
    grid = np.concatenate([[band[0]], f[(f > band[0]) & (f < band[1])], [band[1]]])
    ms = lambda y: np.trapezoid(np.interp(grid, f, y), 2 * np.pi * grid)  # noqa: E731
    return 100.0 * (1.0 - math.sqrt(ms(s) / ms(r)))


def psd_band(rules, claim, psd, mode, analysis):
    band = tuple(claim["band_hz"]) if "band_hz" in claim else rules.bands[claim["band"]]
    c = claim["criterion"]
    ref = psd[(psd.system == claim["reference"]) & (psd["mode"] == mode)]
    cases = []
    for sid in claim["systems"]:
        sub = psd[(psd.system == sid) & (psd["mode"] == mode)]
        f = sub.f_hz.to_numpy()
        cases.append(frequency_range(rules, f, sub[c].to_numpy() / ref[c].to_numpy(), claim["relation"], band, "band_hz" in claim, analysis,
                                     claim.get("strength") == "significant"))
        if claim.get("strength") == "significant":
            cases.append(at_least(band_rms_improvement(f, sub[c].to_numpy(), ref[c].to_numpy(), band), rules.p["significant"]["threshold_pct"]))
    return sentence(cases)


def preview_gain(rules, claim, preview, rms, mode):
    sweep = preview[(preview.system == claim["system"]) & (preview["mode"] == mode)].set_index("preview_s")
    cases = []
    for c in claim["criteria"]:
        gain = improvement(sweep.loc[claim["preview_s"], c], rms.loc[(claim["baseline"], mode), c])
        if claim["rule"] == "more_than":
            cases.append(at_least(gain, claim["paper_value"]))
        elif claim["rule"] == "about":
            cases.append(about(rules, gain, claim["paper_value"]))
        else:
            cases.append(at_least(gain, rules.p["significant"]["threshold_pct"]))
    return sentence(cases)


def speed_value(rules, claim, sweeps, mode):
    """The single-valued speed metrics (limit, peak, peak speed, gain and loss at a speed) and their verdicts."""
    get = lambda sid: sweeps[sid][sweeps[sid]["mode"] == mode].sort_values("speed")  # noqa: E731
    pre, base, ref = get(claim["preview"]), get(claim["baseline"]), get(claim["reference"])
    v = pre.speed.to_numpy()
    c = claim["criterion"]
    gain = improvement(pre[c].to_numpy(), base[c].to_numpy())
    over_ref = improvement(pre[c].to_numpy(), ref[c].to_numpy())
    metric = claim["metric"]
    if metric == "limit_speed":
        threshold = rules.p["significant"]["threshold_pct"]
        i = int(np.nonzero(gain >= threshold)[0][-1])
        value = v[i] + (gain[i] - threshold) / (gain[i] - gain[i + 1]) * (v[i + 1] - v[i])
        return about(rules, value, claim["paper_value"], "limited_to")
    if metric == "peak_improvement":
        inside = (v >= claim["over_speeds"][0]) & (v <= claim["over_speeds"][1])
        return about(rules, over_ref[inside].max(), claim["paper_value"], "up_to")
    if metric == "peak_speed":
        a, b = claim["range"]
        w = b - a
        return interval(v[int(np.argmax(over_ref))], a, b, a - w / 2, b + w / 2)
    i = int(np.nonzero(np.isclose(v, claim["at_speed"]))[0][0])
    value = gain[i] if metric == "gain_at_speed" else -gain[i]
    return about(rules, value, claim["paper_value"])


def recompute(claim, rules, tables, mode):
    """The (verdict, margin) of one claim row, or None for a kind this module does not cover."""
    kind = claim["kind"]
    if kind == "table_value":
        t = tables["table4"] if claim["table"] == "table4" else tables["table5"]
        for k, want in claim["select"].items():
            t = t[t[k] == want]
        return printed_value(rules, float(t[claim["column"]].iloc[0]), claim["paper_value"])
    if kind == "rms_pairs":
        better, than = list(claim["better"]), list(claim["than"])
        pairs = [(b, t) for b in better for t in than if b != t] if claim.get("pairs") == "all" else list(zip(better, than))
        return rms_pairs(rules, claim["rule"], pairs, claim["criteria"], tables["rms"], mode)
    if kind == "preview_gain":
        return preview_gain(rules, claim, tables["preview"], tables["rms"], mode)
    if kind == "psd_band" and claim["rule"] == "frequency_range":
        return psd_band(rules, claim, tables["psd"], mode, tables["analysis_band"])
    if kind == "speed_metric" and claim["metric"] in ("limit_speed", "peak_improvement", "peak_speed", "gain_at_speed", "loss_at_speed"):
        return speed_value(rules, claim, tables["speed"], mode)
    return None


def load_tables(root):
    t, d = root / "report/tables", root / "data/derived"
    with np.load(d / "spectra/psd_v20.npz") as columns:  # one array per column
        psd = pd.DataFrame({name: columns[name] for name in columns.files})
    speed = {}
    for path in sorted((d / "sweeps").glob("speed_*.csv")):
        df = pd.read_csv(path)
        speed[str(df.system.iloc[0])] = df
    return {"table4": pd.read_csv(t / "table4_passive_modes.csv"), "table5": pd.read_csv(t / "table5_passive_rms.csv"),
            "rms": pd.read_csv(t / "rms_v20.csv").set_index(["system", "mode"]), "psd": psd, "speed": speed,
            "preview": pd.concat([pd.read_csv(p) for p in sorted((d / "sweeps").glob("preview_*.csv"))], ignore_index=True),
            "analysis_band": (float(psd.f_hz.min()), float(psd.f_hz.max()))}
