"""What a planner can do wrong, in words: the engine ends the episode with one of these reasons.

Planners are often students' code. Whatever they do (raise, exit, answer nonsense, hang, eat
memory) must end their own episode with a reason a student can act on, never the program. The
answer check lives here so that the engine and a planner's worker process read answers the
same way.
"""

from __future__ import annotations

import math
import traceback

from planners.errors import InterceptError
from planners.maps.grid import Cell


class PlannerFault(InterceptError):
    """A planner that misbehaved; the message is the episode's ending, ``traceback`` where
    the planner's code raised (in its worker process), if it did."""

    def __init__(self, reason: str, traceback: str | None = None) -> None:
        super().__init__(reason)
        self.traceback = traceback


def safe_repr(value: object) -> str:
    """``repr`` of a planner's object, short, and safe even when its ``__repr__`` raises."""
    try:
        text = repr(value)
    except Exception:  # the planner's own __repr__ may be broken too
        return f"<{type(value).__name__} object>"
    return text if len(text) <= 60 else text[:57] + "..."


def answer_cell(value: object) -> Cell:
    """The planner's answer as an (x, y) tuple of ints, or a PlannerFault saying what it was.

    Accepts anything with two whole finite numbers ((1, 2), [1, 2], numpy arrays and ints,
    2.0); refuses None, (inf, y), NaN, 1.5, three values, and objects whose conversion raises.
    """
    try:
        x, y = value  # type: ignore[misc]
        cell = []
        for coordinate in (x, y):
            number = float(coordinate)
            if not math.isfinite(number) or number != int(number):
                raise ValueError(coordinate)
            cell.append(int(number))
        return (cell[0], cell[1])
    except Exception:  # any conversion error of a foreign object means "not a cell"
        raise PlannerFault(f"planner answered {safe_repr(value)}, not a cell (x, y)") from None


def planner_fault(error: BaseException) -> tuple[str, str | None]:
    """The one-line reason for an exception out of planner code, and its traceback (shown by
    ``--debug``, so a student can find the bug); call it inside the ``except``."""
    if isinstance(error, PlannerFault):
        return str(error), error.traceback
    return exception_reason(error), traceback.format_exc()


def exception_reason(error: BaseException) -> str:
    """The ending for a planner that raised (or called sys.exit, or ran out of memory). The
    project's own errors (a fault seen by the worker's guard, the oracle giving up, a plug-in
    that cannot be built) already say it in one line."""
    if isinstance(error, InterceptError):
        return str(error)
    if isinstance(error, SystemExit):
        return f"planner tried to end the program (sys.exit({safe_repr(error.code)}))"
    if isinstance(error, MemoryError):
        return "planner ran out of memory"
    try:
        text = str(error)
    except Exception:
        text = "<unprintable>"
    return f"planner raised {type(error).__name__}: {text}"
