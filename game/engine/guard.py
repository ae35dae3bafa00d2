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
from planners.protocol import Planner
from planners.registry import create_planner, is_builtin

DEFAULT_TIME_LIMIT = 60.0  # seconds for one move; map7 with A* takes about 15
DEFAULT_MEMORY_MB = 4096  # address space of a plug-in's worker


@dataclass(frozen=True)
class Limits:
    """How long one planning call may take and how much memory a plug-in's worker may map."""

    seconds: float | None = DEFAULT_TIME_LIMIT
    memory_mb: int | None = DEFAULT_MEMORY_MB


#: The front ends' limits: a window must not wait a minute for one move.
UI_LIMITS = Limits(seconds=UI_TIME_LIMIT)


def start_planner(spec: str, params: dict[str, Any] | None = None, limits: Limits = Limits(),
                  isolate: bool | None = None) -> Planner:
    """The planner ``spec``: in-process if built in, else in a worker (``isolate`` forces it).

    Raises PlannerError (one line) if it cannot be built.
    """
    params = dict(params or {})
    if isolate is None:
        isolate = not is_builtin(spec)
    if not isolate:
        return create_planner(spec, **params)
    from game.engine.process_planner import ProcessPlanner

    return ProcessPlanner(spec, params, limits.seconds, limits.memory_mb)


def planner_factory(limits: Limits = Limits()) -> Callable[..., Planner]:
    """``make_planner(spec, **params)`` for the engine's session: built-ins in-process, the
    rest in a worker with these limits."""

    def make_planner(spec: str, **params: Any) -> Planner:
        return start_planner(spec, params, limits)

    return make_planner
