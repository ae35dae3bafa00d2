"""A step's world: the scenario its settings describe, on top of the previous step's.

Paths are relative to the lesson file, as a scenario's map path is relative to the scenario,
so a lesson folder can be copied with its maps.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from game.engine.lessons.format import LessonError, WorldSettings
from planners.errors import InterceptError
from planners.maps.builtin import BUILTIN_WORLDS, builtin_scenario
from planners.maps.files import read_map
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario, load_scenario
from planners.maps.world import World


class WorldMissing(InterceptError):
    """A step's map or scenario file is absent (the course maps live outside a clone)."""


def build_scenario(settings: WorldSettings, previous: Scenario | None, base: Path) -> Scenario:
    """The scenario of a step: a new world from a file or a built-in, or the previous one,
    with the step's starts, planner, parameters, policy, seed and move limit applied."""
    if settings.scenario is not None:
        scenario = load_scenario(_existing(base / settings.scenario))
    elif settings.map is not None:
        path = _existing(base / settings.map)
        assert settings.robot is not None and settings.target is not None
        world = World(Grid(read_map(path)), settings.robot, settings.target)
        scenario = Scenario(world=world, map_path=path.resolve())
    elif settings.builtin is not None:
        if settings.builtin not in BUILTIN_WORLDS:
            raise LessonError(f"unknown built-in world {settings.builtin!r}; "
                              f"choose one of {', '.join(BUILTIN_WORLDS)}")
        scenario = builtin_scenario(settings.builtin)
    elif previous is not None:
        scenario = previous
    else:
        scenario = builtin_scenario()
    moved = settings.map is None  # a map of the step's own already has the step's starts
    scenario = scenario.overridden(
        robot=settings.robot if moved else None, target=settings.target if moved else None,
        planner=settings.planner, params=settings.params, policy=settings.policy,
        seed=settings.seed, max_moves=settings.max_moves)
    return scenario if settings.clock is None else replace(scenario, clock=settings.clock)


def _existing(path: Path) -> Path:
    if not path.exists():
        raise WorldMissing(f"{path} is absent")
    return path
