"""Bad input and numerical failure: one clear message, nothing written.

Every input case is one row of a table: what is broken, and the key and value
the message must name. Library-level cases go through
:func:`halfcar.config.check_run_settings` (the pipeline's start-up check) or
the public API; a handful of pipeline cases run Snakemake on a scratch copy
with the bad file or setting and check that no table, figure or intermediate
appears. The numerical guards (Riccati failure, unstable closed loop,
ill-conditioned eigenbasis, unconverged PSD, RK4 step) are tested after them.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from halfcar import io
from halfcar.config import check_run_settings
from halfcar.evaluation import road_mode
from halfcar.params import InputError, Road, Vehicle, Weights, check_speed
from halfcar.readings import Readings
from halfcar.simulate import StepError, bump_response, check_step
from halfcar.frequency import ClosedLoop, SpectrumError, frequency_grid, spectra
from halfcar.synthesis import SynthesisError, design, lqr
from halfcar.systems import SYSTEMS

from conftest import DATA, ROOT, copy_project, snakemake

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.json"
CONFIG = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())
FILE_KEYS = ("vehicle", "road", "bump", "weights", "reference", "claims")
MISSING = "<missing>"


def _text(kind: str) -> str:
    return (DATA / f"{kind}.yaml").read_text()


def replaced(kind: str, old: str, new: str) -> str:
    text = _text(kind)
    assert old in text, f"{old!r} not in {kind}.yaml"
    return text.replace(old, new, 1)


@dataclass
class Case:
    """A bad input: the data files and config overrides, and what the message must name."""

    id: str
    key: str
    value: Any
    files: dict = field(default_factory=dict)  # kind -> file text (written to the scratch folder)
    config: dict = field(default_factory=dict)  # config overrides
    drop: tuple = ()  # config keys removed
    allowed: str = ""  # a phrase the "what is allowed" part must contain
    source: str | None = None  # expected file name; default: the bad data file, else the config file


DATA_CASES = [
    Case("negative mass", "m", -505.1, {"vehicle": replaced("vehicle", "m: 505.1 ", "m: -505.1 ")}, allowed="> 0"),
    Case("zero pitch inertia", "I", 0.0, {"vehicle": replaced("vehicle", "I: 651.0", "I: 0.0")}, allowed="kg m^2"),
    Case("zero damper", "c2", 0.0, {"vehicle": replaced("vehicle", "c2: 582.0", "c2: 0.0")}, allowed="not stable"),
    Case("damping ratio above 1", "zeta_c", 1.5, {"vehicle": replaced("vehicle", "zeta_c: 0.7071067811865476", "zeta_c: 1.5")}, allowed="<= 1"),
    Case("damping ratio 0", "zeta_c", 0, {"vehicle": replaced("vehicle", "zeta_c: 0.7071067811865476", "zeta_c: 0")}, allowed="> 0"),
    Case("non-numeric stiffness", "k1", "stiff", {"vehicle": replaced("vehicle", "k1: 19960.0", "k1: stiff")}, allowed="a number"),
    Case("number with a unit", "k1", "19960 N/m", {"vehicle": replaced("vehicle", "k1: 19960.0", "k1: 19960 N/m")}, allowed="N/m"),
    Case("YAML 1.1 exponent read as text", "k1", "2e4", {"vehicle": replaced("vehicle", "k1: 19960.0", "k1: 2e4")}, allowed="1.0e-4"),
    Case("NaN", "m", math.nan, {"vehicle": replaced("vehicle", "m: 505.1 ", "m: .nan ")}, allowed="finite"),
    Case("infinity", "kt1", math.inf, {"vehicle": replaced("vehicle", "kt1: 155900.0", "kt1: .inf")}, allowed="finite"),
    Case("boolean for a number", "m", True, {"vehicle": replaced("vehicle", "m: 505.1 ", "m: true ")}, allowed="a number"),
    Case("missing key", "kt2", MISSING, {"vehicle": replaced("vehicle", "kt2: 155900.0", "")}, allowed="required"),
    Case("misspelt key", "kt_2", 155900.0, {"vehicle": replaced("vehicle", "kt2: 155900.0", "kt_2: 155900.0")}, allowed="unknown key"),
    Case("key written twice", "m", f"<written twice, line {len(_text('vehicle').splitlines()) + 1}>",
         {"vehicle": _text("vehicle") + "m: 600.0\n"}, allowed="only once"),
    Case("file is a list", "<file>", [1, 2], {"vehicle": "- 1\n- 2\n"}, allowed="mapping"),
    Case("file is empty", "<file>", "<empty>", {"vehicle": ""}, allowed="mapping"),
    Case("file is not YAML", "<file>", "unparsable", {"vehicle": "a: [1, 2\nb: 3\n"}, allowed="line 2"),
    Case("road constant zero", "alpha", 0.0, {"road": replaced("road", "alpha: 0.15", "alpha: 0.0")}, allowed="1/m"),
    Case("negative road variance", "sigma2", -9.0e-6, {"road": replaced("road", "sigma2: 9.0e-6", "sigma2: -9.0e-6")}, allowed="m^2"),
    Case("zero bump height", "h", 0.0, {"bump": replaced("bump", "h: 0.05", "h: 0.0")}, allowed="> 0"),
    Case("negative bump distance", "Lb1", -1.0, {"bump": replaced("bump", "Lb1: 3.0", "Lb1: -1.0")}, allowed=">= 0"),
    Case("rho4 zero", "slow_active.rho4", 0.0, {"weights": replaced("weights", "rho4: 1.0e+3", "rho4: 0.0")}, allowed="integral states"),
    Case("rhoR zero", "fully_active.rhoR", 0.0, {"weights": replaced("weights", "rhoR: 1.3e-4", "rhoR: 0.0")}, allowed="> 0"),
    Case("negative weight", "fully_active.rho2", -7.0e4, {"weights": replaced("weights", "rho2: 7.0e+4", "rho2: -7.0e+4")}, allowed=">= 0"),
    Case("unknown weight", "slow_active.rho5", 1.0, {"weights": replaced("weights", "  rho4: 1.0e+3", "  rho4: 1.0e+3\n  rho5: 1.0")}, allowed="unknown key"),
    Case("family missing", "slow_active", MISSING, {"weights": _text("weights").split("slow_active:")[0]}, allowed="required"),
    Case("weights with no Riccati solution", "slow_active",
         {"rho1": 0.0075, "rho2": 4150.0, "rho3": 75.0, "rho4": 1000.0, "rhoR": 1e-30},
         {"weights": replaced("weights", "rhoR: 1.0       # m^-2", "rhoR: 1.0e-30   # m^-2")}, allowed="no usable LQR design"),
    Case("negative reference value", "table5.rms.HPA.value", -0.02362,
         {"reference": replaced("reference", "HPA: {value: 0.02362, unit: g}", "HPA: {value: -0.02362, unit: g}")}, allowed="> 0"),
    Case("unknown claim kind", "claims[0].kind", "table_valeu",
         {"claims": replaced("claims", "kind: table_value", "kind: table_valeu")}, allowed="table_value"),
    Case("repeated claim id", "claims[1].id", "T4-heave-wn",
         {"claims": replaced("claims", "id: T4-heave-zeta", "id: T4-heave-wn")}, allowed="unique"),
]

CONFIG_CASES = [
    Case("zero speed", "speed", 0.0, config={"speed": 0.0}, allowed="> 0"),
    Case("speed list containing 0", "speeds[0]", 0.0, config={"speeds": [0.0, 10.0, 20.0]}, allowed="> 0"),
    Case("NaN in the speed list", "speeds[1]", math.nan, config={"speeds": [5.0, math.nan, 20.0]}, allowed="finite"),
    Case("speed not in the sweep", "speed", 21.0, config={"speed": 21.0}, allowed="sweep speeds"),
    Case("repeated speed", "speeds", [5.0, 5.0, 20.0], config={"speeds": [5.0, 5.0, 20.0]}, allowed="repeat"),
    Case("speeds not a list", "speeds", "5,10", config={"speeds": "5,10"}, allowed="list"),
    Case("negative preview time", "preview_time", -0.2, config={"preview_time": -0.2}, allowed=">= 0"),
    Case("preview list with a negative value", "preview_times[2]", -0.05, config={"preview_times": [0.0, 0.1, -0.05]}, allowed=">= 0"),
    Case("band edges reversed", "band_hz", [30.0, 0.1], config={"band_hz": [30.0, 0.1]}, allowed="f1 < f2"),
    Case("band edge zero", "band_hz[0]", 0.0, config={"band_hz": [0.0, 30.0]}, allowed="> 0"),
    Case("band with three edges", "band_hz", [0.1, 1.0, 30.0], config={"band_hz": [0.1, 1.0, 30.0]}, allowed="exactly 2"),
    Case("negative n_freq", "n_freq", -4000, config={"n_freq": -4000}, allowed=">= 16"),
    Case("zero n_freq", "n_freq", 0, config={"n_freq": 0}, allowed=">= 16"),
    Case("grid too coarse for the band", "n_freq", 100, config={"n_freq": 100}, allowed=">= 249"),
    Case("fractional n_freq", "n_freq", 4000.5, config={"n_freq": 4000.5}, allowed="whole number"),
    Case("non-numeric n_freq", "n_freq", "many", config={"n_freq": "many"}, allowed="whole number"),
    Case("bump run too short", "bump_duration", 0.1, config={"bump_duration": 0.1}, allowed="rear wheel"),
    Case("zero rho_R candidate", "rho_r_candidates[0]", 0.0, config={"rho_r_candidates": [0.0, 1.0]}, allowed="> 0"),
    Case("rho_R candidate with no design", "rho_r_candidates[0]", 1e-30, config={"rho_r_candidates": [1e-30, 1.0]}, allowed="no usable"),
    Case("unknown reading", "readings.foo", 1, config={"readings": {"foo": 1}}, allowed="unknown reading"),
    Case("bad reading value", "readings.driver_side", "left", config={"readings": {"driver_side": "left"}}, allowed="'rear'"),
    Case("bad Padé order", "readings.pade_order", 3, config={"readings": {"pade_order": 3}}, allowed="[1, 2]"),
    Case("readings not a mapping", "readings", [1], config={"readings": [1]}, allowed="mapping"),
    Case("misspelt config key", "sped", 20.0, config={"sped": 20.0}, allowed="unknown key"),
    Case("missing config key", "n_freq", MISSING, drop=("n_freq",), allowed="required"),
    Case("data file does not exist", "vehicle", "no_such_car.yaml", config={"vehicle": "no_such_car.yaml"}, allowed="existing file"),
]


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def assert_names(exc: InputError, source: str, key: str, value: Any, allowed: str = "") -> None:
    """One message ``<file>: <key> = <value>: <what is allowed>`` naming all three."""
    message = str(exc)
    assert Path(exc.source).name == Path(source).name or exc.source == source, message
    assert exc.key == key, message
    assert _same(exc.value, value), message
    assert message == f"{exc.source}: {key} = {exc.value!r}: {exc.allowed}"
    assert exc.allowed and allowed in exc.allowed, message
    assert "\n" not in message


def listing(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def _setup(case: Case, folder: Path) -> tuple[dict, str]:
    """Write the case's files into ``folder``; return the config and the expected source."""
    config = copy.deepcopy(CONFIG)
    for key in FILE_KEYS:
        config[key] = str(ROOT / config[key])
    source = None
    for kind, text in case.files.items():
        path = folder / f"bad_{kind}.yaml"
        path.write_text(text)
        config[kind] = str(path)
        source = str(path)
    config.update(copy.deepcopy(case.config))
    for key in case.drop:
        del config[key]
    config_file = folder / "config.yaml"
    config_file.write_text(yaml.safe_dump(config))  # the bad settings as a config file of their own
    return config, case.source or source or str(config_file)


