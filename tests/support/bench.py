"""Benchmarks: the frequency engine, the sweeps, the pipeline and the study throughput (``make bench``).

Not part of the tests. Each part is written to ``data/derived/benchmarks/<part>.json``
(nothing tracked is touched: ``make bench-snapshot`` copies them into
``report/benchmarks/`` for the report) and summarised on stdout with each goal
beside its measurement.

``engine``
    :meth:`halfcar.analysis.engine.ClosedLoop.response` (eig, auto and solve routes) for
    the 24-state SA+IC+Cr+LA at 20 m/s, t_p = 0.2 s, five outputs, 4000
    frequencies, against eq 83 evaluated per frequency and against
    python-control; all must agree to 1e-10.
``sweeps``
    The speed and preview sweeps of the pipeline's systems in one process.
``pipeline``
    Snakemake in a scratch copy, as `make` runs it (plain ``snakemake -c2``): a full
    rebuild without the PDF, a no-op, and one figure after a plotting-only change;
    and the ratio of the rebuild's wall time to the same jobs' scripts run one after
    another in one process (imports paid once: what Snakemake, the job starts and
    the two cores add or save).
``study``
    Car evaluations per second of the first 200 cars of the 1,000-car study under
    Snakemake on 2 cores, at several chunk sizes, as a ratio to the same
    evaluations in one process (the in-process limit, two processes side by side
    for 2 cores), and the projected time of the 1,000-car study.

Timings are medians; routes of a part take turns so that a drift of the machine
load hits all alike. BLAS runs on one thread (``--blas-threads inherit`` keeps
the environment's).
"""

from __future__ import annotations

import argparse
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
import yaml

TESTS = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(TESTS))  # run as a script (make bench): the tests' support package
from support.engine_reference import control_response, max_relative_difference, naive_response  # noqa: E402
from support.project import ENV, clean_outputs, copy_project  # noqa: E402

from halfcar.model.case import Case, frequency_grid  # noqa: E402
from halfcar.analysis.engine import ClosedLoop  # noqa: E402
from halfcar.analysis.evaluation import preview_sweep, speed_sweep  # noqa: E402
from halfcar.glue.io import write_json  # noqa: E402
from halfcar.glue.provenance import git_state  # noqa: E402
from halfcar.analysis.psd import system_loop  # noqa: E402
from halfcar.model.readings import Readings  # noqa: E402
from halfcar.control.synthesis import design  # noqa: E402
from halfcar.model.systems import load_systems  # noqa: E402

TOLERANCE = 1e-10
NOMINAL = {"system": "sa_ic_cr_la", "speed": 20.0, "preview_time": 0.2, "band_hz": (0.1, 30.0), "n_freq": 4000}
FIGURE = "figures/fig6_rsd_vs_speed.png"
PLOTTING_CODE = "src/halfcar/presentation/figures.py"
# Goals (what the project promises), printed beside the measurements.
GOALS = {"full_rebuild_s": 12.0, "noop_s": 1.0, "one_figure_s": 2.0, "study_1000_cars_s": 600.0, "snakemake_overhead": 0.25,
         "loop_over_eig": 50.0, "control_over_eig": 5.0, "monte_carlo_body_s": 3.0}
BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def paper_case(root: Path, n_freq: int = NOMINAL["n_freq"]) -> Case:
    return Case.from_files(root / "data/paper/vehicle.yaml", root / "data/paper/road.yaml", root / "data/paper/weights.yaml",
                           Readings(), NOMINAL["band_hz"], n_freq)


def nominal_loop(root: Path):
    """The closed loop of the nominal case wired to its truth model (paper data under ``root``)."""
    case = paper_case(root)
    d = design(NOMINAL["system"], case.at(NOMINAL["speed"]))
    return system_loop(case.at(NOMINAL["speed"]), d, NOMINAL["preview_time"])


# --------------------------------------------------------------------------- timing helpers


