"""What a planner can do wrong, in words: the engine ends the episode with one of these reasons.

Planners are often students' code. Whatever they do (raise, exit, answer nonsense, hang, eat
memory) must end their own episode with a reason a student can act on, never the program. The
answer check lives here so that the engine and a planner's worker process read answers the
same way.
"""

from __future__ import annotations

import traceback

import numpy as np

from planners.errors import InterceptError
from planners.maps.grid import Cell

NOT_A_CELL = "not a cell (x, y) of two integers"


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

    As strict as the course's own loop, which indexes the map with the answer's two entries:
    two integers (Python or numpy: (1, 2), [1, 2], a numpy int array of shape (2,)); refuses
    None, floats (1.0 and 1.5 alike, inf, NaN), booleans, three values, a list of cells, text,
    and objects whose conversion raises.
    """
    try:
        if isinstance(value, np.ndarray):
            if value.shape != (2,) or value.dtype.kind not in "iu":
                raise ValueError(value)
            items = value.tolist()
        elif isinstance(value, tuple | list) and len(value) == 2:
            items = list(value)
        else:
            raise ValueError(value)
        if not all(_whole(item) for item in items):
            raise ValueError(value)
        return (int(items[0]), int(items[1]))
    except Exception:  # any conversion error of a foreign object means "not a cell"
        raise PlannerFault(f"planner answered {safe_repr(value)}, {NOT_A_CELL}") from None


def _whole(item: object) -> bool:
    return isinstance(item, int | np.integer) and not isinstance(item, bool | np.bool_)


def at_move(reason: str, number: int) -> str:
    """An answer fault's reason with the move it happened at, so a student finds the call."""
    return f"{reason} at move {number}" if NOT_A_CELL in reason else reason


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
    if isinstance(error, ModuleNotFoundError):
        return (f"planner imports {error.name!r}, which is not installed here: a dependency of "
                "the submission, not of Intercept")
    try:
        text = str(error)
    except Exception:
        text = "<unprintable>"
    return f"planner raised {type(error).__name__}: {text}"
