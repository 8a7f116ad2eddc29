"""Modal analysis of the passive car (paper Table 4).

Modes are named by their shape, not by where their frequency sorts: for each
oscillatory eigenvalue pair the kinetic-energy share of each degree of freedom
(heave, pitch, front wheel, rear wheel) is computed from the eigenvector, and
modes are matched to degrees of freedom by the assignment that maximises the
total share (Hungarian algorithm), so two modes can never get the same name.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .linear import StateSpace
from .params import Vehicle

# mode name -> (position state, inertia attribute of Vehicle)
MODE_DOFS = {
    "body_heave": ("x", "m"),
    "body_pitch": ("theta", "I"),
    "front_wheel_hop": ("x1", "m1"),
    "rear_wheel_hop": ("x2", "m2"),
}


@dataclass(frozen=True)
class Mode:
    """One mode: eigenvalue (1/s), natural frequency (rad/s), damping ratio, energy shares."""

    name: str
    eigenvalue: complex
    wn_rad_s: float
    zeta: float
    energy_share: dict

    @property
    def wn_hz(self) -> float:
        return self.wn_rad_s / (2.0 * np.pi)


def modes(model: StateSpace, vehicle: Vehicle) -> list[Mode]:
    """The four oscillatory modes of a rigid-body model, in :data:`MODE_DOFS` order."""
    lam, V = np.linalg.eig(model.A)
    upper = [i for i in range(lam.size) if lam[i].imag > 0]
    if len(upper) != len(MODE_DOFS):
        raise ValueError(f"expected {len(MODE_DOFS)} oscillatory modes, found {len(upper)}")
    names = list(MODE_DOFS)
    inertia = np.array([getattr(vehicle, MODE_DOFS[n][1]) for n in names])
    rows = [model.index(MODE_DOFS[n][0]) for n in names]
    shares = []
    for i in upper:
        # Velocity amplitude of each dof is |lambda| * |position amplitude|; the common
        # factor cancels in the share.
        energy = inertia * np.abs(V[rows, i]) ** 2
        shares.append(energy / energy.sum())
    shares = np.array(shares)  # (mode index, dof)
    from scipy.optimize import linear_sum_assignment  # here: scipy.optimize costs every importer 0.1 s

    mode_idx, dof_idx = linear_sum_assignment(-shares)
    out = {}
    for mi, di in zip(mode_idx, dof_idx):
        ev = lam[upper[mi]]
        wn = abs(ev)
        out[names[di]] = Mode(names[di], complex(ev), float(wn), float(-ev.real / wn), dict(zip(names, shares[mi].tolist())))
    return [out[n] for n in names]
