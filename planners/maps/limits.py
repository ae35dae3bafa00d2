"""The one size limit of every grid, and the error of a map that cannot be used.

Every place that makes a grid from what a user gave (a map file of any format, a scenario's
inline map, ``--size``, the generators, an empty grid) asks :func:`check_size` first, before
anything of that size is allocated, so each refuses with the same one-line message.
"""

from __future__ import annotations

from planners.errors import InterceptError

#: The largest map: twice the course's map7 (5000 x 5000).
MAX_CELLS = 50_000_000


class MapError(InterceptError):
    """A map that cannot be read, written or made; the message is one line for the user."""


def check_size(width: int, height: int, source: str, at_least: bool = False) -> None:
    """Refuse an empty or oversized map before anything is allocated for it (``at_least``:
    the file was refused before all of it was read, so ``width`` may be more)."""
    if width < 1 or height < 1:
        raise MapError(f"{source}: a map needs at least one cell, got {width} x {height}")
    if width * height > MAX_CELLS:
        size = f"{'at least ' if at_least else ''}{width} x {height}"
        raise MapError(f"{source}: {size} is more than the {MAX_CELLS} cell limit")
