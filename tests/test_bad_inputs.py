"""Bad input and numerical failure: one clear message, nothing written.

Every input case is one row of a table: what is broken, and the key and value
the message must name. Library-level cases go through
:func:`halfcar.glue.settings.check_run_settings` (the pipeline's start-up check) or
the public API; a handful of pipeline cases run Snakemake on a scratch copy
with the bad file or setting and check that no table, figure or intermediate
appears. The numerical guards (Riccati failure, unstable closed loop,
ill-conditioned eigenbasis, unconverged PSD, RK4 step) are tested after them.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from halfcar.model.case import Case as StudyCase, frequency_grid
from halfcar.analysis.engine import ClosedLoop, SpectrumError
from halfcar.analysis.evaluation import road_mode
from halfcar.glue import io
from halfcar.glue.settings import DATA_FILE_KEYS, check_run_settings
from halfcar.analysis.montecarlo import MonteCarloSettings
from halfcar.model.params import InputError, Road, Vehicle, Weights, check_speed
from halfcar.analysis.psd import spectra
from halfcar.model.readings import Readings
from halfcar.model.road import EXACT, INDEPENDENT, pade_road
from halfcar.analysis.simulate import StepError, bump_response, check_step
from halfcar.control.synthesis import SynthesisError, design, lqr
from halfcar.model.systems import parse_table
from halfcar.presentation.styles import UNSTYLED, Style, parse_styles, style

from conftest import DATA, ROOT, copy_project, snakemake

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
CONFIG = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())
FILE_KEYS = DATA_FILE_KEYS
MISSING = "<missing>"


def _text(kind: str) -> str:
    return (DATA / f"{kind}.yaml").read_text()


def _line_of(kind: str, start: str) -> int:
    """The line number (from 1) of the first line of ``kind``.yaml that starts with ``start``."""
    return next(n for n, line in enumerate(_text(kind).splitlines(), 1) if line.startswith(start))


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
    Case("misspelt key", "kt_2", 155900.0, {"vehicle": replaced("vehicle", "kt2: 155900.0", "kt_2: 155900.0")},
         allowed="unknown key; did you mean 'kt2'?"),
    Case("key written twice", "m", f"<written twice, line {len(_text('vehicle').splitlines()) + 1}>",
         {"vehicle": _text("vehicle") + "m: 600.0\n"}, allowed="only once"),
    Case("file is a list", "<file>", [1, 2], {"vehicle": "- 1\n- 2\n"}, allowed="mapping"),
    Case("file is empty", "<file>", "<empty>", {"vehicle": ""}, allowed="mapping"),
    Case("file is not YAML", "<file>", "unparsable", {"vehicle": "a: [1, 2\nb: 3\n"}, allowed="line 1, column 4"),
    Case("key without its colon", "<file>", "unparsable", {"vehicle": replaced("vehicle", "k1: 19960.0", "k1 19960.0")},
         allowed=f"line {_line_of('vehicle', 'k1:')}, column 1"),  # YAML notices it on the next line
    Case("road constant zero", "alpha", 0.0, {"road": replaced("road", "alpha: 0.15", "alpha: 0.0")}, allowed="1/m"),
    Case("negative road variance", "sigma2", -9.0e-6, {"road": replaced("road", "sigma2: 9.0e-6", "sigma2: -9.0e-6")}, allowed="m^2"),
    Case("road with sigma2 and an ISO class", "iso8608_class", "C", {"road": _text("road") + "iso8608_class: C\n"},
         allowed="exactly one of sigma2, iso8608_class or Gd_n0"),
    Case("road with no variance", "sigma2", MISSING, {"road": "alpha: 0.15\n"}, allowed="iso8608_class (A to H)"),
    Case("unknown ISO 8608 class", "iso8608_class", "J", {"road": "alpha: 0.15\niso8608_class: J\n"}, allowed="'H'"),
    Case("zero bump height", "h", 0.0, {"bump": replaced("bump", "h: 0.05", "h: 0.0")}, allowed="> 0"),
    Case("negative bump distance", "Lb1", -1.0, {"bump": replaced("bump", "Lb1: 3.0", "Lb1: -1.0")}, allowed=">= 0"),
    Case("rho4 zero", "slow_active.rho4", 0.0, {"weights": replaced("weights", "rho4: 1.0e+3", "rho4: 0.0")}, allowed="> 0"),
    Case("rhoR zero", "fully_active.rhoR", 0.0, {"weights": replaced("weights", "rhoR: 1.3e-4", "rhoR: 0.0")}, allowed="> 0"),
    Case("negative weight", "fully_active.rho2", -7.0e4, {"weights": replaced("weights", "rho2: 7.0e+4", "rho2: -7.0e+4")}, allowed=">= 0"),
    Case("unknown weight", "slow_active.rho5", 1.0, {"weights": replaced("weights", "  rho4: 1.0e+3", "  rho4: 1.0e+3\n  rho5: 1.0")}, allowed="unknown key"),
    Case("family missing", "slow_active", MISSING, {"weights": _text("weights").split("slow_active:")[0]}, allowed="required"),
    Case("negative reference value", "table5.rms.HPA.value", -0.02362,
         {"reference": replaced("reference", "HPA: {value: 0.02362, unit: g}", "HPA: {value: -0.02362, unit: g}")}, allowed="> 0"),
    Case("unknown claim kind", "T4-heave-wn.kind", "table_valeu",
         {"claims": replaced("claims", "kind: table_value", "kind: table_valeu")}, allowed="table_value"),
    Case("repeated claim id", "T4-heave-wn.id", "T4-heave-wn",
         {"claims": replaced("claims", "id: T4-heave-zeta", "id: T4-heave-wn")}, allowed="unique"),
    Case("claim naming no rule", "T4-heave-wn.rule", MISSING,
         {"claims": replaced("claims", "kind: table_value, rule: printed_value,", "kind: table_value,")}, allowed="wording rule"),
    Case("claim naming an unknown rule", "T4-heave-wn.rule", "roughly",
         {"claims": replaced("claims", "rule: printed_value", "rule: roughly")}, allowed="printed_value"),
    Case("claim with a tolerance of its own", "T4-heave-wn.tolerance", 0.05,
         {"claims": replaced("claims", "paper_value: 8.093,", "paper_value: 8.093, tolerance: 0.05,")}, allowed="unknown key"),
    Case("claim naming an unknown system", "F4a-SA-attenuates.systems", "sa_ix",
         {"claims": replaced("claims", "systems: [sa_ic], reference: passive, criterion: FTD, band_hz: [0.6, 2.0]",
                             "systems: [sa_ix], reference: passive, criterion: FTD, band_hz: [0.6, 2.0]")}, allowed="systems table"),
    Case("wording rules with an unknown key", "rules.about.tolerance", 0.3,
         {"wording_rules": replaced("wording_rules", "    tolerance_rel: 0.2\n    floor: 1.0\n    reason: \"'About'",
                                    "    tolerance: 0.3\n    tolerance_rel: 0.2\n    floor: 1.0\n    reason: \"'About'")}, allowed="unknown key"),
    Case("wording rules without a reason", "rules.more_than.reason", MISSING,
         {"wording_rules": replaced("wording_rules", "    reason: \"The words set a one-sided bound; half as demanding is more than X / 2.\"\n", "")},
         allowed="reason"),
    Case("ambiguity of an unknown effect kind", "[0] (A1).effect.kind", "calibrate",
         {"ambiguities": replaced("ambiguities", "kind: calibration,", "kind: calibrate,")}, allowed="calibration"),
]

# Bad Monte Carlo settings: (what, the changed settings, the key named, a phrase of what is allowed); the start-up
# check and halfcar.analysis.montecarlo.MonteCarloSettings refuse each with the same key, value and phrase.
MONTE_CARLO_CASES = [
    ("non-positive record length", {"record_s": 0.0}, "record_s", "> 0"),
    ("record too short for the band's lower edge", {"record_s": 5.0}, "record_s", "1 / band_hz[0]"),
    ("confidence level of 1", {"confidence": 1.0}, "confidence", "< 1"),
    ("confidence level of 0", {"confidence": 0.0}, "confidence", "> 0"),
    ("negative time step", {"dt": -0.001}, "dt", "> 0"),
    ("time step too coarse for the band", {"dt": 0.02}, "dt", "Nyquist"),
    ("negative RK4 step of the second route", {"eom_dt": -0.005}, "eom_dt", "> 0"),
    ("RK4 step too coarse for the band", {"eom_dt": 0.02}, "eom_dt", "Nyquist"),
    ("fewer than eight replicates", {"replicates": 4}, "replicates", ">= 8"),
    ("fractional replicate count", {"replicates": 8.5}, "replicates", "whole number"),
    ("at most fewer replicates than at least", {"replicates": 12, "max_replicates": 10}, "max_replicates", "replicates"),
    ("one path per replicate", {"paths": 1}, "paths", ">= 2"),
    ("negative warm-up", {"warmup_s": -1.0}, "warmup_s", ">= 0"),
    ("zero warm-up bias", {"warmup_bias": 0.0}, "warmup_bias", "> 0"),
    ("zero target half-width", {"target_halfwidth": 0.0}, "target_halfwidth", "> 0"),
    ("negative seed", {"seed": -1}, "seed", ">= 0"),
]

CONFIG_CASES = [
    Case("zero speed", "speed", 0.0, config={"speed": 0.0}, allowed="> 0"),
    Case("speed list containing 0", "speeds[0]", 0.0, config={"speeds": [0.0, 10.0, 20.0]}, allowed="> 0"),
    Case("NaN in the speed list", "speeds[1]", math.nan, config={"speeds": [5.0, math.nan, 20.0]}, allowed="finite"),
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
    Case("Padé order below 1", "pade_orders[0]", 0, config={"pade_orders": [0, 2]}, allowed=">= 1"),
    Case("Padé order above the maximum", "pade_orders[1]", 9, config={"pade_orders": [2, 9]}, allowed="<= 6"),
    *[Case(what, f"monte_carlo.{key}", changes[key], config={"monte_carlo": {**CONFIG["monte_carlo"], **changes}}, allowed=allowed)
      for what, changes, key, allowed in MONTE_CARLO_CASES],
    Case("no 7.5 m/s in the sweep", "speeds", [5.0, 10.0, 20.0], config={"speeds": [5.0, 10.0, 20.0]}, allowed="7.5"),
    Case("a claimed preview time missing", "preview_times", [0.0, 0.2, 0.4], config={"preview_times": [0.0, 0.2, 0.4]}, allowed="0.3"),
    Case("run name with a slash", "run", "my/car", config={"run": "my/car"}, allowed="letters, digits"),
    Case("run name with a space", "run", "my car", config={"run": "my car"}, allowed="letters, digits"),
    Case("unknown reading", "readings.foo", 1, config={"readings": {"foo": 1}}, allowed="unknown reading"),
    Case("misspelt reading", "readings.driver_sid", "front", config={"readings": {"driver_sid": "front"}},
         allowed="did you mean 'driver_side'?"),
    Case("bad reading value", "readings.driver_side", "left", config={"readings": {"driver_side": "left"}}, allowed="'rear'"),
    Case("bad Padé order", "readings.pade_order", 7, config={"readings": {"pade_order": 7}}, allowed="from 1 to 6"),
    Case("readings not a mapping", "readings", [1], config={"readings": [1]}, allowed="mapping"),
    Case("misspelt config key", "sped", 20.0, config={"sped": 20.0}, allowed="did you mean 'speed'?"),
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


@pytest.mark.parametrize("what, changes, key, allowed", MONTE_CARLO_CASES, ids=lambda c: c if isinstance(c, str) else None)
def test_bad_monte_carlo_settings_are_refused_by_the_library(what, changes, key, allowed):
    with pytest.raises(InputError) as info:
        MonteCarloSettings(**{**CONFIG["monte_carlo"], **changes}).check_band(tuple(CONFIG["band_hz"]))
    assert_names(info.value, "monte_carlo", f"monte_carlo.{key}", changes[key], allowed)


def test_the_config_is_validated_by_snakemake_against_the_yaml_schema(tmp_path, monkeypatch):
    """snakemake.utils.validate checks the config against workflow/schemas/config.schema.yaml (the real function,
    watched): it refuses the bad value, and its error becomes the project's message (file, key, value)."""
    import snakemake.utils

    seen = []
    real = snakemake.utils.validate

    def watched(data, schema, set_default=True):
        try:
            return real(data, schema, set_default)
        except Exception as exc:
            seen.append((schema, type(exc).__name__))
            raise

    monkeypatch.setattr(snakemake.utils, "validate", watched)
    config, source = _setup(Case("zero speed", "speed", 0.0, config={"speed": 0.0}), tmp_path)
    with pytest.raises(InputError) as info:
        check_run_settings(config, SCHEMA, source)
    assert seen == [(str(SCHEMA), "WorkflowError")]
    assert_names(info.value, source, "speed", 0.0, "> 0 (nominal speed, m/s)")


