"""The figures: one registered function each, drawing generated tables.

Every function takes ``data`` (the figure's input tables by key, pandas
DataFrames), ``systems`` (the :class:`halfcar.model.systems.System` rows the figure
shows, in table order) and ``params`` (the figure table's parameters), and
returns a matplotlib Figure. Only this module imports matplotlib. The layout is
fixed (no layout engine runs), lines are thinned, and one style serves all.
"""

from __future__ import annotations

import textwrap
from typing import Callable, Mapping, Sequence

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.figure import Figure  # not pyplot: no GUI backend to choose, no global figure registry
from matplotlib.ticker import NullLocator

from ..model.criteria import BY_NAME, CRITERIA
from ..model.systems import System, find, load_systems
from .styles import style

STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 8.0,
    "axes.titlesize": 8.5,
    "axes.labelsize": 8.0,
    "legend.fontsize": 7.0,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.1,
    "pdf.fonttype": 3,
    "savefig.bbox": "standard",
    "path.simplify": True,
    # Titles at a fixed height: otherwise every draw measures the tick labels to place them.
    "axes.titley": 1.0,
}
MODE_TITLES = {"paper": "paper mode (own design road)", "pade": "one Padé road", "exact": "exact-delay road"}
MODE_STYLES = {"paper": "-", "pade": "--", "exact": ":"}
MAX_LINE_POINTS = 600  # per PSD line: still far finer than any resonance width on the log axis
WIDTH = 7.2  # inches, the report's text width
TITLE_CHARACTERS = 100  # a 9 pt title line across WIDTH (DejaVu Sans, about 5 pt a character)
TITLE_LINE = 0.16  # inches per title line

FIGURES: dict[str, Callable[..., Figure]] = {}


def figure(name: str):
    """Register a figure function under ``name`` (the figure table's ``function``)."""
    def register(fn):
        FIGURES[name] = fn
        return fn
    return register


def draw_figure(function: str, tables: Mapping[str, pd.DataFrame], system_ids: Sequence[str], params: Mapping,
                settings: Mapping) -> Figure:
    """Figure ``function`` (a name of FIGURES) of ``tables`` for the systems ``system_ids``, with the figure
    row's ``params`` and the run's ``settings`` (speed in m/s, band_hz in Hz, confidence as a fraction), which
    titles may quote; ``band`` and ``confidence`` are also offered as text ("0.1-30 Hz", "95 %")."""
    quoted = {**settings, "band": f"{settings['band_hz'][0]:g}-{settings['band_hz'][1]:g} Hz",
              "confidence": f"{100 * settings['confidence']:g} %"}
    table = load_systems()
    return FIGURES[function](tables, [table[s] for s in system_ids], {**quoted, **params})


def grid(nrows: int, ncols: int, height: float, params: Mapping, top: float = 0.27, bottom: float = 0.85,
         wspace: float = 0.35, hspace: float = 0.55, left: float = 0.08, right: float = 0.98):
    """A figure with a fixed grid of axes under the figure's title (``params["title"]`` with the run settings
    of ``params`` filled in), wrapped to the width.

    ``height`` is the figure's height in inches for a one-line title (each further line adds TITLE_LINE);
    ``top`` (room for the panel titles) and ``bottom`` (x labels and the legend) are margins in inches,
    ``left`` and ``right`` fractions of the width. No layout engine has to run.
    """
    matplotlib.rcParams.update(STYLE)
    lines = textwrap.wrap(params["title"].format(**params), TITLE_CHARACTERS)
    height += TITLE_LINE * (len(lines) - 1)
    fig = Figure(figsize=(WIDTH, height))
    fig.suptitle("\n".join(lines), fontsize=9, y=1.0 - 0.06 / height, va="top")
    axes = fig.subplots(nrows, ncols, squeeze=False)
    top += TITLE_LINE * len(lines)
    fig.subplots_adjust(left=left, right=right, top=1.0 - top / height, bottom=bottom / height, wspace=wspace, hspace=hspace)
    return fig, axes


def log_log(ax) -> None:
    """Log axes with decade ticks only: minor ticks on log axes are most of a PSD figure's drawing time."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_locator(NullLocator())
    ax.yaxis.set_minor_locator(NullLocator())


def thin(f: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every k-th point so a line has at most MAX_LINE_POINTS points (both ends kept)."""
    step = max(1, int(np.ceil(f.size / MAX_LINE_POINTS)))
    keep = np.zeros(f.size, dtype=bool)
    keep[::step] = True
    keep[-1] = True
    return f[keep], y[keep]


