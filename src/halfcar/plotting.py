"""Figures of the paper (4-9) and the passive PSD figure.

Only this module imports matplotlib, so jobs that do not plot start fast.
Figure functions take the generated tables (pandas DataFrames) and return a
matplotlib Figure; :func:`halfcar.io.save_figure` writes it without
timestamps.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .systems import get  # noqa: E402

STYLE = {
    "svg.hashsalt": "halfcar-preview",
    "font.family": "DejaVu Sans",
    "font.size": 8.5,
    "axes.titlesize": 9,
    "axes.labelsize": 8.5,
    "legend.fontsize": 7.5,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.2,
    "pdf.fonttype": 42,
    "savefig.bbox": "standard",
}

COLORS = {
    "passive": "#000000",
    "sa_ic": "#1f77b4",
    "sa_ic_cr": "#2ca02c",
    "sa_ic_la": "#ff7f0e",
    "sa_ic_cr_la": "#d62728",
    "fa_ic": "#9467bd",
    "fa_ic_cr": "#8c564b",
    "fa_ic_la": "#e377c2",
    "fa_ic_cr_la": "#17becf",
}

LABELS = {
    "FTD": "front tyre deflection",
    "RTD": "rear tyre deflection",
    "FSD": "front suspension deflection",
    "RSD": "rear suspension deflection",
    "HPA": "human perceived acceleration",
}
SHORT_LABELS = {"FTD": "front tyre defl.", "RTD": "rear tyre defl.", "FSD": "front susp. defl.", "RSD": "rear susp. defl.", "HPA": "HPA"}
PSD_UNITS = {"FTD": "m$^2$/(rad/s)", "RTD": "m$^2$/(rad/s)", "FSD": "m$^2$/(rad/s)", "RSD": "m$^2$/(rad/s)", "HPA": "g$^2$/(rad/s)"}
MODE_TITLES = {"paper": "paper mode (own design road)", "exact": "exact delay road"}


def _figure(nrows: int, ncols: int, width: float = 7.2, height: float = 2.3):
    plt.rcParams.update(STYLE)
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height * nrows), squeeze=False, layout="constrained")
    return fig, axes


MAX_LINE_POINTS = 1000  # per PSD line: the log grid stays far finer than any resonance width


def _thin(df: pd.DataFrame) -> pd.DataFrame:
    """Every k-th row so a PSD line has at most MAX_LINE_POINTS points (keeps both band edges)."""
    step = max(1, int(np.ceil(len(df) / MAX_LINE_POINTS)))
    keep = np.zeros(len(df), dtype=bool)
    keep[::step] = True
    keep[-1] = True
    return df[keep]


def _label(system_id: str) -> str:
    return get(system_id).label


def psd_panels(psd: pd.DataFrame, systems: list[str], criteria: list[str], modes: list[str], title: str):
    """Rows: evaluation modes; columns: criteria; one line per system."""
    fig, axes = _figure(len(modes), len(criteria))
    for i, mode in enumerate(modes):
        for j, crit in enumerate(criteria):
            ax = axes[i, j]
            for sid in systems:
                sub = _thin(psd[(psd["system"] == sid) & (psd["mode"] == mode)])
                ax.loglog(sub["f_hz"], sub[crit], color=COLORS[sid], label=_label(sid),
                          lw=1.6 if sid == "passive" else 1.1)
            ax.set_xlim(sub["f_hz"].min(), sub["f_hz"].max())
            ax.set_title(f"({chr(97 + j)}) {SHORT_LABELS[crit]}" + (f", {mode}" if len(modes) > 1 else ""))
            ax.set_xlabel("frequency, Hz")
            ax.set_ylabel(f"PSD, {PSD_UNITS[crit]}")
    _bottom_legend(fig, axes[0, 0], len(systems))
    fig.suptitle(title + ("\nrows: " + "; ".join(MODE_TITLES[m] for m in modes) if len(modes) > 1 else ""), fontsize=9.5)
    return fig


def _bottom_legend(fig, ax, ncol: int) -> None:
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=ncol, frameon=False)


def passive_psd(psd: pd.DataFrame, speed: float):
    """The five passive PSDs at ``speed``, exact-delay road, with independent inputs for contrast."""
    crits = ["FTD", "RTD", "FSD", "RSD", "HPA"]
    fig, axes = _figure(2, 3, height=2.5)
    styles = {"exact": ("-", "exact wheelbase delay"), "independent": ("--", "independent front/rear inputs")}
    for k, crit in enumerate(crits):
        ax = axes.flat[k]
        for mode, (ls, lab) in styles.items():
            sub = _thin(psd[psd["mode"] == mode])
            ax.loglog(sub["f_hz"], sub[crit], ls, color="black" if mode == "exact" else "0.55", label=lab)
        ax.set_title(SHORT_LABELS[crit])
        ax.set_xlabel("frequency, Hz")
        ax.set_ylabel(f"PSD, {PSD_UNITS[crit]}")
        ax.set_xlim(psd["f_hz"].min(), psd["f_hz"].max())
    handles, labels = axes.flat[0].get_legend_handles_labels()
    axes.flat[-1].axis("off")
    axes.flat[-1].legend(handles, labels, loc="center", frameon=False)
    fig.suptitle(f"Passive half car, output PSDs at {speed:g} m/s", fontsize=9.5)
    return fig


def improvement_bars(rms: pd.DataFrame, systems: list[str]):
    """Fig 5: percentage improvement of each RMS over passive, one group per criterion."""
    crits = ["FTD", "RTD", "FSD", "RSD", "HPA"]
    modes = ["paper", "exact"]
    fig, axes = _figure(1, 2, height=3.0)
    width = 0.8 / len(systems)
    x = np.arange(len(crits))
    for ax, mode in zip(axes[0], modes):
        for k, sid in enumerate(systems):
            row = rms[(rms["system"] == sid) & (rms["mode"] == mode)].iloc[0]
            vals = [row[f"{c}_impr_pct"] for c in crits]
            ax.bar(x - 0.4 + width * (k + 0.5), vals, width, color=COLORS[sid], label=_label(sid))
        ax.axhline(0, color="black", lw=0.6)
        ax.set_xticks(x, crits)
        ax.set_ylabel("improvement over passive, %")
        ax.set_title(MODE_TITLES[mode])
    _bottom_legend(fig, axes[0, 0], len(systems))
    fig.suptitle("RMS improvement of active systems over passive, 0.1-30 Hz", fontsize=9.5)
    return fig


def rsd_vs_speed(sweeps: pd.DataFrame, systems: list[str]):
    """Fig 6: rear suspension deflection improvement over passive against speed."""
    fig, axes = _figure(1, 2, height=3.0)
    for ax, mode in zip(axes[0], ["paper", "exact"]):
        passive = sweeps[(sweeps["system"] == "passive") & (sweeps["mode"] == mode)].set_index("speed")["RSD"]
        for sid in systems:
            sub = sweeps[(sweeps["system"] == sid) & (sweeps["mode"] == mode)].set_index("speed")["RSD"]
            impr = 100.0 * (1.0 - sub / passive.loc[sub.index])
            ax.plot(sub.index, impr, marker="o", ms=2.5, color=COLORS[sid], label=_label(sid),
                    ls="-" if get(sid).cr else "--")
        ax.axvspan(7, 10, color="0.9", lw=0)
        ax.axvline(17, color="0.5", lw=0.7, ls=":")
        ax.set_xlabel("vehicle speed, m/s")
        ax.set_ylabel("RSD improvement over passive, %")
        ax.set_title(MODE_TITLES[mode])
    _bottom_legend(fig, axes[0, 0], len(systems))
    fig.suptitle("Rear suspension deflection: wheelbase preview against speed (shaded 7-10 m/s, dotted 17 m/s)", fontsize=9.5)
    return fig


def improvement_vs_preview(sweep: pd.DataFrame, baseline: pd.DataFrame):
    """Fig 8: improvement over the no-preview design against preview time."""
    groups = [("tyre deflections", ["FTD", "RTD"]), ("suspension deflections", ["FSD", "RSD"]), ("HPA", ["HPA"])]
    fig, axes = _figure(1, 3, height=2.8)
    line_colors = {"FTD": "#1f77b4", "RTD": "#d62728", "FSD": "#1f77b4", "RSD": "#d62728", "HPA": "#2ca02c"}
    for k, (ax, (title, crits)) in enumerate(zip(axes[0], groups)):
        for mode, ls in (("paper", "-"), ("exact", "--")):
            base = baseline[baseline["mode"] == mode].iloc[0]
            sub = sweep[sweep["mode"] == mode].sort_values("preview_s")
            for c in crits:
                ax.plot(sub["preview_s"], 100.0 * (1.0 - sub[c] / base[c]), ls, color=line_colors[c], label=f"{c}, {mode}")
        ax.axhline(0, color="black", lw=0.6)
        ax.set_title(f"({chr(97 + k)}) {title}")
        ax.set_xlabel("preview time, s")
        ax.set_ylabel("improvement over SA+IC, %")
        ax.legend(frameon=False, loc="lower right")
    fig.suptitle("SA+IC+Cr+LA against preview time (solid: paper mode, dashed: exact delay)", fontsize=9.5)
    return fig


def bump_histories(histories: pd.DataFrame, systems: list[str], speed: float, preview_time: float):
    """Fig 9: six panels of time histories over the sine bump."""
    panels = [("road", "road input, m"), ("HPA", "HPA, g"), ("FTD", "front tyre deflection, m"),
              ("RTD", "rear tyre deflection, m"), ("FSD", "front suspension deflection, m"), ("RSD", "rear suspension deflection, m")]
    fig, axes = _figure(3, 2, height=2.0)
    for k, (ax, (col, ylabel)) in enumerate(zip(axes.flat, panels)):
        if col == "road":
            sub = histories[histories["system"] == systems[0]]
            ax.plot(sub["t_s"], sub["road_front"], color="black", label="front wheel")
            ax.plot(sub["t_s"], sub["road_rear"], color="0.5", ls="--", label="rear wheel")
        else:
            for sid in systems:
                sub = histories[histories["system"] == sid]
                ax.plot(sub["t_s"], sub[col], color=COLORS[sid], label=_label(sid))
        ax.set_title(f"({chr(97 + k)}) {ylabel.split(',')[0]}")
        ax.set_xlabel("time, s")
        ax.set_ylabel(ylabel)
        ax.legend(frameon=False, loc="upper right")
    fig.suptitle(f"Sine bump at {speed:g} m/s, preview time {preview_time:g} s", fontsize=9.5)
    return fig
