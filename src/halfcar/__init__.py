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

from .evaluation import EVALUATION_MODES, evaluate, improvement_pct, preview_sweep, rms_table, speed_sweep
from .linear import Lin, StateSpace
from .modal import Mode, modes
from .models import fully_active, passive, plant, slow_active
from .params import Bump, InputError, Road, Vehicle, Weights, load_bump, load_road, load_vehicle, load_weights
from .readings import Readings
from .simulate import bump_response
from .spectra import CRITERIA, ROAD_MODES, frequency_grid, lyapunov_rms, spectra
from .synthesis import Design, SynthesisError, design
from .systems import SYSTEMS, System

__version__ = "0.1.0"

__all__ = [
    "Bump", "CRITERIA", "Design", "EVALUATION_MODES", "InputError", "Lin", "Mode", "ROAD_MODES", "Readings", "Road",
    "SYSTEMS", "StateSpace", "SynthesisError", "System", "Vehicle", "Weights", "bump_response", "design", "evaluate",
    "frequency_grid", "fully_active", "improvement_pct", "load_bump", "load_road", "load_vehicle", "load_weights",
    "lyapunov_rms", "modes", "passive", "plant", "preview_sweep", "rms_table", "slow_active", "spectra", "speed_sweep",
]