def legend_below(fig, ax, ncol: int) -> None:
    """The legend of ``ax``'s labelled artists, centred under the panels."""
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=ncol, frameon=False, bbox_to_anchor=(0.5, 0.0))


def draw(ax, s: System, x, y, **kw):
    look = style(s.id)
    return ax.plot(x, y, color=look.colour, ls=look.linestyle, label=s.label, lw=1.5 if not s.controlled else 1.1, **kw)[0]


@figure("psd_panels")
def psd_panels(data, systems: Sequence[System], params: Mapping):
    """Rows: evaluation modes; columns: criteria; one line per system (Figs 4 and 7)."""
    psd = data["psd_nominal"]
    crits, modes = params["criteria"], params.get("modes", ["paper", "pade", "exact"])
    fig, axes = grid(len(modes), len(crits), 2.0 * len(modes) + 1.0, params, hspace=0.75, left=0.09)
    groups = {key: sub for key, sub in psd.groupby(["system", "mode"], sort=False)}
    for i, mode in enumerate(modes):
        for j, c in enumerate(crits):
            ax = axes[i, j]
            for s in systems:
                sub = groups[(s.id, mode)]
                draw(ax, s, *thin(sub.f_hz.to_numpy(), sub[c].to_numpy()))
            log_log(ax)
            ax.set_xlim(psd.f_hz.min(), psd.f_hz.max())
            ax.set_title(f"({chr(97 + j)}) {BY_NAME[c].short}, {mode}")
            ax.set_xlabel("frequency, Hz")
            ax.set_ylabel(f"PSD, {BY_NAME[c].psd_unit}")
    legend_below(fig, axes[0, 0], len(systems))
    return fig


@figure("passive_psd")
def passive_psd(data, systems, params):
    """The five passive PSDs, exact-delay road against independent inputs."""
    psd = data["passive_psd"]
    fig, axes = grid(2, 3, 4.8, params, bottom=0.5, hspace=0.6, left=0.09)
    styles = {"exact": ("-", "black", "exact wheelbase delay"), "independent": ("--", "0.55", "independent front/rear inputs")}
    for k, c in enumerate(CRITERIA):
        ax = axes.flat[k]
        for mode, (ls, colour, lab) in styles.items():
            sub = psd[psd["mode"] == mode]
            ax.plot(*thin(sub.f_hz.to_numpy(), sub[c].to_numpy()), ls, color=colour, label=lab)
        log_log(ax)
        ax.set_title(BY_NAME[c].short)
        ax.set_xlabel("frequency, Hz")
        ax.set_ylabel(f"PSD, {BY_NAME[c].psd_unit}")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    axes.flat[-1].axis("off")
    axes.flat[-1].legend(handles, labels, loc="center", frameon=False)
    return fig


@figure("road_psd")
def road_psd(data, systems, params):
    """The road's displacement PSD at the run's speed: the paper's first-order filter (what every result uses)
    and ISO 8608's straight line of the same Gd(n0), which it matches above its corner alpha v (dotted)."""
    psd = data["road_psd"]
    road = data["road"].set_index("quantity")["value"] if "road" in data else None
    fig, axes = grid(1, 1, 3.6, params, bottom=0.75, left=0.12, right=0.96)
    ax = axes[0, 0]
    f = psd.f_hz.to_numpy()
    ax.plot(*thin(f, psd.paper.to_numpy()), "-", color="black", label="paper filter, eq 38 (used by every result)")
    ax.plot(*thin(f, psd.iso8608.to_numpy()), "--", color="tab:red", label="ISO 8608 line, $G_d(n) = G_d(n_0)\\,(n/n_0)^{-2}$")
    log_log(ax)
    ax.set_xlim(f.min(), f.max())
    if road is not None:
        corner = float(road["corner_hz"])
        ax.axvline(corner, ls=":", color="0.4", lw=0.9, label=f"filter corner $\\alpha v$ = {corner:.3g} Hz")
        ax.set_title(f"$\\alpha$ = {float(road['alpha']):.3g} 1/m, $\\sigma^2$ = {float(road['sigma2']):.3g} m$^2$, "
                     f"$G_d(n_0)$ = {float(road['Gd_n0']):.3g} m$^3$ (ISO 8608 class {road['iso8608_class']})")
    ax.set_xlabel("frequency, Hz")
    ax.set_ylabel("road displacement PSD, m^2/(rad/s)")
    legend_below(fig, ax, 3)
    return fig


