"""Scratch copies of the project for pipeline tests, `make repro` and the benchmarks."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# What a pipeline run needs: the workflow, the data, the templates, the code the rules list as inputs.
PROJECT_ENTRIES = ("Snakefile", "workflow", "data/paper", "data/standards", "data/studies", "report/templates", "report/benchmarks",
                   "report/snapshots",
                   "figures/.gitkeep", "pyproject.toml", "src")
OUTPUTS = ("data/derived", ".snakemake", "report/tables", "report/report.md", "report/report.tex", "report/report.pdf",
           "report/provenance.json", "report/build", "report/runs", "report/studies")
ENV = {"SOURCE_DATE_EPOCH": "1700000000", "PYTHONHASHSEED": "0", "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1",
       "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def copy_project(dest: Path, root: Path = ROOT) -> Path:
    """Copy what the pipeline needs (not its outputs) from ``root`` into ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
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


def snakemake(cwd: Path, *args: str, timeout: float = 900, check: bool = True, env: dict | None = None,
              python: str = sys.executable) -> subprocess.CompletedProcess:
    """Run ``python -m snakemake`` in ``cwd``, as a user types it (no profile unless ``args`` name one)."""
    full_env = {**os.environ, **ENV, **(env or {})}
    proc = subprocess.run([python, "-m", "snakemake", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, env=full_env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-6000:]}")
    return proc


def dry_run(cwd: Path, *args: str, **kwargs) -> tuple[set[str], str]:
    """The rules a dry run schedules (read from its job-stats table), and its text. Every rule has a `message:`,
    which Snakemake prints instead of the job's input and output lists: ``Job 3: figures fig6_rsd_vs_speed, fig_exact_preview_speed``."""
    proc = snakemake(cwd, "-n", "--quiet=host", *args, **kwargs)
    text = proc.stdout + proc.stderr
    stats = re.search(r"^job\s+count\n-+\s+-+\n(.*?)^total\s", text, flags=re.M | re.S)
    return (set(re.findall(r"^(\w+)\s+\d+$", stats.group(1), flags=re.M)) if stats else set()), text
