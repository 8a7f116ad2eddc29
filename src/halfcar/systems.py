"""The suspension systems compared in the paper (section 4)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class System:
    """A suspension system: its plant, and which preview it uses.

    ``cr``: wheelbase preview (front-rear correlation through the Padé delay
    model, section 2.7); ``la``: look-ahead preview (section 3.2).
    """

    id: str
    plant: str
    cr: bool = False
    la: bool = False

    @property
    def controlled(self) -> bool:
        return self.plant != "passive"

    @property
    def label(self) -> str:
        if not self.controlled:
            return "Passive"
        parts = ["SA" if self.plant == "slow_active" else "FA", "IC"]
        parts += ["Cr"] if self.cr else []
        parts += ["LA"] if self.la else []
        return "+".join(parts)


def _family(prefix: str, plant: str) -> list[System]:
    return [
        System(f"{prefix}_ic", plant),
        System(f"{prefix}_ic_cr", plant, cr=True),
        System(f"{prefix}_ic_la", plant, la=True),
        System(f"{prefix}_ic_cr_la", plant, cr=True, la=True),
    ]


SYSTEMS: dict[str, System] = {
    s.id: s for s in [System("passive", "passive"), *_family("sa", "slow_active"), *_family("fa", "fully_active")]
}


def get(system_id: str) -> System:
    try:
        return SYSTEMS[system_id]
    except KeyError:
        raise KeyError(f"unknown system {system_id!r}; known are {sorted(SYSTEMS)}") from None
