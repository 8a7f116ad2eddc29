"""halfcar: a replication of "Preview Control of Slow-active Suspension Systems".

The main entry points (``import halfcar as hc``)::

    case = hc.Case.from_files("data/paper/vehicle.yaml",   # Table 1, SI units
                              "data/paper/road.yaml",      # Table 2 (or an ISO 8608 class)
                              "data/paper/weights.yaml")   # Table 6; grid 0.1-30 Hz
    point = case.at(20.0)                        # the case at 20 m/s: OperatingPoint (tau, alpha v, W)
    passive = hc.spectra(point, hc.EXACT)        # passive car, exact-delay road: Spectra
    passive.rms                                  # {"FTD": m, "RTD": m, "FSD": m, "RSD": m, "HPA": g}
    d = hc.design("sa_ic_cr_la", point)                              # the LQR design: Design
    active = hc.evaluate("sa_ic_cr_la", point, preview_time=0.2)     # {mode: Spectra}, paper/pade/exact

Every other public name (models, modes, systems, readings, loaders, criteria) resolves on first
use: ``dir(halfcar)`` lists them, ``help(hc.Spectra)`` and the like document them. The command
line is ``halfcar --help`` (``.venv/bin/halfcar``); the pipeline is ``make`` and
``make run VEHICLE=my_car.yaml RUN=my_car`` (README).

Units: SI throughout (m, s, kg, N, rad); frequencies in rad/s unless a name says ``_hz``;
accelerations reported in g.
"""

import importlib as _importlib

# Names resolve on first use (PEP 562): a rule script that needs only part of
# the package does not pay for importing all of it.
_EXPORTS = {
    "model.case": ("Case", "OperatingPoint", "RunSettings", "frequency_grid"),
    "analysis.covariance": ("output_covariance", "stationary_covariance"),
    "model.criteria": ("CRITERIA", "GRAVITY"),
    "analysis.engine": ("ClosedLoop", "SpectrumError", "closed_loop"),
    "analysis.evaluation": ("EVALUATION_MODES", "evaluate", "improvement_pct", "nominal_results", "preview_sweep", "road_mode",
                   "speed_sweep"),
    "model.linear": ("Lin", "StateSpace"),
    "model.modal": ("Mode", "modes"),
    "model.models": ("fully_active", "passive", "plant", "slow_active"),
    "model.params": ("Bump", "InputError", "Road", "Vehicle", "Weights", "load_bump", "load_road", "load_vehicle", "load_weights"),
    "model.readings": ("Readings",),
    "model.road": ("EXACT", "INDEPENDENT", "PAPER_PADE_ORDER", "RoadMode", "pade_road", "road_psds"),
    "analysis.simulate": ("bump_response",),
    "analysis.psd": ("Spectra", "spectra", "system_loop"),
    "control.synthesis": ("Design", "SynthesisError", "design"),
    "model.systems": ("System", "load_systems"),
}
_WHERE = {name: module for module, names in _EXPORTS.items() for name in names}


def _version() -> str:
    """The installed distribution's version (pyproject.toml), the one source of it."""
    from importlib import metadata  # on first use: importlib.metadata costs every rule job 0.04 s

    try:
        return metadata.version("halfcar")
    except metadata.PackageNotFoundError:  # a checkout used without installing it
        return "unknown"


def __getattr__(name):
    if name == "__version__":
        globals()[name] = value = _version()
        return value
    if name in _WHERE:
        value = getattr(_importlib.import_module(f".{_WHERE[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'halfcar' has no attribute {name!r}")


def __dir__():
    # The public names only: the entry points and what resolves on use (not this module's own helpers).
    return sorted(set(_WHERE) | {"__version__"})


# What `help(halfcar)` documents and `from halfcar import *` gives: the main entry points (the rest resolve on use).
__all__ = ["Case", "spectra", "design", "evaluate"]
