"""The ambiguity register: each reading, its alternatives and their measured effect.

The passages, readings and alternatives are text in
``data/paper/ambiguities.yaml``; the ``effect`` column is computed here from
the models, so every number in it is generated.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .ambiguity import best_rho_r, sensitivity
from .params import Bump, Road, Vehicle, Weights
from .readings import Readings
from .frequency import CRITERIA
from .systems import get

REGISTER_COLUMNS = ["id", "known_issue", "paper_text", "reading_chosen", "alternatives", "effect"]


def _changes(df: pd.DataFrame) -> str:
    """'SA+IC: HPA +2.1 %, RSD -0.3 %; ...' for the criteria that move by 0.05 % or more."""
    def change(c, pct):
        # beyond +1000 % a factor reads better than a percentage
        return f"{c} x{1 + pct / 100:.3g}" if pct >= 1000 else f"{c} {pct:+.1f} %"

    parts = []
    for row in df.itertuples(index=False):
        moved = [change(c, getattr(row, f"{c}_change_pct")) for c in CRITERIA if abs(getattr(row, f"{c}_change_pct")) >= 0.05]
        parts.append(f"{get(row.system).label}: " + (", ".join(moved) if moved else "no change above 0.05 %"))
    return "; ".join(parts)


def build_register(entries: list[dict], vehicle: Vehicle, road: Road, weights: dict[str, Weights], bump: Bump,
                   speed: float, preview_time: float, bump_speed: float, bump_preview_time: float, omega: np.ndarray,
                   readings: Readings, rho_search: pd.DataFrame, hpa_table: pd.DataFrame, shapes: pd.DataFrame,
                   paper_hpa: float, rms: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The register (DESIGN.md columns) and the long table of sensitivity runs behind it.

    ``rms`` is the nominal-speed table ``rms_v20.csv`` (both evaluation modes).
    """
    runs = []

    def run(entry_id: str, label: str, systems, alternative=None, alt_weights=None):
        df = sensitivity(vehicle, road, weights, speed, preview_time, omega, systems, alternative or {}, readings, alt_weights)
        df.insert(0, "alternative", label)
        df.insert(0, "id", entry_id)
        runs.append(df)
        return df

    effects = {}
    # A1: slow-active rho_R
    best = best_rho_r(rho_search)
    chosen = weights["slow_active"].rhoR
    totals = rho_search.groupby("rhoR")["total_score"].first()
    literal = float(totals.index[np.argmin(np.abs(np.log(totals.index / 1.3e-4)))])
    lit_w = dict(weights)
    lit_w["slow_active"] = weights["slow_active"].replace(rhoR=literal)
    df = run("A1", f"slow-active rho_R = {literal:g}", ["sa_ic", "sa_ic_cr"], alt_weights=lit_w)
    effects["A1"] = (f"Search over {totals.size} candidates: best total score {totals.min():.2f} at rho_R = {best:g} m^-2 "
                     f"(in use: {chosen:g}); rho_R = {literal:g} scores {totals.loc[literal]:.2f}. "
                     f"With rho_R = {literal:g} at {speed:g} m/s, exact road: " + _changes(df))
    # A2: driver seat
    chosen_hpa = hpa_table[(hpa_table.driver_side == readings.driver_side) & (hpa_table.signal == "ISO filter of eq 58") & (hpa_table.road == "exact delay")]
    texts = []
    for side in ("front", "eq56_literal"):
        if side == readings.driver_side:
            continue
        alt_hpa = hpa_table[(hpa_table.driver_side == side) & (hpa_table.signal == "ISO filter of eq 58") & (hpa_table.road == "exact delay")]
        df = run("A2", f"driver_side = {side}", ["sa_ic", "fa_ic"], {"driver_side": side})
        texts.append(f"{side}: passive HPA {alt_hpa.hpa_g.iloc[0]:.5f} g ({alt_hpa.err_pct.iloc[0]:+.1f} % vs Table 5); " + _changes(df))
    effects["A2"] = (f"Chosen ({readings.driver_side}): passive HPA {chosen_hpa.hpa_g.iloc[0]:.5f} g ({chosen_hpa.err_pct.iloc[0]:+.1f} % vs Table 5). "
                     + " | ".join(texts))
    # A3: what rho_1 weights
    alt = "a_d" if readings.weighted_acceleration == "hpa" else "hpa"
    df = run("A3", f"weighted_acceleration = {alt}", ["sa_ic", "sa_ic_cr", "fa_ic"], {"weighted_acceleration": alt})
    effects["A3"] = f"Weighting {alt} instead: " + _changes(df) + " (fully active rho_1 = 0, so its design cannot change)."
    # A4: preview kernel
    alt = "as_printed" if readings.preview_kernel == "closed_loop_transpose" else "closed_loop_transpose"
    df = run("A4", f"preview_kernel = {alt}", ["sa_ic_cr_la", "fa_ic_cr_la"], {"preview_kernel": alt})
    effects["A4"] = f"Kernel e^(A_c s) instead of e^(A_c' s), t_p = {preview_time:g} s: " + _changes(df)
    # A5: Padé order
    alt = 1 if readings.pade_order == 2 else 2
    df = run("A5", f"pade_order = {alt}", ["sa_ic_cr", "fa_ic_cr"], {"pade_order": alt})
    effects["A5"] = f"Order-{alt} Padé in the design instead: " + _changes(df)
    # A6: integral signal
    alt = "actuator_stroke" if readings.integral_signal == "suspension_deflection" else "suspension_deflection"
    df = run("A6", f"integral_signal = {alt}", ["sa_ic", "sa_ic_cr"], {"integral_signal": alt})
    effects["A6"] = f"Integrating the {alt.replace('_', ' ')} instead: " + _changes(df)
    # A7: wheel-hop labels
    sh = shapes.set_index("mode")
    effects["A7"] = (f"rear_wheel_hop at {sh.loc['rear_wheel_hop', 'wn_rad_s']:.2f} rad/s carries "
                     f"{100 * sh.loc['rear_wheel_hop', 'share_rear_wheel_hop']:.1f} % of its kinetic energy in the rear wheel; "
                     f"front_wheel_hop at {sh.loc['front_wheel_hop', 'wn_rad_s']:.2f} rad/s carries "
                     f"{100 * sh.loc['front_wheel_hop', 'share_front_wheel_hop']:.1f} % in the front wheel.")
    # A8: fully active rho_1
    fa_alt = dict(weights)
    fa_alt["fully_active"] = weights["fully_active"].replace(rho1=weights["slow_active"].rho1)
    df = run("A8", f"fully active rho1 = {weights['slow_active'].rho1:g}", ["fa_ic", "fa_ic_cr"], alt_weights=fa_alt)
    effects["A8"] = f"Fully active rho_1 = {weights['slow_active'].rho1:g} instead of {weights['fully_active'].rho1:g}: " + _changes(df)
    # A9: HPA gap
    best_row = hpa_table.iloc[int(np.argmin(np.abs(hpa_table.err_pct)))]
    effects["A9"] = (f"Chosen reading: {chosen_hpa.hpa_g.iloc[0]:.5f} g ({chosen_hpa.err_pct.iloc[0]:+.1f} %). Of {len(hpa_table)} readings tried "
                     f"the nearest is {best_row.driver_side} seat, {best_row.signal}, {best_row.road} road: {best_row.hpa_g:.5f} g "
                     f"({best_row.err_pct:+.1f} %); paper {paper_hpa:g} g.")
    # A10: evaluation road
    texts = []
    impr = rms.set_index(["system", "mode"])
    for sid in ("sa_ic", "fa_ic"):
        paper, exact = impr.loc[(sid, "paper")], impr.loc[(sid, "exact")]
        texts.append(f"{get(sid).label} RSD improvement {paper['RSD_impr_pct']:.1f} % (paper mode) vs {exact['RSD_impr_pct']:.1f} % (exact), "
                     f"HPA {paper['HPA_impr_pct']:.1f} % vs {exact['HPA_impr_pct']:.1f} %")
    effects["A10"] = f"At {speed:g} m/s: " + "; ".join(texts)
    # A11: bump start
    effects["A11"] = (f"t_b1 = L_b1 / v = {bump.Lb1 / bump_speed:.3g} s against t_p = {bump_preview_time:g} s; "
                      f"the rear wheel meets the bump {vehicle.delay(bump_speed):.3g} s after the front.")
    rows = []
    for e in entries:
        rows.append({"id": e["id"], "known_issue": "" if e.get("known_issue") is None else str(e["known_issue"]),
                     "paper_text": e["paper_text"], "reading_chosen": e["reading"], "alternatives": e["alternatives"],
                     "effect": effects[e["id"]]})
    missing = set(effects) - {e["id"] for e in entries}
    if missing:
        raise KeyError(f"register entries missing from the ambiguity file: {sorted(missing)}")
    return pd.DataFrame(rows, columns=REGISTER_COLUMNS), pd.concat(runs, ignore_index=True)
