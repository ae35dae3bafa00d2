"""Headless runs a lesson quotes: one episode played to its end without a window, and what a
teacher may state about it (moves to catch, each search's expansions, whether the paper's
node limit ever bound, the cells visited and learned, the searches on a de-sized map).

A lesson names a run by changes to the step's scenario (``planner=rtaa n=100``); a value with
commas (``n=20,30,300``) asks for the same figure at each value, quoted as a list. Runs are
deterministic under the logical clock, so each is played once per process and cached.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from game.engine.lessons.format import LessonError
from game.engine.session import PlannerFactory, build_episode, build_planner
from planners.events import CoarsePath, OpenFull
from planners.maps.scenario import Scenario

#: The figures of a run a lesson can quote, by quantity name.
RUN_FIGURES = ("catch", "searches", "search_expansions", "total_expansions", "max_expansions",
               "full_searches", "run_visited", "run_learned", "coarse_searches")
#: Arguments that change the scenario itself rather than the planner's parameters.
SCENARIO_ARGS = ("planner", "policy", "max_moves", "clock")
#: Arguments that only shape how a figure is quoted.
QUOTING_ARGS = ("first",)
#: Figures that need each search's events (the others are read from the episode, so their
#: runs may use the compiled searches, which build no events).
NEED_EVENTS = ("full_searches", "coarse_searches")


@dataclass(frozen=True)
class RunRecord:
    """What one headless episode did. ``expansions`` holds one entry per planning call that
    expanded anything (a move along a path planned earlier expands nothing and is no search);
    ``full`` how many of those searches set the paper's flag Full; ``coarse`` how many searched
    the de-sized map (both None for a run that recorded no events)."""

    caught: bool
    moves: int
    expansions: tuple[int, ...]
    visited: int
    learned: int
    full: int | None = None
    coarse: int | None = None

    def figure(self, name: str, first: int | None = None) -> int | str:
        if name == "catch":
            return self.moves if self.caught else "never"
        if name == "search_expansions":
            shown = self.expansions if first is None else self.expansions[:first]
            return ", ".join(str(e) for e in shown)
        return {"searches": len(self.expansions), "total_expansions": sum(self.expansions),
                "max_expansions": max(self.expansions, default=0),
                "full_searches": self.full, "run_visited": self.visited,
                "run_learned": self.learned, "coarse_searches": self.coarse}[name]


def variant(scenario: Scenario, args: dict[str, str]) -> Scenario:
    """The step's scenario with a quantity's changes: ``planner`` (its parameters start
    afresh), ``policy``, ``max_moves``, ``clock`` and any planner parameter."""
    planner = args.get("planner", scenario.planner)
    params: dict[str, Any] = dict(scenario.planner_params) if planner == scenario.planner else {}
    params.update({k: v for k, v in args.items()
                   if k not in SCENARIO_ARGS and k not in QUOTING_ARGS})
    policy = args.get("policy", scenario.target_policy)
    policy_params = scenario.policy_params if policy == scenario.target_policy else {}
    return replace(scenario, planner=planner, planner_params=params, target_policy=policy,
                   policy_params=policy_params,
                   max_moves=int(args.get("max_moves", scenario.max_moves)),
                   clock=args.get("clock", scenario.clock))


def record_run(scenario: Scenario, make_planner: PlannerFactory, events: bool) -> RunRecord:
    """Play the scenario to its end; ``events``: record each planning call's events."""
    episode = build_episode(scenario, planner=build_planner(scenario, make_planner),
                            rewindable=False)
    expansions: list[int] = []
    full = coarse = 0
    while not episode.finished:
        pending = episode.begin(record=events)
        shown = pending.step(None)
        if pending.expansions:
            expansions.append(pending.expansions)
            full += any(isinstance(event, OpenFull) for event in shown)
            coarse += any(isinstance(event, CoarsePath) for event in shown)
        episode.commit()
    assert episode.ending is not None
    return RunRecord(episode.ending.caught, episode.moves, tuple(expansions),
                     len(set(episode.trail("robot"))), len(episode.planner.learned_heuristic()),
                     full if events else None, coarse if events else None)


def run_key(scenario: Scenario, make_planner: PlannerFactory, events: bool) -> tuple[Any, ...]:
    """What makes two runs the same run, for the cache."""
    return ("run", events, make_planner, scenario.world, scenario.planner,
            repr(sorted(scenario.planner_params.items())), scenario.target_policy,
            repr(sorted(scenario.policy_params.items())), scenario.clock, scenario.seed,
            scenario.max_moves)


def each_value(args: dict[str, str]) -> list[dict[str, str]]:
    """One set of arguments per value of the one argument given as a list (``n=10,30``)."""
    listed = [key for key, value in args.items() if "," in value]
    if len(listed) > 1:
        raise LessonError(f"only one argument may list values, not {', '.join(listed)}")
    if not listed:
        return [args]
    key = listed[0]
    return [{**args, key: value} for value in args[key].split(",")]
