"""Benchmarks of the frequency engine, the sweeps and the pipeline (project issue 7).

Run with ``python -m halfcar.bench`` (``make bench``); it is not part of the
tests. Three parts, each written to ``data/derived/benchmarks/<part>.json``
and summarised on stdout:

``engine``
    :meth:`halfcar.frequency.ClosedLoop.response` (``"eig"``, plus ``"solve"``
    and ``"auto"``) for the 24-state slow-active design with combined preview
    (``sa_ic_cr_la`` at 20 m/s, t_p = 0.2 s, five outputs, 4000 frequencies),
    against eq 83 evaluated literally at each frequency (:func:`naive_response`)
    and against python-control frequency responses (:func:`control_response`).
    All routes must agree to 1e-10 relative; the largest differences are recorded.
``sweeps``
    :func:`halfcar.evaluation.speed_sweep` for the Fig 6 systems over the
    config speeds and :func:`halfcar.evaluation.preview_sweep` for
    ``sa_ic_cr_la`` over the config preview times, in one process.
``pipeline``
    Snakemake in a scratch copy of the project: a full rebuild from clean, a
    no-op rerun and the regeneration of one figure after a plotting-only
    change. The PDF (rule ``pdf``, present when pdflatex is installed) is
    left out of the rebuild (``--omit-from pdf``) and timed on its own.

Timings are medians of repeated :func:`time.perf_counter` measurements; the
routes of a part are run round-robin so that a change of machine load hits
them alike, and the load average is recorded. By default the BLAS thread pool
is limited to one thread (``--blas-threads 1``; the process re-executes itself
with ``OPENBLAS_NUM_THREADS`` etc. set): the matrices are small, and on a busy
machine a multi-threaded BLAS measures thread contention rather than the
algorithm. ``--blas-threads inherit`` keeps the environment as it is.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

import numpy as np
import scipy.linalg as sla
import yaml

from .augment import truth_model
from .evaluation import preview_sweep, speed_sweep
from .io import write_json
from .params import load_road, load_vehicle, load_weights
from .readings import Readings
from .frequency import CRITERIA, ClosedLoop, closed_loop, frequency_grid
from .synthesis import design

TOLERANCE = 1e-10
NOMINAL = {"system": "sa_ic_cr_la", "speed": 20.0, "preview_time": 0.2, "band_hz": (0.1, 30.0), "n_freq": 4000}
SPEED_SWEEP_SYSTEMS = ("passive", "sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr")
PREVIEW_SWEEP_SYSTEM = "sa_ic_cr_la"
FIGURE = "figures/fig6_rsd_vs_speed.png"
PLOTTING_SCRIPT = "workflow/scripts/figures.py"
# What a pipeline run needs (tests/conftest.py PROJECT_ENTRIES, plus the library
# sources that rules list as inputs and the committed benchmark snapshot).
PROJECT_ENTRIES = ("Snakefile", "workflow", "data/paper", "report/templates", "report/benchmarks",
                   "figures/.gitkeep", "pyproject.toml", "src")
WORKFLOW_PROFILE = "workflow/profiles/default"
OUTPUTS = ("data/derived", ".snakemake", "report/tables", "report/report.md", "report/report.tex",
           "report/report.pdf", "report/build")
TARGETS = {"engine": "engine >= 50x faster than the solve+expm loop and >= 5x faster than python-control",
           "full_rebuild_s": 20.0, "noop_s": 3.0, "one_figure_s": 5.0}
BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


# --------------------------------------------------------------------------- references


def naive_response(loop: ClosedLoop, omega: np.ndarray) -> np.ndarray:
    """Reference ``Y[f, output, channel]``: eq 83 evaluated literally, one frequency at a time.

    For each ``w`` the preview vector per unit white noise is

        r = (A_c' + jw I)^-1 (expm((A_c' + jw I) t_p) - I) H

    (``np.linalg.solve`` and ``scipy.linalg.expm`` on the shifted matrix, no
    reuse between frequencies), the state ``x = (jw I - A)^-1 (D - G r)`` and the
    outputs ``y = C x - (C_u K2) r``. Without look-ahead preview ``r = 0``. This is
    what :meth:`ClosedLoop.response` must reproduce, and the loop the engine is
    benchmarked against.
    """
    omega = np.asarray(omega, dtype=float)
    n = loop.A.shape[0]
    Y = np.empty((omega.size, loop.C.shape[0], loop.D.shape[1]), dtype=complex)
    if loop.has_preview:
        K = loop._kernel_matrix()
        eye_k = np.eye(K.shape[0])
    for i, w in enumerate(omega):
        rhs = loop.D.astype(complex)
        if loop.has_preview:
            shifted = K + 1j * w * eye_k
            r = np.linalg.solve(shifted, (sla.expm(shifted * loop.preview_time) - eye_k) @ loop.H)
            rhs = rhs - loop.G @ r
        x = np.linalg.solve(1j * w * np.eye(n) - loop.A, rhs)
        Y[i] = loop.C @ x
        if loop.has_preview:
            Y[i] -= loop.CuK2 @ r
    return Y


def control_response(loop: ClosedLoop, omega: np.ndarray) -> np.ndarray:
    """``Y[f, output, channel]`` assembled from python-control frequency responses.

    The plant part is the state-space system ``(A, D, C, 0)``. The preview
    term is not finite-dimensional, but with ``E = expm(A_c' t_p)``

        F(w) H = e^{jw t_p} (jw I + A_c')^-1 E H - (jw I + A_c')^-1 H,

    the responses of ``(-A_c', E H, I, 0)`` and ``(-A_c', H, I, 0)``; the preview
    enters the outputs through ``(A, G, C, C_u K2)``, so
    ``Y = T_D - T_G (F H)`` by numpy broadcasting over frequency.
    """
    import control

    omega = np.asarray(omega, dtype=float)

    def fresp(A, B, C, D):  # (outputs, inputs, F)
        return control.frequency_response(control.ss(A, B, C, D), omega, squeeze=False).frdata

    C, D = loop.C, loop.D
    Y = fresp(loop.A, D, C, np.zeros((C.shape[0], D.shape[1])))
    if loop.has_preview:
        K = loop._kernel_matrix()
        nk, nc = K.shape[0], loop.H.shape[1]
        E = sla.expm(K * loop.preview_time)
        eye_k = np.eye(nk)
        zeros = np.zeros((nk, nc))
        FH = np.exp(1j * omega * loop.preview_time) * fresp(-K, E @ loop.H, eye_k, zeros) - fresp(-K, loop.H, eye_k, zeros)
        TG = fresp(loop.A, loop.G, C, loop.CuK2)  # C (jwI - A)^-1 G + Cu K2
        Y = Y - np.matmul(TG.transpose(2, 0, 1), FH.transpose(2, 0, 1)).transpose(1, 2, 0)
    return np.ascontiguousarray(Y.transpose(2, 0, 1))


def max_relative_difference(Y: np.ndarray, reference: np.ndarray) -> float:
    """``max |Y - reference| / max |reference|`` (the agreement measure of the engine tests)."""
    return float(np.max(np.abs(Y - reference)) / np.max(np.abs(reference)))


def nominal_loop(root: Path, system_id: str = NOMINAL["system"], speed: float = NOMINAL["speed"],
                 preview_time: float = NOMINAL["preview_time"]) -> ClosedLoop:
    """The closed loop of ``system_id`` at ``speed`` wired to its truth model (paper data under ``root``)."""
    vehicle = load_vehicle(root / "data/paper/vehicle.yaml")
    road = load_road(root / "data/paper/road.yaml")
    weights = load_weights(root / "data/paper/weights.yaml")
    d = design(system_id, vehicle, road, weights, speed, preview_time)
    return closed_loop(truth_model(vehicle, road, speed, d), CRITERIA, d, preview_time)


# --------------------------------------------------------------------------- timing helpers


def round_robin(functions: dict[str, Callable[[], object]], repeats: dict[str, int], warmup: int = 1) -> dict[str, list[float]]:
    """Wall times (s) of each function, the functions taking turns (in rotating order) so that drifts of
    the machine load, and what the previous call left in caches and the allocator, hit all alike."""
    for fn in functions.values():
        for _ in range(warmup):
            fn()
    times: dict[str, list[float]] = {name: [] for name in functions}
    names = list(functions)
    for turn in range(max(repeats.values())):
        for name in names[turn % len(names):] + names[:turn % len(names)]:  # rotate who goes first
            fn = functions[name]
            if turn < repeats[name]:
                t0 = time.perf_counter()
                fn()
                times[name].append(time.perf_counter() - t0)
    return times


def summary(times: list[float]) -> dict:
    return {"median_s": float(np.median(times)), "min_s": float(np.min(times)), "max_s": float(np.max(times)),
            "repeats": len(times), "times_s": [float(t) for t in times]}


def environment() -> dict:
    import control
    import scipy
    try:
        import slycot  # noqa: F401
        have_slycot = True
    except ImportError:
        have_slycot = False
    return {
        "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
        "control": control.__version__, "slycot": have_slycot, "machine": platform.machine(),
        "cpu_count": os.cpu_count(), "blas_threads": {k: os.environ.get(k) for k in BLAS_VARIABLES},
        "load_average_start": list(os.getloadavg()),
    }


def _finish(record: dict) -> dict:
    record["environment"]["load_average_end"] = list(os.getloadavg())
    return record


# --------------------------------------------------------------------------- parts


def bench_engine(root: Path, repeats: int = 15, slow_repeats: int = 7) -> dict:
    """Part a: the frequency engine against the per-frequency loop and python-control."""
    loop = nominal_loop(root)
    omega = frequency_grid(NOMINAL["band_hz"], NOMINAL["n_freq"])

    def fresh() -> ClosedLoop:  # a new instance: no eigendecomposition cached from an earlier call
        return dataclasses.replace(loop)

    routes = {
        "engine_eig": lambda: fresh().response(omega, "eig"),
        "engine_auto": lambda: fresh().response(omega, "auto"),
        "engine_solve": lambda: fresh().response(omega, "solve"),
        "naive_solve_expm_loop": lambda: naive_response(fresh(), omega),
        "python_control": lambda: control_response(fresh(), omega),
    }
    results = {name: fn() for name, fn in routes.items()}
    reference = results["naive_solve_expm_loop"]
    differences = {
        "eig_vs_loop": max_relative_difference(results["engine_eig"], reference),
        "eig_vs_control": max_relative_difference(results["engine_eig"], results["python_control"]),
        "control_vs_loop": max_relative_difference(results["python_control"], reference),
        "solve_vs_loop": max_relative_difference(results["engine_solve"], reference),
        "eig_vs_solve": max_relative_difference(results["engine_eig"], results["engine_solve"]),
        "auto_vs_eig": max_relative_difference(results["engine_auto"], results["engine_eig"]),
    }
    counts = {name: (repeats if name.startswith("engine_eig") or name == "engine_auto" else slow_repeats) for name in routes}
    times = round_robin(routes, counts, warmup=0)  # the calls above were the warm-up
    timings = {name: summary(t) for name, t in times.items()}
    eig = timings["engine_eig"]["median_s"]
    ratios = {
        "loop_over_eig": timings["naive_solve_expm_loop"]["median_s"] / eig,
        "control_over_eig": timings["python_control"]["median_s"] / eig,
        "solve_over_eig": timings["engine_solve"]["median_s"] / eig,
        "loop_over_solve": timings["naive_solve_expm_loop"]["median_s"] / timings["engine_solve"]["median_s"],
        "control_over_solve": timings["python_control"]["median_s"] / timings["engine_solve"]["median_s"],
    }
    worst = max(differences.values())
    return {
        "description": f"{NOMINAL['system']} at {NOMINAL['speed']:g} m/s, t_p = {NOMINAL['preview_time']:g} s, "
                       f"{loop.A.shape[0]} states, {len(CRITERIA)} outputs, {omega.size} frequencies",
        "summary": f"eig {eig * 1e3:.1f} ms, solve path {timings['engine_solve']['median_s'] * 1e3:.0f} ms; "
                   f"per-frequency solve+expm loop {timings['naive_solve_expm_loop']['median_s'] * 1e3:.0f} ms "
                   f"({ratios['loop_over_eig']:.0f}x), python-control {timings['python_control']['median_s'] * 1e3:.0f} ms "
                   f"({ratios['control_over_eig']:.0f}x); all agree to {worst:.1e} relative",
        "case": {**NOMINAL, "band_hz": list(NOMINAL["band_hz"]), "outputs": list(CRITERIA), "states": int(loop.A.shape[0]),
                 "kernel_states": int(loop.Ac_design.shape[0]), "channels": int(loop.D.shape[1]), "kernel": loop.kernel},
        "timings": timings,
        "ratios": ratios,
        "max_relative_difference": differences,
        "tolerance": TOLERANCE,
        "agree": all(v <= TOLERANCE for v in differences.values()),
        "targets": {"loop_over_eig": 50.0, "control_over_eig": 5.0},
        "meets_targets": ratios["loop_over_eig"] >= 50.0 and ratios["control_over_eig"] >= 5.0,
        "notes": "Each call builds a fresh ClosedLoop, so the eigendecompositions are part of every engine timing; "
                 "python-control has no slycot here and evaluates each frequency by its own linear solve.",
    }


def load_run_config(root: Path) -> dict:
    with open(root / "workflow/config.yaml") as fh:
        return yaml.safe_load(fh)


def bench_sweeps(root: Path, repeats: int = 5) -> dict:
    """Part b: the speed sweeps (Fig 6) and the preview-time sweep (Fig 8) in one process."""
    cfg = load_run_config(root)
    vehicle, road, weights = (load(root / cfg[key]) for load, key in
                              ((load_vehicle, "vehicle"), (load_road, "road"), (load_weights, "weights")))
    readings = Readings.from_mapping(cfg.get("readings"), "config")
    omega = frequency_grid(cfg["band_hz"], cfg["n_freq"])
    jobs: dict[str, Callable[[], object]] = {
        f"speed_{sid}": (lambda sid=sid: speed_sweep(sid, vehicle, road, weights, cfg["speeds"], omega, readings=readings))
        for sid in SPEED_SWEEP_SYSTEMS
    }
    jobs[f"preview_{PREVIEW_SWEEP_SYSTEM}"] = lambda: preview_sweep(PREVIEW_SWEEP_SYSTEM, vehicle, road, weights, cfg["speed"],
                                                                    cfg["preview_times"], omega, readings=readings)

    def everything():
        for fn in jobs.values():
            fn()

    times = round_robin({"all": everything, **jobs}, {"all": repeats, **{k: repeats for k in jobs}})
    timings = {name: summary(t) for name, t in times.items()}
    evaluations = len(SPEED_SWEEP_SYSTEMS) * len(cfg["speeds"]) * 2 + len(cfg["preview_times"]) * 2
    return {
        "description": f"speed sweeps of {', '.join(SPEED_SWEEP_SYSTEMS)} and the preview-time sweep of {PREVIEW_SWEEP_SYSTEM}",
        "summary": f"{evaluations} evaluations (with a design per speed) at {cfg['n_freq']} frequencies in "
                   f"{timings['all']['median_s']:.2f} s",
        "case": {"speeds": cfg["speeds"], "preview_times": cfg["preview_times"], "speed": cfg["speed"],
                 "n_freq": cfg["n_freq"], "band_hz": cfg["band_hz"], "speed_sweep_systems": list(SPEED_SWEEP_SYSTEMS),
                 "preview_sweep_system": PREVIEW_SWEEP_SYSTEM,
                 "evaluations": evaluations},
        "timings": timings,
        "total_median_s": timings["all"]["median_s"],
        "sum_of_part_medians_s": float(sum(timings[k]["median_s"] for k in jobs)),
    }


def copy_project(root: Path, dest: Path) -> Path:
    """Copy what the pipeline needs (not its outputs) from ``root`` into ``dest``."""
    for entry in PROJECT_ENTRIES:
        src = root / entry
        if not src.exists():
            continue
        target = dest / entry
        target.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, target, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(src, target)
    return dest


def clean_outputs(project: Path) -> None:
    for entry in OUTPUTS:
        path = project / entry
        if path.is_dir():
            shutil.rmtree(path)
        elif path.exists():
            path.unlink()
    for path in (project / "figures").glob("*.p[dn][fg]"):
        path.unlink()


def _snakemake(project: Path, env: dict, *args: str) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    # The same settings as `make` (the local profile: greedy scheduler and friends).
    profile = ["--workflow-profile", WORKFLOW_PROFILE] if (project / WORKFLOW_PROFILE).is_dir() else []
    proc = subprocess.run([sys.executable, "-m", "snakemake", *profile, *args], cwd=project, env=env, capture_output=True,
                          text=True)
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake {' '.join(args)} failed ({proc.returncode}) in {project}:\n"
                           f"{proc.stdout[-3000:]}\n{proc.stderr[-6000:]}")
    return elapsed, proc


def _steps(proc: subprocess.CompletedProcess) -> int:
    """Number of jobs Snakemake ran (0 when nothing was to be done)."""
    found = re.findall(r"(\d+) of (\d+) steps", proc.stdout + proc.stderr)
    return int(found[-1][1]) if found else 0


def _rule_body_times(project: Path) -> dict:
    """``elapsed`` lines of the rule logs (time inside each job's body, without interpreter start-up)."""
    out = {}
    for log in sorted((project / "data/derived/logs").glob("*.log")):
        found = re.findall(r"elapsed ([0-9.]+) s", log.read_text(errors="replace"))
        if found:
            out[log.stem] = float(found[-1])
    return out


def bench_pipeline(root: Path, repeats: int = 3, cores: int = 2, keep: bool = False) -> dict:
    """Part c: full rebuild, no-op rerun and one-figure regeneration in a scratch copy."""
    scratch = Path(tempfile.mkdtemp(prefix="halfcar-bench-"))
    project = copy_project(root, scratch / "project")
    env = {**os.environ, "SOURCE_DATE_EPOCH": os.environ.get("SOURCE_DATE_EPOCH", "1700000000"),
           "PYTHONHASHSEED": "0", "MPLBACKEND": "Agg"}
    core = f"-c{cores}"
    try:
        _, rules = _snakemake(project, env, "--list-rules")
        has_pdf = "pdf" in rules.stdout.split()
        omit = ["--omit-from", "pdf"] if has_pdf else []
        full, noop, figure, jobs, figure_jobs = [], [], [], [], []
        pdf = None
        for turn in range(repeats):
            clean_outputs(project)
            t, proc = _snakemake(project, env, core, "--forceall", *omit)
            full.append(t)
            jobs.append(_steps(proc))
            bodies = _rule_body_times(project)
            t, proc = _snakemake(project, env, core, *omit)
            if _steps(proc) != 0:
                raise RuntimeError(f"the rerun after a full build was not a no-op:\n{proc.stdout[-3000:]}{proc.stderr[-3000:]}")
            noop.append(t)
            if turn == repeats - 1 and has_pdf and shutil.which("pdflatex") and shutil.which("latexmk"):
                t, proc = _snakemake(project, env, core, "report/report.pdf")  # only the pdf rule is left to run
                pdf = {"seconds": t, "jobs": _steps(proc)}
            with open(project / PLOTTING_SCRIPT, "a") as fh:
                fh.write(f"# halfcar.bench: plotting-only change {turn}\n")
            t, proc = _snakemake(project, env, core, FIGURE)
            figure.append(t)
            figure_jobs.append(_steps(proc))
    finally:
        if not keep:
            shutil.rmtree(scratch, ignore_errors=True)
    full_s, noop_s, fig_s = (float(np.median(x)) for x in (full, noop, figure))
    return {
        "description": f"snakemake {core} in a scratch copy, medians of {repeats}",
        "summary": f"full rebuild{' without the PDF' if has_pdf else ''} {full_s:.1f} s, no-op {noop_s:.1f} s, "
                   f"one figure after a plotting-only change {fig_s:.1f} s"
                   + (f", PDF alone {pdf['seconds']:.1f} s" if pdf else "")
                   + f" (snakemake {core}, {os.cpu_count()} CPUs)",
        "commands": {"full_rebuild": f"snakemake {core} --forceall {' '.join(omit)} (after removing all outputs and .snakemake)".replace("  ", " "),
                     "noop": f"snakemake {core} {' '.join(omit)}".strip(),
                     "one_figure": f"append a comment line to {PLOTTING_SCRIPT}; snakemake {core} {FIGURE}"},
        "pdf_excluded": has_pdf,
        "full_rebuild": {**summary(full), "jobs": jobs},
        "noop": summary(noop),
        "one_figure": {**summary(figure), "jobs": figure_jobs},
        "pdf": pdf,
        "rule_body_seconds": bodies,
        "rule_body_total_s": float(sum(bodies.values())),
        # Core-seconds of the rebuild not spent inside rule bodies, per job: interpreter start-up,
        # imports, Snakemake's script wrapper and scheduling (an upper bound when cores sit idle).
        "overhead_per_job_s": float((full_s * cores - sum(bodies.values())) / max(np.median(jobs), 1)),
        "targets": {k: TARGETS[k] for k in ("full_rebuild_s", "noop_s", "one_figure_s")},
        "meets_targets": {"full_rebuild_s": full_s < TARGETS["full_rebuild_s"], "noop_s": noop_s < TARGETS["noop_s"],
                          "one_figure_s": fig_s < TARGETS["one_figure_s"]},
        "scratch": str(project) if keep else None,
        "notes": "The scratch copy runs the halfcar installed in this interpreter (editable: the working tree's src). "
                 "rule_body_seconds are the 'elapsed' lines of the last full build's rule logs: time inside each job, "
                 "excluding interpreter start-up and imports. pdf: the pdf rule (latexmk) alone, after the last full build.",
    }


# --------------------------------------------------------------------------- command line


def _print_engine(r: dict) -> None:
    t, q, d = r["timings"], r["ratios"], r["max_relative_difference"]
    print(f"engine: {r['case']['system']} at {r['case']['speed']:g} m/s, t_p = {r['case']['preview_time']:g} s, "
          f"{r['case']['states']} states, {len(r['case']['outputs'])} outputs, {r['case']['n_freq']} frequencies")
    print(f"  {'route':26s} {'median':>10s} {'vs eig':>8s}")
    for name in ("engine_eig", "engine_auto", "engine_solve", "naive_solve_expm_loop", "python_control"):
        print(f"  {name:26s} {t[name]['median_s'] * 1e3:8.2f} ms {t[name]['median_s'] / t['engine_eig']['median_s']:7.1f}x")
    print(f"  loop/eig {q['loop_over_eig']:.0f}x (target 50x), python-control/eig {q['control_over_eig']:.1f}x (target 5x)")
    print("  max relative difference: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()) + f" (tolerance {r['tolerance']:g})")


def _print_sweeps(r: dict) -> None:
    print(f"sweeps: {r['case']['evaluations']} evaluations at {r['case']['n_freq']} frequencies")
    for name, s in r["timings"].items():
        print(f"  {name:26s} {s['median_s']:8.3f} s")


def _print_pipeline(r: dict) -> None:
    print("pipeline" + (" (PDF excluded)" if r["pdf_excluded"] else "") + ":")
    for key, target in (("full_rebuild", "full_rebuild_s"), ("noop", "noop_s"), ("one_figure", "one_figure_s")):
        ok = "ok" if r["meets_targets"][target] else "MISSED"
        print(f"  {key:26s} {r[key]['median_s']:8.2f} s   target < {r['targets'][target]:g} s  {ok}")
    if r["pdf"]:
        print(f"  {'pdf (on its own)':26s} {r['pdf']['seconds']:8.2f} s")
    slow = sorted(r["rule_body_seconds"].items(), key=lambda kv: -kv[1])[:5]
    print("  slowest rule bodies: " + ", ".join(f"{k} {v:.2f} s" for k, v in slow))


def default_root() -> Path:
    cwd = Path.cwd()
    return cwd if (cwd / "Snakefile").is_file() else Path(__file__).resolve().parents[2]


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(prog="python -m halfcar.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", nargs="+", choices=("engine", "sweeps", "pipeline"), default=["engine", "sweeps", "pipeline"])
    parser.add_argument("--root", type=Path, default=None, help="project folder (default: the current one if it has a Snakefile)")
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: ROOT/data/derived/benchmarks)")
    parser.add_argument("--repeats", type=int, default=15, help="repeats of the fast engine routes (default 15)")
    parser.add_argument("--slow-repeats", type=int, default=7, help="repeats of the solve path, the loop and python-control")
    parser.add_argument("--sweep-repeats", type=int, default=5)
    parser.add_argument("--pipeline-repeats", type=int, default=3)
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--blas-threads", default="1", help="BLAS threads for every measurement, or 'inherit' (default 1)")
    parser.add_argument("--keep-scratch", action="store_true", help="keep the scratch copy of the pipeline part")
    args = parser.parse_args(argv)

    if args.blas_threads != "inherit" and any(os.environ.get(k) != args.blas_threads for k in BLAS_VARIABLES):
        # The thread pool is sized when the BLAS library loads: start again with the variables set.
        env = {**os.environ, **{k: args.blas_threads for k in BLAS_VARIABLES}}
        sys.stdout.flush()
        os.execve(sys.executable, [sys.executable, "-m", "halfcar.bench", *argv], env)

    root = (args.root or default_root()).resolve()
    out = args.out or root / "data/derived/benchmarks"
    for part in args.only:
        env = environment()
        if part == "engine":
            record = bench_engine(root, args.repeats, args.slow_repeats)
            show = _print_engine
        elif part == "sweeps":
            record = bench_sweeps(root, args.sweep_repeats)
            show = _print_sweeps
        else:
            record = bench_pipeline(root, args.pipeline_repeats, args.cores, args.keep_scratch)
            show = _print_pipeline
        record = _finish({"environment": env, **record})
        write_json(out / f"{part}.json", record)
        show(record)
        print(f"  -> {out / f'{part}.json'}")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
