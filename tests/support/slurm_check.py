"""`make test-slurm`: the smoke study and one figure through SLURM, byte-identical to a local run.

Stands up the single-node cluster (.ci/slurm-cluster up, root and apt needed),
runs the same targets twice in two scratch copies of the project: once locally
with the project's own environment, once with the shipped SLURM profile
(workflow/profiles/slurm, unchanged) from the environment that has the executor
plugin. Then it checks that

* every job of the SLURM run went through sbatch (the plugin reports each SLURM job id),
* the outputs of both runs are the same files with the same bytes,
* the project's own environment does not have the plugin (so local runs never
  wait for its `scontrol show config` probe), and a local dry run with the
  cluster down stays fast.

The cluster is stopped again unless it was already running before.
Exit code 0 when everything holds; the failures are listed otherwise.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script (make test-slurm): the tests' support package
from support.project import ROOT, copy_project, dry_run, snakemake  # noqa: E402

CLUSTER = ROOT / ".ci" / "slurm-cluster"
TARGETS = ("study_smoke", "figures/fig6_rsd_vs_speed.png")
# What the targets produce and both runs must agree on, byte for byte.
COMPARED = ("report/studies/smoke/*", "figures/fig6_rsd_vs_speed.*", "data/derived/**/*.csv")
LOCAL_DRY_RUN_LIMIT_S = 5.0  # the plugin's probe alone waits about 9 s with no controller


def cluster(command: str) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", str(CLUSTER), command], capture_output=True, text=True)


def outputs(project: Path) -> dict[str, bytes]:
    files = {}
    for pattern in COMPARED:
        for path in project.glob(pattern):
            rel = str(path.relative_to(project))
            if path.is_file() and "logs" not in path.parts:
                files[rel] = path.read_bytes()
    return files


def compare(local: dict[str, bytes], slurm: dict[str, bytes]) -> list[str]:
    """Every file of the SLURM run equals the local one. The local run may hold more intermediates: its
    grouped sweep job computes every system, where the SLURM profile's per-system jobs compute only those needed."""
    problems = []
    if not set(slurm) <= set(local):
        problems.append(f"files only in the SLURM run: {sorted(set(slurm) - set(local))}")
    for target in ("report/studies/smoke/claims_robustness.csv", "figures/fig6_rsd_vs_speed.png"):
        if target not in slurm:
            problems.append(f"the SLURM run did not make {target}")
    for rel in sorted(set(local) & set(slurm)):
        if local[rel] != slurm[rel]:
            problems.append(f"{rel} differs between the local and the SLURM run")
    return problems


def submitted_jobs(run_output: str) -> set[str]:
    """Rules whose jobs the plugin submitted: it reports each with its SLURM job id and its log,
    .snakemake/slurm_logs/rule_<name>/... (the logs of jobs that succeed are deleted afterwards)."""
    return set(re.findall(r"submitted with SLURM jobid \d+ \(log: \S*/slurm_logs/rule_(\w+)/", run_output))


def plugin_importable(python: str) -> bool:
    probe = "import importlib.util, sys; sys.exit(0 if importlib.util.find_spec('snakemake_executor_plugin_slurm') else 1)"
    return subprocess.run([python, "-c", probe]).returncode == 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--slurm-python", required=True, help="a Python with snakemake and the SLURM executor plugin")
    parser.add_argument("--local-python", default=sys.executable, help="the project's own environment")
    parser.add_argument("--keep", action="store_true", help="keep the scratch projects and the cluster")
    args = parser.parse_args()
    # Absolute, not resolved: a venv's python is a symlink, and the venv is what matters.
    args.slurm_python, args.local_python = (str(Path(p).absolute()) for p in (args.slurm_python, args.local_python))

    problems: list[str] = []
    if plugin_importable(args.local_python):
        problems.append(f"{args.local_python} has snakemake-executor-plugin-slurm: every local start would probe scontrol")
    if not plugin_importable(args.slurm_python):
        print(f"slurm_check: {args.slurm_python} lacks snakemake-executor-plugin-slurm", file=sys.stderr)
        return 2

    was_up = cluster("status").returncode == 0
    started = time.monotonic()
    up = cluster("up")
    if up.returncode != 0:
        print(f"slurm_check: the cluster did not start:\n{up.stdout}{up.stderr}", file=sys.stderr)
        return 2
    print(f"slurm_check: cluster up in {time.monotonic() - started:.0f} s")

    scratch = Path(tempfile.mkdtemp(prefix="halfcar-slurm-"))
    try:
        local = copy_project(scratch / "local")
        on_slurm = copy_project(scratch / "slurm")

        started = time.monotonic()
        snakemake(local, "-c2", *TARGETS, python=args.local_python)
        local_s = time.monotonic() - started
        print(f"slurm_check: local run {local_s:.0f} s")

        started = time.monotonic()
        expected, _ = dry_run(on_slurm, "--workflow-profile", "workflow/profiles/slurm", *TARGETS, python=args.slurm_python)
        run = snakemake(on_slurm, "--workflow-profile", "workflow/profiles/slurm", *TARGETS, python=args.slurm_python,
                        timeout=600)
        slurm_s = time.monotonic() - started
        print(f"slurm_check: SLURM run {slurm_s:.0f} s")

        submitted = submitted_jobs(run.stdout + run.stderr)
        if not submitted or submitted != expected:
            problems.append(f"rules submitted to SLURM {sorted(submitted)}, expected {sorted(expected)}:\n"
                            f"{run.stdout[-1500:]}{run.stderr[-1500:]}")
        ours, theirs = outputs(local), outputs(on_slurm)
        problems += compare(ours, theirs)
        print(f"slurm_check: compared {len(set(ours) & set(theirs))} files; {len(submitted)} rules ran as SLURM jobs")
    finally:
        if not args.keep:
            shutil.rmtree(scratch, ignore_errors=True)
        if not was_up and not args.keep:
            down = cluster("down")
            if down.returncode != 0:
                problems.append(f"the cluster did not stop:\n{down.stdout}{down.stderr}")

    # With the controller down and the SLURM client tools installed, a local dry run must not wait for it.
    if not was_up and not args.keep:
        started = time.monotonic()
        snakemake(ROOT, "-n", "--quiet", python=args.local_python)
        dry_s = time.monotonic() - started
        print(f"slurm_check: local dry run with the cluster down {dry_s:.1f} s")
        if dry_s > LOCAL_DRY_RUN_LIMIT_S:
            problems.append(f"a local dry run took {dry_s:.1f} s with the cluster down (limit {LOCAL_DRY_RUN_LIMIT_S} s)")

    for problem in problems:
        print(f"slurm_check: FAIL {problem}", file=sys.stderr)
    print("slurm_check: " + ("failed" if problems else "ok: SLURM outputs byte-identical to the local run"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