@figure("improvement_bars")
def improvement_bars(data, systems, params):
    """Fig 5: percentage improvement of each RMS over passive, one panel per mode."""
    rms = data["rms"].set_index(["system", "mode"])
    modes = params.get("modes", ["paper", "pade", "exact"])
    fig, axes = grid(1, len(modes), 3.0, params)
    width = 0.8 / len(systems)
    x = np.arange(len(CRITERIA))
    for ax, mode in zip(axes[0], modes):
        for k, s in enumerate(systems):
            row = rms.loc[(s.id, mode)]
            ax.bar(x - 0.4 + width * (k + 0.5), [row[f"{c}_impr_pct"] for c in CRITERIA], width, color=style(s.id).colour,
                   label=s.label, hatch="//" if s.look_ahead else None, edgecolor="white", linewidth=0.3)
        ax.axhline(0, color="black", lw=0.6)
        ax.set_xticks(x, CRITERIA)
        ax.set_ylabel("improvement over passive, %")
        ax.set_title(MODE_TITLES[mode])
    legend_below(fig, axes[0, 0], min(len(systems), 6))
    return fig


def _speed_curves(sweeps: pd.DataFrame, criterion: str) -> dict:
    out = {}
    for (sid, mode), sub in sweeps.groupby(["system", "mode"], sort=False):
        sub = sub.sort_values("speed")
        out[(sid, mode)] = (sub.speed.to_numpy(), sub[criterion].to_numpy())
    return out


@figure("improvement_vs_speed")
def improvement_vs_speed(data, systems, params):
    """Improvement of one criterion over passive against speed, one panel per mode (Fig 6 and its exact-delay twin)."""
    c = params["criterion"]
    curves = _speed_curves(data["speed_sweeps"], c)
    modes = params.get("modes", ["paper", "pade", "exact"])
    fig, axes = grid(1, len(modes), 3.0, params)
    shown = [s for s in systems if s.controlled]
    for ax, mode in zip(axes[0], modes):
        speeds, passive = curves[("passive", mode)]
        for s in shown:
            v, y = curves[(s.id, mode)]
            draw(ax, s, v, 100.0 * (1.0 - y / passive), marker="o", ms=2.2)
        for lo, hi in params.get("shade", []):
            ax.axvspan(lo, hi, color="0.9", lw=0)
        for v in params.get("marks", []):
            ax.axvline(v, color="0.5", lw=0.7, ls=":")
        ax.set_xlabel("vehicle speed, m/s")
        ax.set_ylabel(f"{c} improvement over passive, %")
        ax.set_title(MODE_TITLES[mode])
    legend_below(fig, axes[0, 0], len(shown))
    return fig


@figure("improvement_vs_preview")
def improvement_vs_preview(data, systems, params):
    """Improvement over the same family's design without preview against preview time (Fig 8 and its exact-delay twin).

    One system: panels by criterion group, colours by criterion, line styles by mode (Fig 8). Several:
    rows by mode, columns by criterion, one line per system.
    """
    modes = params.get("modes", ["paper", "pade", "exact"])
    base = data["rms"].set_index(["system", "mode"])
    sweep = {key: sub.sort_values("preview_s") for key, sub in data["preview_sweeps"].groupby(["system", "mode"], sort=False)}
    table = load_systems()
    reference = {s.family: find(table, plant=s.plant, wheelbase="none", look_ahead=False).id for s in systems}

    def curve(s, mode, c):
        sub = sweep[(s.id, mode)]
        return sub.preview_s.to_numpy(), 100.0 * (1.0 - sub[c].to_numpy() / base.loc[(reference[s.family], mode), c])

    if len(systems) == 1:
        groups = params.get("groups", [["FTD", "RTD"], ["FSD", "RSD"], ["HPA"]])
        colours = {"FTD": "#1f77b4", "RTD": "#d62728", "FSD": "#1f77b4", "RSD": "#d62728", "HPA": "#2ca02c"}
        fig, axes = grid(1, len(groups), 3.3, params, bottom=1.05)
        for k, (ax, crits) in enumerate(zip(axes[0], groups)):
            for mode in modes:
                for c in crits:
                    ax.plot(*curve(systems[0], mode, c), MODE_STYLES[mode], color=colours[c], label=f"{c}, {mode}")
            ax.axhline(0, color="black", lw=0.6)
            ax.set_title(f"({chr(97 + k)}) {', '.join(crits)}")
            ax.set_xlabel("preview time, s")
            ax.set_ylabel(f"improvement over {load_systems()[reference[systems[0].family]].label}, %")
        legend_below(fig, axes[0, 0], 3)
    else:
        fig, axes = grid(len(modes), len(CRITERIA), 2.2 * len(modes) + 1.1, params, wspace=0.45, hspace=0.6)
        for i, mode in enumerate(modes):
            for j, c in enumerate(CRITERIA):
                ax = axes[i, j]
                for s in systems:
                    draw(ax, s, *curve(s, mode, c))
                ax.axhline(0, color="black", lw=0.6)
                ax.set_title(f"{c}, {mode}")
                ax.set_xlabel("preview time, s")
                if j == 0:
                    ax.set_ylabel("improvement over IC, %")
        legend_below(fig, axes[0, 0], len(systems))
    return fig