def round_robin(functions: dict[str, Callable[[], object]], repeats: dict[str, int], warmup: int = 1) -> dict[str, list[float]]:
    """Wall times (s) of each function, the functions taking turns in rotating order."""
    for fn in functions.values():
        for _ in range(warmup):
            fn()
    times: dict[str, list[float]] = {name: [] for name in functions}
    names = list(functions)
    for turn in range(max(repeats.values())):
        for name in names[turn % len(names):] + names[:turn % len(names)]:
            if turn < repeats[name]:
                t0 = time.perf_counter()
                functions[name]()
                times[name].append(time.perf_counter() - t0)
    return times


def summary(times: list[float]) -> dict:
    return {"median_s": float(np.median(times)), "min_s": float(np.min(times)), "max_s": float(np.max(times)),
            "repeats": len(times), "times_s": [float(t) for t in times]}


def environment() -> dict:
    """The machine, the versions and the commit measured (``git``: its sha and whether tracked files differed)."""
    import scipy
    from importlib import metadata

    return {"python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
            "snakemake": metadata.version("snakemake"), "git": git_state(TESTS.parent),
            "machine": platform.machine(), "cpu_count": os.cpu_count(),
            "blas_threads": {k: os.environ.get(k) for k in BLAS_VARIABLES}, "load_average_start": list(os.getloadavg())}


def goal(name: str, value: float, smaller_is_better: bool = True) -> dict:
    target = GOALS[name]
    return {"goal": target, "measured": value, "met": bool(value <= target if smaller_is_better else value >= target)}


# --------------------------------------------------------------------------- parts


def bench_engine(root: Path, repeats: int = 15, slow_repeats: int = 5) -> dict:
    loop = nominal_loop(root)
    omega = frequency_grid(NOMINAL["band_hz"], NOMINAL["n_freq"])

    def fresh():  # a new instance: no eigendecomposition cached from an earlier call
        return ClosedLoop(loop.A, loop.D, loop.C, loop.outputs, loop.K, loop.G, loop.H, loop.Cr, loop.windows)

    routes = {"engine_eig": lambda: fresh().response(omega, "eig"), "engine_auto": lambda: fresh().response(omega, "auto"),
              "engine_solve": lambda: fresh().response(omega, "solve"), "per_frequency_loop": lambda: naive_response(fresh(), omega),
              "python_control": lambda: control_response(fresh(), omega)}
    results = {name: fn() for name, fn in routes.items()}
    ref = results["per_frequency_loop"]
    differences = {f"{name}_vs_loop": max_relative_difference(Y, ref) for name, Y in results.items() if name != "per_frequency_loop"}
    counts = {name: repeats if name in ("engine_eig", "engine_auto") else slow_repeats for name in routes}
    timings = {name: summary(t) for name, t in round_robin(routes, counts, warmup=0).items()}
    eig = timings["engine_eig"]["median_s"]
    ratios = {"loop_over_eig": timings["per_frequency_loop"]["median_s"] / eig,
              "control_over_eig": timings["python_control"]["median_s"] / eig,
              "solve_over_eig": timings["engine_solve"]["median_s"] / eig}
    return {
        "summary": f"eig {eig * 1e3:.1f} ms; per-frequency loop {ratios['loop_over_eig']:.0f}x slower, python-control "
                   f"{ratios['control_over_eig']:.0f}x, solve route {ratios['solve_over_eig']:.1f}x; all agree to "
                   f"{max(differences.values()):.1e}",
        "case": {**NOMINAL, "band_hz": list(NOMINAL["band_hz"]), "states": int(loop.A.shape[0])},
        "timings": timings, "ratios": ratios, "max_relative_difference": differences,
        "agree": all(v <= TOLERANCE for v in differences.values()),
        "goals": {k: goal(k, ratios[k], smaller_is_better=False) for k in ("loop_over_eig", "control_over_eig")},
    }