def test_the_good_settings_pass(tmp_path):
    config, _ = _setup(Case("good", "", None), tmp_path)
    assert check_run_settings(config, SCHEMA, str(tmp_path / "config.yaml")) == Readings()


def test_a_changed_setting_needs_a_run_name():
    config = copy.deepcopy(CONFIG)
    config["speed"] = 15.0
    with pytest.raises(InputError) as info:
        check_run_settings(config, SCHEMA, str(ROOT / "workflow" / "config.yaml"))
    assert info.value.key == "run" and "speed = 15.0" in str(info.value) and "--config run=" in str(info.value)
    config["run"] = "slower"
    assert check_run_settings(config, SCHEMA, str(ROOT / "workflow" / "config.yaml")) == Readings()


def test_the_job_layout_is_not_a_change_of_settings():
    """fanout=per_system (the SLURM profile's) lays the same work out in more jobs: the paper run may use it."""
    config = copy.deepcopy(CONFIG)
    config["fanout"] = "per_system"
    assert CONFIG["fanout"] != "per_system" and config["run"] == "paper"
    assert check_run_settings(config, SCHEMA, str(ROOT / "workflow" / "config.yaml")) == Readings()


def test_numbers_given_as_text_on_the_command_line_are_numbers():
    """Snakemake reads list entries of --config as text; the start-up check turns them into numbers."""
    config = copy.deepcopy(CONFIG)
    config["speeds"] = [str(v) for v in CONFIG["speeds"]]
    config["readings"] = {"pade_order": "1"}
    config["run"] = "first_order"
    readings = check_run_settings(config, SCHEMA, str(ROOT / "workflow" / "config.yaml"))
    assert config["speeds"] == CONFIG["speeds"] and readings.pade_order == 1