@figure("bump_histories")
def bump_histories(data, systems, params):
    """Fig 9: six panels of time histories over the sine bump."""
    h = data["bump_histories"]
    h = h[h.t_s <= params.get("t_max", 3.0)]
    panels = [("road", "road input, m"), ("HPA", "HPA, g"), ("FTD", "front tyre deflection, m"),
              ("RTD", "rear tyre deflection, m"), ("FSD", "front suspension deflection, m"), ("RSD", "rear suspension deflection, m")]
    fig, axes = grid(3, 2, 7.0, params, bottom=0.8, hspace=0.65, wspace=0.35, left=0.12)
    groups = {sid: sub for sid, sub in h.groupby("system", sort=False)}
    for k, (ax, (col, ylabel)) in enumerate(zip(axes.flat, panels)):
        if col == "road":
            sub = groups[systems[0].id]
            ax.plot(sub.t_s, sub.road_front, color="black", label="front wheel")
            ax.plot(sub.t_s, sub.road_rear, color="0.5", ls="--", label="rear wheel")
            ax.legend(frameon=False, loc="upper right")
        else:
            for s in systems:
                sub = groups[s.id]
                draw(ax, s, sub.t_s.to_numpy(), sub[col].to_numpy())
        ax.set_title(f"({chr(97 + k)}) {ylabel.split(',')[0]}")
        ax.set_xlabel("time, s")
        ax.set_ylabel(ylabel)
    legend_below(fig, axes[0, 1], len(systems))
    return fig


@figure("pade_order")
def pade_order(data, systems, params):
    """RMS on the exact road of the Padé designs against their order, relative to the exact-delay design of the same plant."""
    t = data["pade_order"]
    fig, axes = grid(1, len(CRITERIA), 2.8, params, wspace=0.45, left=0.08)
    table = load_systems()
    for ax, c in zip(axes[0], CRITERIA):
        for sid, sub in t[t.kind == "pade"].groupby("system", sort=False):
            sub = sub.sort_values("pade_order")
            exact = t[(t.plant == sub.plant.iloc[0]) & (t.kind == "exact")][c].iloc[0]
            ax.plot(sub.pade_order, 100.0 * (sub[c] / exact - 1.0), "o-", color=style(sid).colour, ms=3,
                    label=f"{table[sid].label}, Padé order n")
        ax.axhline(0.0, color="black", ls=":", lw=1.0, label="exact-delay design (Crx)")
        ax.set_title(BY_NAME[c].short)
        ax.set_xlabel("Padé order")
        if c == CRITERIA[0]:
            ax.set_ylabel("RMS against the exact-delay design, %")
        ax.set_xticks(sorted(set(t.pade_order.dropna().astype(int))))
    legend_below(fig, axes[0, 0], 3)
    return fig


# The two Monte Carlo routes (halfcar.analysis.montecarlo): pooled estimate and interval columns, and how each is drawn.
MC_ROUTES = (("rms_time", "ci_low", "ci_high", "main route (the PSD chain's closed loop)", "o", "#000000"),
             ("rms_eom", "eom_ci_low", "eom_ci_high", "EOM route (equations of motion, true delay, RK4)", "s", "#d62728"))


