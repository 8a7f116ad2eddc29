"""halfcar: a replication of "Preview Control of Slow-active Suspension Systems".

The public API, in the order a study uses it::

    import halfcar as hc

    car = hc.load_vehicle("data/paper/vehicle.yaml")     # Table 1, SI units
    road = hc.load_road("data/paper/road.yaml")          # Table 2
    weights = hc.load_weights("data/paper/weights.yaml") # Table 6, per family

    model = hc.passive(car)                # also hc.slow_active(car), hc.fully_active(car)
    modes = hc.modes(model, car)           # named by mode shape (Table 4)

    omega = hc.frequency_grid((0.1, 30.0), 4000)         # rad/s
    passive = hc.spectra(car, road, 20.0, omega, "exact")
    passive.rms                            # {"FTD": m, "RTD": m, "FSD": m, "RSD": m, "HPA": g}

    d = hc.design("sa_ic_cr_la", car, road, weights, speed=20.0, preview_time=0.2)
    active = hc.evaluate("sa_ic_cr_la", car, road, weights, 20.0, omega, "exact", preview_time=0.2)

Units: SI throughout (m, s, kg, N, rad); frequencies in rad/s unless a name
says ``_hz``; accelerations reported in g.
"""

import importlib

# Names resolve on first use (PEP 562): a rule script that needs only part of
# the package does not pay for importing all of it.
_EXPORTS = {
    "evaluation": ("EVALUATION_MODES", "evaluate", "improvement_pct", "preview_sweep", "rms_table", "speed_sweep"),
    "frequency": ("CRITERIA", "ROAD_MODES", "frequency_grid", "lyapunov_rms", "spectra"),
    "linear": ("Lin", "StateSpace"),
    "modal": ("Mode", "modes"),
    "models": ("fully_active", "passive", "plant", "slow_active"),
    "params": ("Bump", "InputError", "Road", "Vehicle", "Weights", "load_bump", "load_road", "load_vehicle", "load_weights"),
    "readings": ("Readings",),
    "simulate": ("bump_response",),
    "synthesis": ("Design", "SynthesisError", "design"),
    "systems": ("SYSTEMS", "System"),
}
_WHERE = {name: module for module, names in _EXPORTS.items() for name in names}


def __getattr__(name):
    if name in _WHERE:
        value = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'halfcar' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_WHERE))


__version__ = "0.1.0"

__all__ = sorted(_WHERE)