def _case():
    from halfcar.model.params import load_road, load_vehicle, load_weights

    return StudyCase(load_vehicle(DATA / "vehicle.yaml"), load_road(DATA / "road.yaml"), load_weights(DATA / "weights.yaml"))


def _car(**changes):
    return lambda: Vehicle(**{**yaml.safe_load(_text("vehicle")), **changes})


def _design(system="sa_ic", speed=20.0):
    return lambda: design(system, _case().at(speed))


def _spectra(speed, preview_time=0.0):
    return lambda: spectra(_case().replace(omega=frequency_grid((0.1, 30.0), 400)).at(speed), EXACT, None, preview_time)


def _bump(speed):
    from halfcar.model.params import load_bump

    return lambda: bump_response(_case().at(speed), load_bump(DATA / "bump.yaml"), 3.0)


API_CASES = [
    ("Vehicle with a negative mass", _car(m=-1.0), "Vehicle(...)", "m", -1.0),
    ("Vehicle with an infinite length", _car(a=math.inf), "Vehicle(...)", "a", math.inf),
    ("Vehicle with a number as text", _car(k1="19960"), "Vehicle(...)", "k1", "19960"),
    ("Weights with rho4 = 0", lambda: Weights(1.0, 1.0, 1.0, 0.0, 1.0), "Weights(...)", "rho4", 0.0),
    ("Weights with rhoR < 0", lambda: Weights(1.0, 1.0, 1.0, 1.0, -1.0), "Weights(...)", "rhoR", -1.0),
    ("Road with text", lambda: Road("x", 1e-5), "Road(...)", "alpha", "x"),
    ("design at zero speed", _design(speed=0.0), "speed", "speed", 0.0),
    ("spectra with a negative preview time", _spectra(20.0, -0.1), "preview_time", "preview_time", -0.1),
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

OUTPUT_DIRS = ("data/derived", "report/tables", "report/runs", "figures")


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


OVERRIDDEN = "workflow/config.yaml as overridden on the command line (--config/--configfile)"
PIPELINE_CASES = [
    (["vehicle=bad_vehicle.yaml", "run=mine"], "bad_vehicle.yaml: m = -505.1: must be > 0"),
    (["vehicle=bad_vehicle.yaml"], "bad_vehicle.yaml: m = -505.1: must be > 0"),  # a bad value comes first, named or not
    (["weights=bad_weights.yaml", "run=mine"], "bad_weights.yaml: slow_active.rho4 = 0.0: must be > 0"),
    (["speeds=[0.0, 20.0]", "run=mine"], f"{OVERRIDDEN}: speeds[0] = 0.0: must be > 0"),
    (["band_hz=[30.0, 0.1]", "run=mine"], "band_hz = [30.0, 0.1]: must satisfy 0 < f1 < f2"),
    (["readings={driver_side: left}", "run=mine"], "readings.driver_side = 'left': must be one of"),
    (["run=my/car"], "run = 'my/car': must be letters, digits, - and _ only"),
    (["run=my car"], "run = 'my car': must be letters, digits, - and _ only"),
    (["speed=15.0"], f"{OVERRIDDEN}: run = 'paper': this run changes speed = 15.0 from the paper's settings"),
    (["speed=-5"], f"{OVERRIDDEN}: speed = -5: must be > 0 (nominal speed, m/s)"),
    (["sped=20", "run=mine"], f"{OVERRIDDEN}: sped = 20: unknown key; did you mean 'speed'?"),
]


@pytest.mark.workflow
@pytest.mark.parametrize("settings,message", PIPELINE_CASES, ids=[" ".join(c[0]) for c in PIPELINE_CASES])
def test_pipeline_stops_before_any_job(scratch, settings, message):
    proc = snakemake(scratch, "-c1", "--config", *settings, check=False)
    assert proc.returncode == 1
    text = proc.stdout + proc.stderr
    assert text.count(message) == 1, text[-3000:]
    assert_one_message(text, message)
    assert outputs(scratch) == []


def assert_one_message(text: str, message: str) -> None:
    """The message on a line of its own after ``halfcar: ``, and no traceback: no ``Traceback`` and no ``File "`` lines."""
    assert "Traceback" not in text and 'File "' not in text, text[-3000:]
    assert any(line.startswith("halfcar: ") and message in line for line in text.splitlines()), text[-3000:]


@pytest.mark.workflow
def test_a_bad_vehicle_file_through_the_pipeline_is_one_message(scratch):
    """What a user sees: Snakemake's own lines and one message naming the file, the key and the value."""
    proc = snakemake(scratch, "-c1", "--config", "vehicle=bad_vehicle.yaml", "run=mine", check=False)
    assert proc.returncode == 1
    text = proc.stdout + proc.stderr
    assert_one_message(text, "bad_vehicle.yaml: m = -505.1: must be > 0 (sprung mass, kg)")
    assert len([line for line in text.splitlines() if "bad_vehicle.yaml" in line]) == 1, text
    assert outputs(scratch) == []


@pytest.mark.workflow
def test_weights_with_no_riccati_solution_stop_at_the_preflight(scratch):
    """The numerical preflight (the first job, which every design job waits for) fails naming the weights file;
    nothing runs after it and only its log, which carries the message, is left."""
    (scratch / "stiff.yaml").write_text(replaced("weights", "rhoR: 0.3       # m^-2", "rhoR: 1.0e-30   # m^-2"))
    proc = snakemake(scratch, "-c2", "--config", "weights=stiff.yaml", "run=stiff", check=False)
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    assert "stiff.yaml: slow_active = " in text and "these weights give no usable LQR design" in text
    assert "Traceback" not in text and 'File "' not in text, text[-3000:]  # bad input in a job: its message, no traceback
    log = "data/derived/runs/stiff/logs/passive.log"
    assert outputs(scratch) == [log], outputs(scratch)
    assert "these weights give no usable LQR design" in (scratch / log).read_text()


# --- the systems table --------------------------------------------------------------------------------

SYSTEM_ROWS = yaml.safe_load((ROOT / "src/halfcar/model/systems.yaml").read_text())


@pytest.mark.parametrize("change,key,value", [
    ({"plant": "semi_active"}, "row 2 (sa_ic).plant", "semi_active"),
    ({"wheelbase": "sinc"}, "row 2 (sa_ic).wheelbase", "sinc"),
    ({"id": "passive"}, "row 2 (passive).id", "passive"),
    ({"look_ahead": "yes"}, "row 2 (sa_ic).look_ahead", "yes"),
    ({"colour": "#1f77b4"}, "row 2 (sa_ic).colour", "#1f77b4"),  # how a system looks is not the science's
    ({"pade_order": 3}, "row 2 (sa_ic).pade_order", 3),
    ({"preview": True}, "row 2 (sa_ic).preview", True),
])
def test_a_bad_systems_row_names_the_file_the_row_and_the_key(change, key, value):
    assert_row_refused(parse_table, SYSTEM_ROWS, "systems.yaml", change, key, value)


def assert_row_refused(parse, rows, source, change, key, value):
    """Row 2 of ``rows`` with ``change`` is refused by ``parse`` with one error naming the file, the row and key,
    and the value."""
    rows = copy.deepcopy(rows)
    rows[1].update(change)
    with pytest.raises(InputError) as info:
        parse(rows, source)
    assert info.value.source == source and info.value.key == key and info.value.value == value


STYLE_ROWS = yaml.safe_load((ROOT / "src/halfcar/presentation/styles.yaml").read_text())


@pytest.mark.parametrize("change,key,value", [
    ({"colour": "blue"}, "row 2 (sa_ic).colour", "blue"),
    ({"linestyle": "~"}, "row 2 (sa_ic).linestyle", "~"),
    ({"width": 2}, "row 2 (sa_ic).width", 2),
])
def test_a_bad_style_row_names_the_file_the_row_and_the_key(change, key, value):
    assert_row_refused(parse_styles, STYLE_ROWS, "styles.yaml", change, key, value)


def test_a_system_without_a_style_is_drawn_grey_and_dashed():
    assert style("no_such_system") == UNSTYLED == Style("#7f7f7f", "--")
    assert style("sa_ic") == Style("#1f77b4", "--")


@pytest.mark.workflow
def test_a_bad_systems_row_stops_the_pipeline(tmp_path):
    project = copy_project(tmp_path / "systems")
    table = project / "src/halfcar/model/systems.yaml"
    table.write_text(table.read_text().replace("plant: fully_active, wheelbase: exact, look_ahead: true",
                                               "plant: fully_active, wheelbase: delayed, look_ahead: true", 1))
    proc = snakemake(project, "-c1", "-n", check=False)
    assert proc.returncode == 1
    assert_one_message(proc.stdout + proc.stderr,
                       "systems.yaml: row 13 (fa_ic_crx_la).wheelbase = 'delayed': must be one of ['none', 'pade', 'exact']")


# --- numerical guards ------------------------------------------------------------------------------

def test_riccati_failure_names_the_design():
    """A zero eigenvalue the weights do not see: no stabilising solution."""
    A = np.array([[0.0, 0.0], [0.0, -1.0]])
    B = np.array([[1.0], [1.0]])
    Q = np.diag([0.0, 1.0])
    with pytest.raises(SynthesisError, match=r"^sa_ic at 7 m/s: .*(stable|Riccati)"):
        lqr(A, B, Q, np.eye(1), np.zeros((2, 1)), context="sa_ic at 7 m/s")


def test_unstable_closed_loop_is_refused_by_spectra(case):
    d = design("sa_ic_la", case.at(20.0))
    flipped = dataclasses.replace(d, K1=-d.K1)
    with pytest.raises(SpectrumError, match=r"^sa_ic_la at 20 m/s, t_p = 0.2 s: the closed loop is not stable"):
        spectra(case.at(20.0), INDEPENDENT, flipped, 0.2)


@pytest.mark.parametrize("sid,tp", [("passive", 0.0), ("sa_ic_cr_la", 0.2), ("fa_ic", 0.0), ("fa_ic_crx_la", 0.2)])
def test_unconverged_psd_is_refused(case, sid, tp):
    d = None if sid == "passive" else design(sid, case.at(20.0))
    coarse = case.replace(omega=frequency_grid((0.1, 30.0), 30))
    with pytest.raises(SpectrumError, match=rf"^{sid} at 20 m/s, t_p = {tp:g} s, exact road: the PSD of \w+ has not converged"):
        spectra(coarse.at(20.0), EXACT, d, tp)


def test_pipeline_grids_pass_the_convergence_check(case, systems):
    """The default grid (4000 points) for every system, and the calibration's grid for the systems it uses."""
    search = case.replace(omega=frequency_grid((0.1, 30.0), CONFIG["search_n_freq"]))
    for sid, system in systems.items():
        d = design(sid, case.at(20.0)) if system.controlled else None
        spectra(case.at(20.0), tuple({road_mode(system, m, case.readings.pade_order) for m in ("paper", "pade", "exact")}), d, 0.2)
        if sid in ("passive", "sa_ic", "sa_ic_cr"):
            for speed in (5.0, 30.0):
                ds = design(sid, case.at(speed)) if system.controlled else None
                spectra(search.at(speed), (INDEPENDENT, pade_road(2), EXACT), ds)


def test_ill_conditioned_eigenbasis_falls_back_to_solves():
    """A defective matrix (Jordan block): the eigenvector route is unusable, the solve route is exact."""
    A = np.array([[-1.0, 1.0], [0.0, -1.0]])
    loop = ClosedLoop(A, np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), ("y",))
    omega = np.geomspace(0.1, 100.0, 50)
    Y = loop.response(omega)  # auto
    expected = 1.0 / (1j * omega + 1.0) ** 2
    assert np.allclose(Y[:, 0, 0], expected, rtol=1e-12, atol=0)
    assert np.array_equal(Y, loop.response(omega, method="solve"))


