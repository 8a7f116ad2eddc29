"""Named linear combinations and named state-space models.

Every matrix in the package is assembled from equations written over *names*
(``"x_dot"``, ``"xo1"``, ``"u1"``), never typed by index. A :class:`Lin` is a
linear combination of named signals; a model is a mapping from each state name
to the :class:`Lin` giving its time derivative. :func:`assemble` turns such a
mapping into the matrices ``A``, ``B`` and ``D`` of
``dx/dt = A x + B u + D w`` for chosen orders of states, inputs and
disturbances.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Mapping

import numpy as np


class Lin(dict):
    """A linear combination ``sum_k c_k * name_k`` of named signals.

    Supports ``+``, ``-``, multiplication by a scalar and :meth:`subs`
    (substitute a name by another combination). Zero coefficients are dropped
    so that two equal combinations compare equal.
    """

    @classmethod
    def of(cls, name: str, coef: float = 1.0) -> "Lin":
        return cls({name: float(coef)})

    def _clean(self) -> "Lin":
        return Lin({k: v for k, v in self.items() if v != 0.0})

    def __add__(self, other: "Lin") -> "Lin":
        out = Lin(self)
        for k, v in other.items():
            out[k] = out.get(k, 0.0) + v
        return out._clean()

    __radd__ = __add__

    def __neg__(self) -> "Lin":
        return Lin({k: -v for k, v in self.items()})

    def __sub__(self, other: "Lin") -> "Lin":
        return self + (-other)

    def __mul__(self, scalar: float) -> "Lin":
        return Lin({k: v * float(scalar) for k, v in self.items()})._clean()

    __rmul__ = __mul__

    def __truediv__(self, scalar: float) -> "Lin":
        return self * (1.0 / float(scalar))

    def subs(self, name: str, replacement: "Lin") -> "Lin":
        """Replace ``name`` by ``replacement`` (e.g. an input by its feedback law)."""
        if name not in self:
            return Lin(self)
        coef = self[name]
        rest = Lin({k: v for k, v in self.items() if k != name})
        return rest + replacement * coef

    def names(self) -> set[str]:
        return set(self)

    def vector(self, basis: Iterable[str]) -> np.ndarray:
        """Coefficients on ``basis``; names outside ``basis`` are ignored."""
        return np.array([self.get(name, 0.0) for name in basis], dtype=float)


@dataclass(frozen=True)
class StateSpace:
    """``dx/dt = A x + B u + D w`` with named states, inputs and disturbances.

    ``signals`` holds named outputs (each a :class:`Lin` over states, inputs and
    disturbances), so a criterion such as the front tyre deflection is looked
    up by name, not by row number.
    """

    A: np.ndarray
    B: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    disturbances: tuple[str, ...]
    rates: Mapping[str, Lin] = field(repr=False)
    signals: Mapping[str, Lin] = field(default_factory=dict, repr=False)
    # The rows of the signals asked for, by name (a signal's rows do not change: the matrices are the model's).
    _rows: dict = field(default_factory=dict, repr=False, compare=False)

    def frozen(self) -> "StateSpace":
        """This model with read-only matrices: safe to share (a cached model cannot be changed by a caller)."""
        for array in (self.A, self.B, self.D):
            array.setflags(write=False)
        return self

    @property
    def n(self) -> int:
        return len(self.states)

    def index(self, state: str) -> int:
        return self.states.index(state)

    def output(self, name_or_lin: str | Lin) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Row vectors ``(c_x, c_u, c_w)`` of a named signal or a combination.

        Raises ``KeyError`` if the combination refers to a name the model does
        not have: a signal silently dropping a term would be a wrong result.
        """
        named = isinstance(name_or_lin, str)
        if named and name_or_lin in self._rows:
            return self._rows[name_or_lin]
        lin = self.signals[name_or_lin] if named else name_or_lin
        known = set(self.states) | set(self.inputs) | set(self.disturbances)
        unknown = lin.names() - known
        if unknown:
            raise KeyError(f"signal refers to unknown names {sorted(unknown)}")
        rows = tuple(lin.vector(names) for names in (self.states, self.inputs, self.disturbances))
        for row in rows:
            row.setflags(write=False)
        if named:
            self._rows[name_or_lin] = rows
        return rows

    def output_matrices(self, names: Iterable[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        rows = [self.output(name) for name in names]
        return tuple(np.array([r[i] for r in rows]) for i in range(3))  # type: ignore[return-value]


def assemble(
    rates: Mapping[str, Lin],
    states: Iterable[str],
    inputs: Iterable[str],
    disturbances: Iterable[str],
    signals: Mapping[str, Lin] | None = None,
) -> StateSpace:
    """Build the matrices of ``dx/dt = A x + B u + D w`` from named rates.

    Every name used by a rate must be a state, an input or a disturbance;
    anything else is a modelling error and raises ``KeyError``.
    """
    states, inputs, disturbances = tuple(states), tuple(inputs), tuple(disturbances)
    if set(rates) != set(states):
        missing, extra = set(states) - set(rates), set(rates) - set(states)
        raise KeyError(f"rates and states differ: missing {sorted(missing)}, extra {sorted(extra)}")
    known = set(states) | set(inputs) | set(disturbances)
    for state, lin in rates.items():
        unknown = lin.names() - known
        if unknown:
            raise KeyError(f"rate of {state!r} refers to unknown names {sorted(unknown)}")
    A = np.array([rates[s].vector(states) for s in states]).reshape(len(states), len(states))
    B = np.array([rates[s].vector(inputs) for s in states]).reshape(len(states), len(inputs))
    D = np.array([rates[s].vector(disturbances) for s in states]).reshape(len(states), len(disturbances))
    return StateSpace(A, B, D, states, inputs, disturbances, dict(rates), dict(signals or {}))