@figure("monte_carlo")
def monte_carlo(data, systems, params):
    """Time-domain Monte Carlo RMS of both routes with their pooled intervals, relative to the frequency-domain RMS."""
    t = data["monte_carlo"]
    fig, axes = grid(1, len(CRITERIA), 4.2, params, bottom=0.8, wspace=0.12, left=0.14)
    order = [s.id for s in systems]
    y = np.arange(len(order))
    # One symmetric scale for all panels, ticks well inside it so that neighbouring panels' labels do not meet.
    reach = max(float((100.0 * (t[col] / t.rms_frequency - 1.0)).abs().max())
                for _, low, high, *_ in MC_ROUTES for col in (low, high))
    limit = 1.15 * reach
    step = 1.0 if limit < 2.5 else 2.0
    ticks = np.arange(-np.floor(0.8 * limit / step), np.floor(0.8 * limit / step) + 1) * step
    for ax, c in zip(axes[0], CRITERIA):
        sub = t[t.criterion == c].set_index("system").loc[order]
        ax.set_xlim(-limit, limit)
        ax.set_xticks(ticks)
        for k, (est, low, high, label, marker, colour) in enumerate(MC_ROUTES):
            rel = 100.0 * (sub[est] / sub.rms_frequency - 1.0)
            lo = 100.0 * (sub[low] / sub.rms_frequency - 1.0)
            hi = 100.0 * (sub[high] / sub.rms_frequency - 1.0)
            ax.errorbar(rel, y + 0.36 * (k - 0.5), xerr=[rel - lo, hi - rel], fmt=marker, ms=2.5, color=colour,
                        elinewidth=0.8, capsize=1.5, label=label)
        ax.axvline(0, color="#7f7f7f", lw=0.8)
        ax.set_title(BY_NAME[c].short)
        ax.set_yticks(y, [s.label for s in systems] if c == CRITERIA[0] else [])
        ax.set_ylim(len(order) - 0.5, -0.5)
    fig.supxlabel("time-domain RMS / frequency-domain RMS - 1, %", y=0.36 / fig.get_figheight(), va="bottom")
    legend_below(fig, axes[0, 0], 2)
    return fig


@figure("actuator_cost")
def actuator_cost(data, systems, params):
    """RMS force, RMS stroke and mean |power| of each actuator, by system."""
    t = data["actuator_cost"]
    panels = [("force_rms_N", "RMS force, N"), ("stroke_rms_m", "RMS stroke, m"), ("stroke_rate_rms_m_s", "RMS stroke rate, m/s"),
              ("power_abs_mean_W", "mean |power|, W")]
    fig, axes = grid(1, len(panels), 3.4, params, wspace=0.25, left=0.14)
    order = [s.id for s in systems if s.controlled]
    y = np.arange(len(order))
    for ax, (col, title) in zip(axes[0], panels):
        for k, (where, shade) in enumerate((("front", 0.35), ("rear", 0.7))):
            sub = t[t.actuator == where].set_index("system").loc[order]
            ax.barh(y + (k - 0.5) * 0.38, sub[col], 0.38, color=[style(sid).colour for sid in order], alpha=shade + 0.3,
                    label=f"{where} actuator")
        ax.set_title(title)
        ax.set_yticks(y, [load_systems()[sid].label for sid in order] if col == panels[0][0] else [])
        ax.invert_yaxis()
    legend_below(fig, axes[0, 0], 2)
    return fig