@pytest.mark.parametrize("case", DATA_CASES + CONFIG_CASES, ids=lambda c: c.id)
def test_bad_input_is_refused_at_start_up(case, tmp_path):
    config, source = _setup(case, tmp_path)
    before = listing(tmp_path)
    with pytest.raises(InputError) as info:
        check_run_settings(config, SCHEMA, str(tmp_path / "config.yaml"))
    assert_names(info.value, source, case.key, case.value, case.allowed)
    assert listing(tmp_path) == before  # nothing written


def test_the_good_settings_pass(tmp_path):
    config, _ = _setup(Case("good", "", None), tmp_path)
    assert check_run_settings(config, SCHEMA, str(tmp_path / "config.yaml")) == Readings()


def test_numbers_given_as_text_on_the_command_line_are_numbers():
    """Snakemake reads list entries of --config as text; the start-up check turns them into numbers."""
    config = copy.deepcopy(CONFIG)
    config["speeds"] = [str(v) for v in CONFIG["speeds"]]
    config["readings"] = {"pade_order": "1"}
    readings = check_run_settings(config, SCHEMA, str(ROOT / "workflow" / "config.yaml"))
    assert config["speeds"] == CONFIG["speeds"] and readings.pade_order == 1


def _nominal():
    from halfcar.params import load_road, load_vehicle, load_weights

    return load_vehicle(DATA / "vehicle.yaml"), load_road(DATA / "road.yaml"), load_weights(DATA / "weights.yaml")


