"""The one speed table of both front ends (their watch modes and a lesson's runs): how fast
play runs, in search events or whole moves per second."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Speed:
    """How fast play runs: so many search events, or whole moves, per second."""

    rate: float
    unit: str  # "event" or "move"

    @property
    def label(self) -> str:
        return f"{self.rate:g} {self.unit}s/s"


#: The one speed table of both front ends, slowest first: search events for watching a search
#: grow, then whole moves for watching a chase on a big map.
SPEEDS = (
    *(Speed(rate, "event") for rate in (1, 2, 5, 10, 25, 50, 100, 250, 500, 1000, 2500, 5000,
                                         10000, 25000, 100000)),
    *(Speed(rate, "move") for rate in (2, 5, 10, 20, 50, 100)),
)
DEFAULT_SPEED = SPEEDS.index(Speed(500, "event"))
#: Slower for a class watching a projector.
PRESENT_SPEED = SPEEDS.index(Speed(10, "event"))