@figure("study_fractions")
def study_fractions(data, systems, params):
    """The share of cars for which each validated conclusion holds (a study), with its Wilson interval: one line
    per claim, a marker per evaluation mode, the claims in two panels so no axis carries more than about 30
    labels. Rows judged by a printed value (a car's own number against the paper's) are left out."""
    rob = data["claims_robustness"]
    rob = rob[rob.rule != "printed_value"].copy()
    rob["claim"] = rob.id.str.split("@").str[0]
    rob["mode"] = rob.id.str.split("@").str[1].fillna("")
    claims = list(dict.fromkeys(rob.claim))
    halves = [claims[: (len(claims) + 1) // 2], claims[(len(claims) + 1) // 2:]]
    fig, axes = grid(1, 2, 0.13 * len(halves[0]) + 1.6, params, bottom=0.75, wspace=0.75, left=0.17)
    marks = {"paper": ("o", "#1f77b4"), "pade": ("s", "#ff7f0e"), "exact": ("D", "#2ca02c"), "": ("o", "black")}
    offsets = {"paper": -0.22, "pade": 0.0, "exact": 0.22, "": 0.0}
    for ax, shown in zip(axes[0], halves):
        y = {c: k for k, c in enumerate(shown)}
        for mode, (marker, colour) in marks.items():
            sub = rob[(rob["mode"] == mode) & rob.claim.isin(shown)]
            if not len(sub):
                continue
            yy = sub.claim.map(y) + offsets[mode]
            f = 100.0 * sub.fraction
            # the interval holds the share; clipped at zero where rounding puts an end a hair inside it
            err = [np.maximum(f - 100.0 * sub.ci_low, 0.0), np.maximum(100.0 * sub.ci_high - f, 0.0)] if "ci_low" in sub else None
            ax.errorbar(f, yy, xerr=err, fmt=marker, ms=2.6, color=colour, elinewidth=0.7, capsize=1.2, lw=0,
                        label=MODE_TITLES.get(mode, "no road mode"))
        ax.set_yticks(range(len(shown)), shown, fontsize=6)
        ax.set_ylim(len(shown) - 0.5, -0.5)
        ax.set_xlim(-2, 102)
        ax.set_xlabel("cars for which it holds, %")
    legend_below(fig, axes[0, 0], 4)
    return fig


@figure("study_distributions")
def study_distributions(data, systems, params):
    """The spread over the study's cars of the headline improvements over passive (exact-delay road)."""
    dist = data["distributions"]
    cols = [c for c in dist.columns if c.endswith("_impr_pct")]
    fig, axes = grid(1, 1, 0.16 * len(cols) + 1.4, params, bottom=0.6, left=0.25)
    ax = axes[0, 0]
    ax.boxplot([dist[c].to_numpy() for c in cols], vert=False, whis=(2.5, 97.5), showfliers=False)
    table = load_systems()

    def name(col):
        sid, crit = col.removesuffix("_impr_pct").split("__")
        return f"{table[sid].label if sid in table else sid}, {crit}"

    ax.set_yticks(np.arange(1, len(cols) + 1), [name(c) for c in cols], fontsize=6)
    ax.invert_yaxis()
    ax.set_xlabel("improvement over passive, % (boxes: quartiles; whiskers: 2.5 and 97.5 % of the cars)")
    return fig


VERDICT_COLOURS = {"reproduced": "#2ca02c", "partly": "#ffbf00", "not reproduced": "#d62728"}


@figure("rho_r_profile")
def rho_r_profile(data, systems, params):
    """The reading search's rho_R profile: each slow-active claim's verdict (colour) at each rho_R candidate.

    Columns: evaluation modes (a claim without a mode, from a table or the bump, is shown in each); rows of
    panels: the claims in file order, in two halves so no axis carries more than about 25 labels. The value in
    use (``params["rho_in_use"]``, optional) is outlined.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch, Rectangle

    t = data["rho_r_profile"]
    modes = [m for m in ("paper", "pade", "exact") if m in set(t["mode"])]
    claims = list(dict.fromkeys(t.claim))
    halves = [claims[: (len(claims) + 1) // 2], claims[(len(claims) + 1) // 2:]]
    rhos = sorted(set(t.rhoR))
    code = {v: k for k, v in enumerate(VERDICT_COLOURS)}
    cmap = ListedColormap(list(VERDICT_COLOURS.values()))
    fig, axes = grid(2, len(modes), 0.13 * len(claims) + 2.4, params, bottom=0.95, wspace=0.06, hspace=0.12, left=0.2)
    for row, shown in enumerate(halves):
        for col, mode in enumerate(modes):
            ax = axes[row, col]
            sub = t[t["mode"].isin([mode, ""]) | t["mode"].isna()]
            table = sub.pivot_table(index="claim", columns="rhoR", values="verdict", aggfunc="first").reindex(index=shown, columns=rhos)
            z = np.vectorize(lambda v: code.get(v, np.nan), otypes=[float])(table.to_numpy(dtype=object))
            ax.imshow(z, aspect="auto", cmap=cmap, vmin=-0.5, vmax=2.5, interpolation="nearest")
            ax.grid(False)
            ax.set_yticks(range(len(shown)), shown if col == 0 else [], fontsize=6)
            ax.set_xticks(range(len(rhos)), [f"{r:g}" for r in rhos] if row == 1 else [], rotation=90, fontsize=6)
            if row == 0:
                ax.set_title(MODE_TITLES[mode])
            if row == 1:
                ax.set_xlabel("slow-active $\\rho_R$, m$^{-2}$")
            if params.get("rho_in_use") in rhos:
                k = rhos.index(params["rho_in_use"])
                ax.add_patch(Rectangle((k - 0.5, -0.5), 1, len(shown), fill=False, lw=1.2, ec="black"))
    handles = [Patch(color=c, label=v) for v, c in VERDICT_COLOURS.items()]
    if "rho_in_use" in params:
        handles.append(Patch(fill=False, ec="black", label=f"in use ({params['rho_in_use']:g})"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    return fig


@figure("fronts")
def fronts(data, systems, params):
    """The fair comparison's two-dimensional fronts: for each plant (rows: slow-active, fully active) the best HPA
    against RTD with RSD at most the passive car's (left), and against RSD with RTD at most the passive car's
    (right): one staircase per system of the weights study (the passive car's over its springs and dampers in
    every panel), the paper's point designs (Table 6's weights, Table 1's passive car) marked."""
    fronts_of, points = data["pareto_fronts"], data["pareto_points"].set_index("system")
    present = set(fronts_of.system)
    shown = [s for s in systems if s.id in present]
    passive = [s for s in shown if not s.controlled]
    plants = [p for p in ("slow_active", "fully_active") if any(s.plant == p for s in shown)]
    panels = list(dict.fromkeys(zip(fronts_of.axis, fronts_of.bound)))  # (axis, bound)
    fig, axes = grid(len(plants), 2, 2.2 * len(plants) + 0.9, params, bottom=0.9, hspace=0.5, wspace=0.2, left=0.08)
    names = {"slow_active": "slow-active", "fully_active": "fully active"}
    for i, plant in enumerate(plants):
        members = passive + [s for s in shown if s.plant == plant]
        for j, (axis, bound) in enumerate(panels):
            ax = axes[i, j]
            ref_x = float(points.loc["passive", axis]) if "passive" in points.index else None
            top = 0.0
            for s in members:
                f = fronts_of[(fronts_of.system == s.id) & (fronts_of.axis == axis)]
                if f.empty:
                    continue
                x, y = f.axis_value.to_numpy() * 1e3, f["HPA"].to_numpy()
                top = max(top, float(y.max()), float(points.loc[s.id, "HPA"]) if s.id in points.index else 0.0)
                right = max(x[-1], (ref_x or 0) * 1e3 * 1.6)
                look = style(s.id)
                ax.step(np.append(x, right), np.append(y, y[-1]), where="post", color=look.colour, ls=look.linestyle,
                        lw=1.5 if not s.controlled else 1.1, label=s.label)
                if s.id in points.index and points.loc[s.id, "status"] == "ok":
                    p = points.loc[s.id]
                    ax.plot(p[axis] * 1e3, p["HPA"], marker="*" if not s.controlled else "o", ms=6 if not s.controlled else 4.5,
                            mfc="white" if s.controlled else "black", mec=look.colour, mew=1.1, ls="none")
            if ref_x is not None:
                ax.set_xlim(0.0, ref_x * 1e3 * 1.6)
                ax.axvline(ref_x * 1e3, color="0.5", lw=0.6, ls=":")
            ax.set_ylim(0.0, 1.4 * top if top > 0 else None)  # headroom for the legend above the staircases
            ax.set_title(f"({chr(97 + 2 * i + j)}) {names[plant]}: HPA against {axis}, {bound} $\\leq$ passive")
            ax.set_xlabel(f"{axis} RMS, mm")
            ax.set_ylabel("HPA RMS, g")
            ax.legend(loc="upper right", fontsize=6, ncol=2, frameon=True, framealpha=0.9, edgecolor="none")
    note = ("Staircases: the best HPA among a system's designs whose criterion on the axis is at most its value. Markers: the "
            "paper's point designs (Table 6's weights: circles; Table 1's passive car: star). Dotted: the passive car's value.")
    fig.text(0.5, 0.012, "\n".join(textwrap.wrap(note, 140)), ha="center", va="bottom", fontsize=6.5)
    return fig
