"""The pipeline end to end, in scratch copies of the project."""

import hashlib
import re
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

import independent as ind
from conftest import copy_project, snakemake

pytestmark = pytest.mark.workflow

EXPECTED = [
    "report/tables/table4_passive_modes.csv", "report/tables/table5_passive_rms.csv", "report/tables/rms_v20.csv",
    "report/tables/claims.csv", "report/tables/ambiguities.csv", "report/tables/bump_peaks.csv", "report/report.md",
    "report/report.tex",
] + [f"figures/{n}.{e}" for n in ("fig_passive_psd", "fig4_psd_passive_active", "fig5_rms_improvements", "fig6_rsd_vs_speed",
                                   "fig7_psd_preview", "fig8_improvement_vs_preview_time", "fig9_bump_response") for e in ("png", "pdf")]


def outputs(root: Path) -> dict:
    files = sorted(root.glob("report/tables/*")) + sorted(root.glob("figures/*.p*")) + \
        [root / "report/report.md", root / "report/report.tex"] + sorted(root.glob("report/report.pdf"))
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest() for p in files}


def test_full_build_produces_every_output(built_project, vehicle, road, omega):
    for rel in EXPECTED:
        assert (built_project / rel).stat().st_size > 0, rel
    t4 = pd.read_csv(built_project / "report/tables/table4_passive_modes.csv")
    assert list(t4.columns) == ["mode", "wn_rad_s", "zeta", "real", "imag"]
    t5 = pd.read_csv(built_project / "report/tables/table5_passive_rms.csv")
    assert list(t5.columns) == ["criterion", "unit", "rms"] and list(t5.criterion) == ["FTD", "RTD", "FSD", "RSD", "HPA"]
    rms = pd.read_csv(built_project / "report/tables/rms_v20.csv")
    assert set(rms["mode"]) == {"paper", "exact"} and len(rms) == 18
    claims = pd.read_csv(built_project / "report/tables/claims.csv")
    assert len(claims) >= 15 and set(claims.verdict) <= {"reproduced", "partly", "not reproduced"}
    report = (built_project / "report/report.md").read_text()
    for number in (f"{t5.rms[4]:.5f}", f"{len(claims)} checks"):
        assert number in report


def test_second_clean_build_is_byte_identical(built_project, tmp_path):
    other = copy_project(tmp_path / "again")
    snakemake(other, "-c2", "--quiet")
    a, b = outputs(built_project), outputs(other)
    assert a.keys() == b.keys()
    differing = [k for k in a if a[k] != b[k]]
    assert not differing, differing


def test_no_op_rerun_does_nothing(built_project):
    proc = snakemake(built_project, "-c2", "-n")
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_one_figure_needs_only_its_inputs(tmp_path):
    root = copy_project(tmp_path / "fig6")
    proc = snakemake(root, "figures/fig6_rsd_vs_speed.png", "-c2", "-n")
    jobs = set(re.findall(r"^(?:local)?rule (\w+):", proc.stdout + proc.stderr, re.M))
    assert jobs == {"speed_sweep", "fig6_rsd_vs_speed"}, jobs


def test_another_vehicle_agrees_with_an_independent_implementation(tmp_path, vehicle, road):
    """--config vehicle=... swaps the car; modes and RMS match tests/independent.py to 0.1 %."""
    root = copy_project(tmp_path / "other")
    car = vehicle.replace(m=700.0, I=820.0, m1=35.0, m2=48.0, a=1.2, b=1.35, k1=24000.0, c1=520.0, d=0.25)
    path = root / "my_car.yaml"
    path.write_text(yaml.safe_dump(asdict(car)))
    snakemake(root, "-c2", "--quiet", "--config", f"vehicle={path.name}", "--",
              "report/tables/table4_passive_modes.csv", "report/tables/table5_passive_rms.csv")
    t4 = pd.read_csv(root / "report/tables/table4_passive_modes.csv")
    ours = sorted(zip(t4.wn_rad_s, t4.zeta))
    for (wn, z), (wn_i, z_i) in zip(ours, ind.passive_modes(asdict(car))):
        assert wn == pytest.approx(wn_i, rel=1e-3) and z == pytest.approx(z_i, rel=1e-3)
    A, _, D, rows = ind.augmented(asdict(car), road.alpha, 20.0)
    theirs = ind.rms_exact_delay(A, D, rows, road.alpha, road.sigma2, 20.0, car.wheelbase, np.geomspace(0.1, 30, 8000))
    t5 = pd.read_csv(root / "report/tables/table5_passive_rms.csv").set_index("criterion")
    for c, value in theirs.items():
        assert t5.loc[c, "rms"] == pytest.approx(value, rel=1e-3), c
    # and the swap really happened: the heave mode moved away from the paper's car
    paper_t4 = pd.read_csv(Path(__file__).parent / "test_golden/table4_passive_modes.csv").set_index("mode")
    heave = t4.set_index("mode").loc["body_heave", "wn_rad_s"]
    assert abs(heave / paper_t4.loc["body_heave", "wn_rad_s"] - 1) > 0.01


def test_snakemake_html_report(built_project):
    snakemake(built_project, "--report", "report/snakemake-report.html")
    html = (built_project / "report/snakemake-report.html").read_text(errors="ignore")
    assert "fig6_rsd_vs_speed" in html
