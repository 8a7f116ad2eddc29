"""Shared fixtures: the paper's data as a study case, and a scratch copy of the project."""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before numpy loads: small matrices, no threading overhead
from pathlib import Path

import pytest

from halfcar.model.case import Case, frequency_grid
from halfcar.model.params import load_bump, load_road, load_vehicle, load_weights
from halfcar.model.systems import load_systems
from support.project import ROOT, copy_project, snakemake  # noqa: F401  (re-exported for the tests)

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


@pytest.fixture(scope="session")
def case(vehicle, road, weights, omega):
    return Case(vehicle, road, weights, omega=omega)


@pytest.fixture(scope="session")
def systems():
    return load_systems()


@pytest.fixture(scope="session")
def built_project(tmp_path_factory) -> Path:
    """One full pipeline run in a scratch copy, shared by the workflow tests."""
    dest = copy_project(tmp_path_factory.mktemp("built") / "project")
    snakemake(dest, "-c2", "--quiet", "all")
    return dest


SHARED_BUILD = "shared_build"


def pytest_collection_modifyitems(items):
    """Mark the tests that read the session's build (``built_project``): ``make test`` runs them in one pytest
    process and the rest in another, side by side (tests/support/run_tests.py), so the build is made once."""
    for item in items:
        if "built_project" in getattr(item, "fixturenames", ()):
            item.add_marker(SHARED_BUILD)
