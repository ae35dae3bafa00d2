"""Which planners run where, and the limits of one planning call.

The project's own planners run in-process: they are trusted, and a worker process would add a
pipe round trip to every move (see benchmarks/worker_overhead.py for the measured cost).
Everything else (a ``file.py:Class`` or an installed plug-in) runs in a
:class:`~game.engine.process_planner.ProcessPlanner`, which can be stopped past the time limit
and cannot end, print over or corrupt the program that runs it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from game.engine.episode import UI_TIME_LIMIT
from planners.code_spec import code_file
from planners.errors import InterceptError
from planners.protocol import Planner
from planners.registry import PlannerInfo, class_info, create_planner, is_builtin, planner_class

DEFAULT_TIME_LIMIT = 60.0  # seconds for one move; map7 with A* takes about 15
DEFAULT_MEMORY_MB = 4096  # address space of a plug-in's worker
MAX_SECONDS = 7 * 24 * 3600.0  # a week: far beyond any move, and a wait every OS call takes
MAX_MEMORY_MB = 1 << 24  # 16 TB: fits the operating system's limit in bytes


class LimitError(InterceptError):
    """A time or memory limit that no worker could keep."""


@dataclass(frozen=True)
class Limits:
    """How long one planning call may take and how much memory a plug-in's worker may map."""

    seconds: float | None = DEFAULT_TIME_LIMIT
    memory_mb: int | None = DEFAULT_MEMORY_MB

    def __post_init__(self) -> None:
        if self.seconds is not None and not 0 <= self.seconds <= MAX_SECONDS:
            raise LimitError(f"a time limit is 0 to {MAX_SECONDS:g} s (a week), "
                             f"got {self.seconds:g}")
        if self.memory_mb is not None and not 0 < self.memory_mb <= MAX_MEMORY_MB:
            raise LimitError(f"a memory limit is 1 to {MAX_MEMORY_MB} MB, got {self.memory_mb}")


#: The front ends' limits: a window must not wait a minute for one move.
UI_LIMITS = Limits(seconds=UI_TIME_LIMIT)


def move_time_limit(planner: Planner, seconds: float | None) -> float | None:
    """The time limit of one move in a front end: a plug-in (students' code, in a worker)
    gets ``seconds``; a built-in planner the user chose runs to the end of its search, its
    progress shown, stopped by Esc (A* on map7 takes longer than any sensible limit)."""
    from game.engine.process_planner import ProcessPlanner

    return seconds if isinstance(planner, ProcessPlanner) else None


def planner_factory(limits: Limits = Limits(),
                    isolate: bool | None = None) -> Callable[..., Planner]:
    """``make_planner(spec, **params)``, what a session, a bench run or a front end builds
    planners with: built-ins in-process (create_planner), anything else in a worker process
    with these limits (``isolate`` True puts built-ins there too, False keeps everything
    in-process). A planner that cannot be built raises PlannerError (one line)."""

    def make_planner(spec: str, **params: Any) -> Planner:
        in_worker = not is_builtin(spec) if isolate is None else isolate
        if not in_worker:
            return create_planner(spec, **params)
        from game.engine.process_planner import ProcessPlanner

        return ProcessPlanner(spec, params, limits.seconds, limits.memory_mb)

    return make_planner


# (spec, file modification time) -> what its worker said about it
_INFO: dict[tuple[str, int], PlannerInfo] = {}


def planner_info(spec: str, limits: Limits = Limits()) -> PlannerInfo:
    """What a front end shows of ``spec`` (name, summary, parameters): read from the class for a
    built-in, by a short-lived worker for anything else (remembered until the file changes), so
    looking at a student's planner never runs its code in the front end's process; its import
    gets the time limit of one move."""
    if is_builtin(spec):
        return class_info(planner_class(spec))
    from game.engine.process_planner import info_in_worker

    code = code_file(spec)
    key = (spec, code.stat().st_mtime_ns if code is not None and code.is_file() else 0)
    if key not in _INFO:
        _INFO[key] = info_in_worker(spec, limits.seconds, limits.memory_mb)
    return _INFO[key]
