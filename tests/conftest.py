"""Shared fixtures: the paper's data, a frequency grid, and a scratch copy of the project."""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before numpy loads: small matrices, no threading overhead
import subprocess
import sys
from pathlib import Path

import pytest

from halfcar.bench import copy_project as _copy_project
from halfcar.params import load_bump, load_road, load_vehicle, load_weights
from halfcar.frequency import frequency_grid

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "paper"


@pytest.fixture(scope="session")
def vehicle():
    return load_vehicle(DATA / "vehicle.yaml")


@pytest.fixture(scope="session")
def road():
    return load_road(DATA / "road.yaml")


@pytest.fixture(scope="session")
def bump():
    return load_bump(DATA / "bump.yaml")


@pytest.fixture(scope="session")
def weights():
    return load_weights(DATA / "weights.yaml")


@pytest.fixture(scope="session")
def omega():
    return frequency_grid((0.1, 30.0), 4000)


def copy_project(dest: Path) -> Path:
    """Copy what the pipeline needs (not the generated outputs) into ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
    return _copy_project(ROOT, dest)


def snakemake(cwd: Path, *args: str, timeout: float = 600, check: bool = True, env: dict | None = None) -> subprocess.CompletedProcess:
    """Run ``python -m snakemake`` in ``cwd`` with the test interpreter."""
    full_env = {**os.environ, "SOURCE_DATE_EPOCH": "1700000000", "PYTHONHASHSEED": "0", "MPLBACKEND": "Agg", **(env or {})}
    proc = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, env=full_env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-6000:]}")
    return proc


@pytest.fixture(scope="session")
def built_project(tmp_path_factory) -> Path:
    """One full pipeline run in a scratch copy, shared by the workflow tests."""
    dest = copy_project(tmp_path_factory.mktemp("built") / "project")
    snakemake(dest, "-c2", "--quiet")
    return dest