def bench_sweeps(root: Path, repeats: int = 3) -> dict:
    cfg = yaml.safe_load((root / "workflow/config.yaml").read_text())
    case = paper_case(root, cfg["n_freq"])
    systems = load_systems(root / "src/halfcar/model/systems.yaml")
    jobs = {f"speed_{sid}": (lambda sid=sid: speed_sweep(systems[sid], case, cfg["speeds"], cfg["preview_time"]))
            for sid in ("passive", "sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr")}
    jobs["preview_sa_ic_cr_la"] = lambda: preview_sweep(systems["sa_ic_cr_la"], case.at(cfg["speed"]), cfg["preview_times"])
    timings = {name: summary(t) for name, t in round_robin(jobs, {k: repeats for k in jobs}).items()}
    total = sum(t["median_s"] for t in timings.values())
    evaluations = 5 * len(cfg["speeds"]) + len(cfg["preview_times"])
    return {"summary": f"{evaluations} evaluations (three modes each) at {cfg['n_freq']} frequencies in {total:.2f} s",
            "timings": timings, "total_s": total, "evaluations": evaluations}


def snakemake(project: Path, *args: str, python: str = sys.executable) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    proc = subprocess.run([python, "-m", "snakemake", *args], cwd=project,
                          env={**os.environ, **ENV}, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake {' '.join(args)} failed in {project}:\n{proc.stdout[-3000:]}\n{proc.stderr[-4000:]}")
    return elapsed, proc


def steps(proc: subprocess.CompletedProcess) -> int:
    found = re.findall(r"(\d+) of (\d+) steps", proc.stdout + proc.stderr)
    return int(found[-1][1]) if found else 0


def rule_bodies(project: Path) -> dict:
    out = {}
    for log in sorted((project / "data/derived/logs").glob("*.log")):
        found = re.findall(r"elapsed ([0-9.]+) s", log.read_text(errors="replace"))
        if found:
            out[log.stem] = float(found[-1])
    return out


# Runs the job scripts Snakemake wrote (--skip-script-cleanup) in the order it started them, in this one process;
# prints the time.
IN_PROCESS = """
import os, runpy, sys, time
scripts = sorted(sys.argv[1:], key=os.path.getmtime)
start = time.perf_counter()
for script in scripts:
    runpy.run_path(script, run_name="__main__")
print(time.perf_counter() - start)
"""


def in_process_seconds(project: Path) -> tuple[float, int]:
    """The wall time of the last build's jobs run one after another in one process (its imports paid once: the job
    scripts Snakemake kept), and their number."""
    scripts = sorted(str(p) for p in (project / ".snakemake/scripts").glob("*.py"))
    proc = subprocess.run([sys.executable, "-c", IN_PROCESS, *scripts], cwd=project, capture_output=True, text=True,
                          env={**os.environ, **ENV, "PYTHONPATH": str(project / "src")})
    if proc.returncode != 0:
        raise RuntimeError(f"the jobs in one process failed:\n{proc.stderr[-4000:]}")
    return float(proc.stdout.split()[-1]), len(scripts)


def bench_pipeline(root: Path, repeats: int = 3, cores: int = 2) -> dict:
    scratch = Path(tempfile.mkdtemp(prefix="halfcar-bench-"))
    project = copy_project(scratch / "project", root)
    core = f"-c{cores}"
    try:
        full, noop, figure, jobs, one_process = [], [], [], [], []
        for turn in range(repeats):
            clean_outputs(project)
            shutil.rmtree(project / ".snakemake/scripts", ignore_errors=True)
            t, proc = snakemake(project, core, "--forceall", "--omit-from", "pdf", "--skip-script-cleanup")
            full.append(t)
            jobs.append(steps(proc))
            bodies = rule_bodies(project)
            t, ran = in_process_seconds(project)
            if ran != jobs[-1]:
                raise RuntimeError(f"{ran} jobs in one process for {jobs[-1]} jobs")
            one_process.append(t)
            t, proc = snakemake(project, core, "--omit-from", "pdf")
            if steps(proc):
                raise RuntimeError(f"the rerun after a full build was not a no-op:\n{proc.stdout[-3000:]}")
            noop.append(t)
            with open(project / PLOTTING_CODE, "a") as fh:
                fh.write(f"# bench: a plotting-only change {turn}\n")
            t, proc = snakemake(project, core, FIGURE)
            figure.append(t)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    full_s, noop_s, fig_s, one_s = (float(np.median(x)) for x in (full, noop, figure, one_process))
    ratio = float(np.median(np.array(full) / np.array(one_process)))  # pair by pair: a drift of the load cancels
    return {
        "summary": f"full rebuild without the PDF {full_s:.1f} s ({int(np.median(jobs))} jobs; the same jobs in one process "
                   f"{one_s:.1f} s, ratio {ratio:.2f}), no-op {noop_s:.2f} s, one figure after a plotting-only change "
                   f"{fig_s:.2f} s (snakemake {core})",
        "full_rebuild": {**summary(full), "jobs": jobs}, "noop": summary(noop), "one_figure": summary(figure),
        "one_process": summary(one_process), "rebuild_over_one_process": ratio,
        "rule_body_seconds": bodies, "rule_body_total_s": float(sum(bodies.values())),
        "goals": {"full_rebuild_s": goal("full_rebuild_s", full_s), "noop_s": goal("noop_s", noop_s),
                  "one_figure_s": goal("one_figure_s", fig_s),
                  "monte_carlo_body_s": goal("monte_carlo_body_s", bodies.get("monte_carlo", float("nan")))},
    }


BENCH_STUDY = "table1_pm10"  # the study whose throughput is measured, on its first BENCH_CARS cars (same seed)
BENCH_CARS = 200  # at the study's 50 cars a job: 4 jobs, two per core


def bench_study(root: Path, chunk_sizes=(10, 25, 50), cores: int = 2, cars: int = BENCH_CARS) -> dict:
    """Car evaluations per second for a study under Snakemake, against the same evaluations in-process.

    The population is the first ``cars`` cars of BENCH_STUDY (the same seed draws them first), written as
    the study ``bench`` of a scratch copy; its default chunk size is BENCH_STUDY's.
    """
    from multiprocessing import get_context

    study = yaml.safe_load((root / f"data/studies/{BENCH_STUDY}.yaml").read_text())
    study["population"]["n"] = cars
    default_size = study["chunk_size"]
    scratch = Path(tempfile.mkdtemp(prefix="halfcar-bench-study-"))
    rows = []
    try:
        spec = scratch / "bench.yaml"
        spec.write_text(yaml.safe_dump(study, sort_keys=False))
        # In-process limit: the same cars, split over `cores` processes, no Snakemake, no job start-ups.
        t0 = time.perf_counter()
        with get_context("spawn").Pool(cores, initializer=_bench_worker_init) as pool:
            pool.map(_evaluate_chunk, [(str(root), str(spec), k, cores) for k in range(cores)])
        in_process = time.perf_counter() - t0
        for size in sorted(set(chunk_sizes) | {default_size}):
            project = copy_project(scratch / f"chunk{size}", root)
            (project / "data/studies/bench.yaml").write_text(yaml.safe_dump({**study, "chunk_size": size}, sort_keys=False))
            snakemake(project, f"-c{cores}", "passive")  # the preflight and the tables the study does not need: not timed
            t, proc = snakemake(project, f"-c{cores}", "study_bench")
            rows.append({"chunk_size": size, "jobs": steps(proc), "seconds": t, "cars_per_s": cars / t,
                         "ratio_to_in_process": in_process / t, "overhead": 1.0 - in_process / t})
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    default = next(r for r in rows if r["chunk_size"] == default_size)
    projected = 1000 / default["cars_per_s"]
    return {
        "summary": f"{cars} cars of {BENCH_STUDY}: {cars / in_process:.2f} cars/s in-process on {cores} processes; under Snakemake "
                   f"at its chunk size {default_size} {default['cars_per_s']:.2f} cars/s (ratio {default['ratio_to_in_process']:.2f}, "
                   f"{100 * default['overhead']:.0f} % overhead); by chunk size "
                   + ", ".join(f"{r['chunk_size']}: {r['ratio_to_in_process']:.2f}" for r in rows)
                   + f"; 1,000 cars projected {projected / 60:.1f} min",
        "cars": cars, "study": BENCH_STUDY, "in_process_s": in_process, "in_process_cars_per_s": cars / in_process,
        "default_chunk_size": default_size, "by_chunk_size": rows,
        "goals": {"snakemake_overhead": goal("snakemake_overhead", default["overhead"]),
                  "study_1000_cars_s": goal("study_1000_cars_s", projected)},
    }


def _bench_worker_init():
    for k in BLAS_VARIABLES:
        os.environ[k] = "1"


def _evaluate_chunk(args):
    """Evaluate every ``cores``-th car of the study file ``spec`` in this process (the in-process limit)."""
    root, spec, k, cores = args
    root = Path(root)
    from halfcar.evidence.robustness import evaluate_cars
    from halfcar.evidence.wording import load_rules
    from halfcar.glue.studies import load_study
    from halfcar.model.params import load_bump
    from halfcar.model.population import vehicle_of
    from halfcar.model.case import RunSettings

    cfg = yaml.safe_load((root / "workflow/config.yaml").read_text())
    study = load_study(spec, {**cfg, **{k: root / cfg[k] for k in ("vehicle", "road", "weights", "ambiguities")}})
    base = paper_case(root, study["n_freq"])
    cars = [(name, base.replace(vehicle=vehicle_of(values))) for name, values in study["cars"][k::cores]]
    systems = load_systems(root / "src/halfcar/model/systems.yaml")
    settings = RunSettings.from_config(cfg)
    evaluate_cars(cars, load_bump(root / cfg["bump"]), settings, systems, yaml.safe_load((root / cfg["claims"]).read_text()),
                  load_rules(root / cfg["wording_rules"]))


# --------------------------------------------------------------------------- command line


def show(part: str, record: dict) -> None:
    print(f"{part}: {record['summary']}")
    for name, g in record.get("goals", {}).items():
        word = "met" if g["met"] else "MISSED"
        sign = "<=" if name not in ("loop_over_eig", "control_over_eig") else ">="
        print(f"  goal {name}: {sign} {g['goal']:g}, measured {g['measured']:.3g}: {word}")


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(prog="python tests/support/bench.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", nargs="+", choices=("engine", "sweeps", "pipeline", "study"),
                        default=["engine", "sweeps", "pipeline", "study"])
    parser.add_argument("--root", type=Path, default=TESTS.parent)
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: ROOT/data/derived/benchmarks)")
    parser.add_argument("--pipeline-repeats", type=int, default=3)
    parser.add_argument("--blas-threads", default="1")
    args = parser.parse_args(argv)
    if args.blas_threads != "inherit" and any(os.environ.get(k) != args.blas_threads for k in BLAS_VARIABLES):
        env = {**os.environ, **{k: args.blas_threads for k in BLAS_VARIABLES}}
        sys.stdout.flush()
        os.execve(sys.executable, [sys.executable, str(Path(__file__).resolve()), *argv], env)
    root = args.root.resolve()
    out = args.out or root / "data/derived/benchmarks"
    for part in args.only:
        env = environment()
        record = {"engine": lambda: bench_engine(root), "sweeps": lambda: bench_sweeps(root),
                  "pipeline": lambda: bench_pipeline(root, args.pipeline_repeats), "study": lambda: bench_study(root)}[part]()
        env["load_average_end"] = list(os.getloadavg())
        write_json(out / f"{part}.json", {"environment": env, **record})
        show(part, record)
        print(f"  -> {out / f'{part}.json'}")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
