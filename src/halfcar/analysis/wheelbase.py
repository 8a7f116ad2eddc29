"""Beyond the paper: how much of the wheelbase preview the Padé delay model throws away.

The Padé-order study designs a system's Padé wheelbase preview with delay
models of order 1 to 6 (well-conditioned cascades of all-pass sections,
:func:`halfcar.model.road.pade_block`) and evaluates each on the exact-delay road,
beside the exact-delay design of the same family (``wheelbase: exact``), which
is what the Padé designs tend to as the order grows: with the delay known
exactly, the rear noise is known from the front road over ``tau`` and the
optimal law previews it (:meth:`halfcar.model.systems.System.preview_windows`).
"""

from __future__ import annotations

from typing import Iterable, Mapping

import pandas as pd

from ..model.case import OperatingPoint
from ..model.criteria import CRITERIA
from .evaluation import evaluate, improvement_pct
from .moments import lq_cost
from ..control.synthesis import design
from ..model.road import EXACT
from ..model.systems import System, find

ROAD = "exact"  # the evaluation mode of the study: the exact-delay road


def pade_order_table(point: OperatingPoint, systems: Mapping[str, System], orders: Iterable[int]) -> pd.DataFrame:
    """RMS, improvement over passive and LQ cost on the exact road of each Padé design (no look-ahead) by order,
    and of the exact-delay design of the same family (``kind`` exact, ``pade_order`` 0)."""
    passive = evaluate(systems["passive"], point, modes=(ROAD,))[ROAD].rms
    rows = []
    for base in systems.values():
        if base.wheelbase != "pade" or base.look_ahead:
            continue
        exact = find(systems, plant=base.plant, wheelbase="exact", look_ahead=False)
        variants = [(base.replace(id=f"{base.id}_p{n}", label=f"{base.label} (Padé {n})", pade_order=int(n)), "pade", int(n))
                    for n in orders]
        for s, kind, order in variants + [(exact, "exact", 0)]:
            d = design(s, point)
            rms = evaluate(s, point, 0.0, (ROAD,), d)[ROAD].rms
            impr = improvement_pct(rms, passive)
            rows.append({"system": base.id, "plant": base.plant, "kind": kind, "pade_order": order, "design": s.id,
                         **{c: rms[c] for c in CRITERIA}, **{f"{c}_impr_pct": impr[c] for c in CRITERIA},
                         "lq_cost": lq_cost(point, EXACT, d), "states": d.model.n})
    return pd.DataFrame(rows)