def test_solve_route_agrees_with_the_eigen_route(case, monkeypatch):
    import halfcar.analysis.engine as engine

    d = design("fa_ic_crx_la", case.at(20.0))
    eig = spectra(case.at(20.0), EXACT, d, 0.2, method="eig")
    monkeypatch.setattr(engine, "EIGENBASIS_COND_LIMIT", 0.0)  # every basis counts as ill-conditioned
    auto = spectra(case.at(20.0), EXACT, d, 0.2)
    solve = spectra(case.at(20.0), EXACT, d, 0.2, method="solve")
    assert np.array_equal(auto.psd, solve.psd)
    assert np.allclose(auto.psd, eig.psd, rtol=1e-7, atol=1e-12 * eig.psd.max())


def test_rk4_step_too_large_names_design_speed_and_preview(case, bump):
    d = design("sa_ic_cr_la", case.at(10.0))
    with pytest.raises(StepError, match=r"^sa_ic_cr_la at 10 m/s, t_p = 0.3 s: RK4 step 0.1 s is unstable"):
        bump_response(case.at(10.0), bump, 3.0, d, 0.3, dt=0.1)
    chosen = bump_response(case.at(10.0), bump, 3.0, d, 0.3)  # the step it picks itself passes the check
    assert check_step(d.Ac, chosen.dt) < 1.0