def _car(**changes):
    return lambda: Vehicle(**{**yaml.safe_load(_text("vehicle")), **changes})


def _design(system="sa_ic", speed=20.0, preview_time=0.0):
    car, road, weights = _nominal()
    return lambda: design(system, car, road, weights, speed, preview_time)


def _spectra(speed):
    car, road, _ = _nominal()
    return lambda: spectra(car, road, speed, frequency_grid((0.1, 30.0), 400), "exact")


def _bump(speed):
    car, road, _ = _nominal()
    from halfcar.params import load_bump

    return lambda: bump_response(car, road, load_bump(DATA / "bump.yaml"), speed, 3.0)


API_CASES = [
    ("Vehicle with a negative mass", _car(m=-1.0), "Vehicle(...)", "m", -1.0),
    ("Vehicle with an infinite length", _car(a=math.inf), "Vehicle(...)", "a", math.inf),
    ("Vehicle with a number as text", _car(k1="19960"), "Vehicle(...)", "k1", "19960"),
    ("Weights with rho4 = 0", lambda: Weights(1.0, 1.0, 1.0, 0.0, 1.0), "Weights(...)", "rho4", 0.0),
    ("Weights with rhoR < 0", lambda: Weights(1.0, 1.0, 1.0, 1.0, -1.0), "Weights(...)", "rhoR", -1.0),
    ("Road with text", lambda: Road("x", 1e-5), "Road(...)", "alpha", "x"),
    ("design at zero speed", _design(speed=0.0), "speed", "speed", 0.0),
    ("design with a negative preview time", _design(system="sa_ic_la", preview_time=-0.1), "preview_time", "preview_time", -0.1),
    ("spectra at a negative speed", _spectra(-5.0), "speed", "speed", -5.0),
    ("speed given as a boolean", lambda: check_speed(True), "speed", "speed", True),
    ("bump at zero speed", _bump(0.0), "speed", "speed", 0.0),
    ("reversed band", lambda: frequency_grid((30.0, 0.1), 100), "band_hz", "band_hz", [30.0, 0.1]),
    ("grid of no points", lambda: frequency_grid((0.1, 30.0), 0), "n_freq", "n_freq", 0),
    ("unknown reading value", lambda: Readings(driver_side="left"), "readings", "driver_side", "left"),
]