def test_check_step_bounds():
    A = np.diag([-1000.0, -1.0])
    assert check_step(A, 1e-4) < 1.0
    with pytest.raises(StepError, match="fastest pole"):
        check_step(A, 0.01, "test")


def test_the_npz_tables_read_back_exactly_and_are_the_same_bytes_every_time(tmp_path, monkeypatch):
    """The large intermediates (the PSDs) as .npz: every column back in order, floats bit for bit, text as text; two
    writes at different clock times are the same bytes (numpy.savez would date each member with the time of
    writing), and numpy's own loader reads the file."""
    import time
    import zipfile

    import pandas as pd

    from halfcar.model.frames import read_table

    frame = pd.DataFrame({"system": ["passive", "sa_ic_cr_la", "fa_ic"], "mode": ["exact", "paper", "pade"],
                          "f_hz": [0.1, 1.0 / 3.0, 30.0], "FTD": [1.196343239123e-12, -0.0, 5e-324], "n": [1, 2, 3]})
    first, second = tmp_path / "a.npz", tmp_path / "b.npz"
    io.write_table(first, frame)
    later = time.time() + 86400.0
    monkeypatch.setattr(time, "time", lambda: later)  # a day later, for whatever reads the clock
    io.write_table(second, frame)
    assert first.read_bytes() == second.read_bytes()
    assert {info.date_time for info in zipfile.ZipFile(first).infolist()} == {(1980, 1, 1, 0, 0, 0)}
    back = read_table(first)
    assert list(back.columns) == list(frame.columns) and back["system"].tolist() == frame["system"].tolist()
    for column in ("f_hz", "FTD", "n"):
        assert back[column].to_numpy().tobytes() == frame[column].to_numpy().tobytes(), column
    assert np.load(first)["f_hz"].tolist() == frame["f_hz"].tolist()
    with pytest.raises(ValueError, match="non-finite"):
        io.write_table(tmp_path / "c.npz", frame.assign(FTD=[1.0, np.inf, 0.0]))
    assert not (tmp_path / "c.npz").exists()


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