@pytest.mark.parametrize("call,source,key,value", [c[1:] for c in API_CASES], ids=[c[0] for c in API_CASES])
def test_bad_input_is_refused_by_the_library(call, source, key, value):
    with pytest.raises(InputError) as info:
        call()
    assert_names(info.value, source, key, value)


def test_numpy_numbers_are_numbers():
    values = {k: np.float64(v) for k, v in yaml.safe_load(_text("vehicle")).items()}
    values["m1"] = np.int64(28)
    assert Vehicle(**values).m1 == 28


# --- pipeline cases: Snakemake stops before any job, nothing is written ---------------------------

OUTPUT_DIRS = ("data/derived", "report/tables", "figures")


def outputs(project: Path) -> list[str]:
    found = []
    for d in OUTPUT_DIRS:
        found += [str(p.relative_to(project)) for p in (project / d).rglob("*") if p.is_file() and p.name != ".gitkeep"]
    return found


@pytest.fixture(scope="module")
def scratch(tmp_path_factory) -> Path:
    project = copy_project(tmp_path_factory.mktemp("bad_inputs") / "project")
    (project / "bad_vehicle.yaml").write_text(replaced("vehicle", "m: 505.1 ", "m: -505.1 "))
    (project / "bad_weights.yaml").write_text(replaced("weights", "rho4: 1.0e+3", "rho4: 0.0"))
    return project


PIPELINE_CASES = [
    ("vehicle=bad_vehicle.yaml", "bad_vehicle.yaml: m = -505.1: must be > 0"),
    ("weights=bad_weights.yaml", "bad_weights.yaml: slow_active.rho4 = 0.0: must be > 0"),
    ("speeds=[0.0, 20.0]", "workflow/config.yaml as overridden on the command line (--config/--configfile): speeds[0] = 0.0: must be > 0"),
    ("band_hz=[30.0, 0.1]", "band_hz = [30.0, 0.1]: must satisfy 0 < f1 < f2"),
    ("readings={driver_side: left}", "readings.driver_side = 'left': must be one of"),
]


@pytest.mark.workflow
@pytest.mark.parametrize("setting,message", PIPELINE_CASES, ids=[c[0] for c in PIPELINE_CASES])
def test_pipeline_stops_before_any_job(scratch, setting, message):
    proc = snakemake(scratch, "-c1", "--config", setting, check=False)
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    assert text.count(message) == 1, text[-3000:]
    assert "InputError" in text
    assert outputs(scratch) == []


# --- numerical guards ------------------------------------------------------------------------------

def test_riccati_failure_names_the_design():
    """A zero eigenvalue the weights do not see: no stabilising solution."""
    A = np.array([[0.0, 0.0], [0.0, -1.0]])
    B = np.array([[1.0], [1.0]])
    Q = np.diag([0.0, 1.0])
    with pytest.raises(SynthesisError, match=r"^sa_ic at 7 m/s: .*(stable|Riccati)"):
        lqr(A, B, Q, np.eye(1), np.zeros((2, 1)), context="sa_ic at 7 m/s")


def test_unstable_closed_loop_is_refused_by_spectra(vehicle, road, weights, omega):
    d = design("sa_ic_la", vehicle, road, weights, 20.0, 0.2)
    flipped = dataclasses.replace(d, K1=-d.K1)
    with pytest.raises(SpectrumError, match=r"^sa_ic_la at 20 m/s, t_p = 0.2 s, independent road: the closed loop is not stable"):
        spectra(vehicle, road, 20.0, omega, "independent", flipped)


@pytest.mark.parametrize("sid,tp", [("passive", None), ("sa_ic_cr_la", 0.2), ("fa_ic", None)])
def test_unconverged_psd_is_refused(vehicle, road, weights, sid, tp):
    d = None if sid == "passive" else design(sid, vehicle, road, weights, 20.0, tp or 0.0)
    coarse = frequency_grid((0.1, 30.0), 30)
    shown = f"{tp:g}" if tp else "0"
    with pytest.raises(SpectrumError, match=rf"^{sid} at 20 m/s, t_p = {shown} s, exact road: the PSD of \w+ has not converged"):
        spectra(vehicle, road, 20.0, coarse, "exact", d)