# --- the job wrapper ---------------------------------------------------------------------------------

class _Job:
    """The part of Snakemake's ``snakemake`` object the job wrapper reads."""

    def __init__(self, log: Path, rule: str = "demo", **wildcards):
        self.log, self.rule, self.wildcards = [str(log)], rule, wildcards


def test_a_job_with_bad_input_ends_in_one_message_and_exit_1(tmp_path, capsys, monkeypatch):
    from halfcar.glue.job import job

    monkeypatch.chdir(ROOT)  # the checkout guard compares with the working directory's src/halfcar

    def body(sm, log):
        raise InputError("my_car.yaml", "m", -1.0, "must be > 0")

    with pytest.raises(SystemExit) as info:
        job(_Job(tmp_path / "demo.log"), body)
    assert info.value.code == 1 and info.value.__cause__ is None and info.value.__suppress_context__
    err = capsys.readouterr().err
    assert err.strip().splitlines() == ["halfcar: rule demo: my_car.yaml: m = -1.0: must be > 0"]
    assert "my_car.yaml: m = -1.0" in (tmp_path / "demo.log").read_text()


def test_a_job_with_a_bug_keeps_its_traceback(tmp_path, monkeypatch):
    from halfcar.glue.job import job

    monkeypatch.chdir(ROOT)

    def body(sm, log):
        raise ZeroDivisionError("a bug")

    with pytest.raises(ZeroDivisionError):
        job(_Job(tmp_path / "bug.log"), body)
    assert "Traceback" in (tmp_path / "bug.log").read_text()


def test_a_long_job_reports_progress_on_stderr_as_it_goes(tmp_path, capsys, monkeypatch):
    from halfcar.glue.job import job, progress

    monkeypatch.chdir(ROOT)
    seen = []

    def body(sm, log):
        live = progress(log)
        for i in (1, 2):
            live.info("car %d of 2", i)
            seen.append(capsys.readouterr().err)  # written at once, not at the end of the job
        log.info("detail for the log file only")

    job(_Job(tmp_path / "chunk.log", "study_chunk", study="smoke", chunk="3"), body)
    assert seen == [f"halfcar [study_chunk study=smoke chunk=3]: car {i} of 2\n" for i in (1, 2)]
    assert "detail" not in capsys.readouterr().err
    text = (tmp_path / "chunk.log").read_text()
    assert "car 2 of 2" in text and "detail for the log file only" in text