def test_pipeline_grids_pass_the_convergence_check(vehicle, road, weights, omega):
    """The default grid (4000 points) for every system, and the rho_R search grid (400) for the systems it uses."""
    search = frequency_grid((0.1, 30.0), 400)
    for sid, system in SYSTEMS.items():
        d = design(sid, vehicle, road, weights, 20.0, 0.2) if system.controlled else None
        for evaluation in ("paper", "exact"):
            spectra(vehicle, road, 20.0, omega, road_mode(system, evaluation), d)
            if not system.la:
                for speed in (6.0, 24.0):
                    ds = design(sid, vehicle, road, weights, speed) if system.controlled else None
                    spectra(vehicle, road, speed, search, road_mode(system, evaluation), ds)


def test_ill_conditioned_eigenbasis_falls_back_to_solves():
    """A defective matrix (Jordan block): the eigenvector route is unusable, the solve route is exact."""
    A = np.array([[-1.0, 1.0], [0.0, -1.0]])
    loop = ClosedLoop(A, np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), ("y",))
    omega = np.geomspace(0.1, 100.0, 50)
    Y = loop.response(omega)  # auto
    expected = 1.0 / (1j * omega + 1.0) ** 2
    assert np.allclose(Y[:, 0, 0], expected, rtol=1e-12, atol=0)
    assert np.array_equal(Y, loop.response(omega, method="solve"))


def test_solve_route_agrees_with_the_eigen_route(vehicle, road, weights, omega, monkeypatch):
    import importlib

    sp = importlib.import_module("halfcar.frequency")  # the module (the package exports a function of that name)

    d = design("fa_ic_cr_la", vehicle, road, weights, 20.0, 0.2)
    eig = spectra(vehicle, road, 20.0, omega, "exact", d, method="eig")
    monkeypatch.setattr(sp, "EIGENBASIS_COND_LIMIT", 0.0)  # every basis counts as ill-conditioned
    auto = spectra(vehicle, road, 20.0, omega, "exact", d)
    solve = spectra(vehicle, road, 20.0, omega, "exact", d, method="solve")
    assert np.array_equal(auto.psd, solve.psd)
    assert np.allclose(auto.psd, eig.psd, rtol=1e-7, atol=1e-12 * eig.psd.max())


def test_rk4_step_too_large_names_design_speed_and_preview(vehicle, road, weights, bump):
    d = design("sa_ic_cr_la", vehicle, road, weights, 10.0, 0.3)
    with pytest.raises(StepError, match=r"^sa_ic_cr_la at 10 m/s, t_p = 0.3 s: RK4 step 0.1 s is unstable"):
        bump_response(vehicle, road, bump, 10.0, 3.0, d, dt=0.1)
    chosen = bump_response(vehicle, road, bump, 10.0, 3.0, d)  # the step it picks itself passes the check
    assert check_step(d.Ac, chosen.dt) < 1.0


def test_check_step_bounds():
    A = np.diag([-1000.0, -1.0])
    assert check_step(A, 1e-4) < 1.0
    with pytest.raises(StepError, match="fastest pole"):
        check_step(A, 0.01, "test")


def test_tables_refuse_nan_and_leave_no_file(tmp_path):
    import pandas as pd

    target = tmp_path / "t.csv"
    with pytest.raises(ValueError, match="non-finite"):
        io.write_csv(target, pd.DataFrame({"a": [1.0, float("nan")]}))
    assert listing(tmp_path) == set()
    with pytest.raises(RuntimeError):
        with io.atomic_path(tmp_path / "f.png") as tmp:
            tmp.write_bytes(b"half a figure")
            raise RuntimeError("interrupted")
    assert listing(tmp_path) == set()
