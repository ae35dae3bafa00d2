"""Scenario files (TOML): a map, the two starts, the target's policy and the planner's settings.

    [map]
    path = "maps/arena.txt"        # relative to the scenario file; or inline = '''...'''
    corner_cutting = true
    [robot]
    start = [0, 2]
    [target]
    start = [5, 3]
    policy = "minimax"             # any of planners.targets.POLICIES
    [planner]
    name = "limited-astar"         # every other key is a planner parameter
    n = 300
    [episode]
    clock = "logical"
    seed = 0
    max_moves = 20000              # the course's move limit

An inline map is drawn as it looks on screen: one line per row from the top (largest y) down,
``#`` for an obstacle and ``.`` for a free cell.
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w

from planners.course_rules import MOVE_LIMIT
from planners.errors import InterceptError
from planners.maps.atomic import write_atomically
from planners.maps.files import MapError, read_map
from planners.maps.grid import Grid
from planners.maps.world import World, WorldError

CLOCKS = ("logical", "realtime")


class ScenarioError(InterceptError):
    """A scenario file that cannot be used; the message is one line for the user."""


@dataclass(frozen=True)
class Scenario:
    """Everything an episode is built from. A value: change it with ``dataclasses.replace``
    (or :meth:`with_planner`), never in place, so whoever holds one sees it stay as it was."""

    world: World
    planner: str = "limited-astar"
    planner_params: dict[str, Any] = field(default_factory=dict)
    target_policy: str = "minimax"
    policy_params: dict[str, Any] = field(default_factory=dict)
    clock: str = "logical"
    seed: int = 0
    max_moves: int = MOVE_LIMIT
    map_path: Path | None = None  # where the map came from, if a file

    def __post_init__(self) -> None:
        # Own copies of the parameter tables: a caller's dict changed later changes nothing here.
        object.__setattr__(self, "planner_params", dict(self.planner_params))
        object.__setattr__(self, "policy_params", dict(self.policy_params))

    def with_planner(self, name: str, params: dict[str, Any] | None = None) -> Scenario:
        """Another planner; its parameters start from ``params`` (none: its defaults)."""
        return replace(self, planner=name, planner_params=dict(params or {}))


def parse_inline_map(text: str, source: str = "<inline map>") -> np.ndarray:
    """``#``/``.`` rows, top row first, into an obstacle array indexed [x, y]."""
    rows = [line.strip() for line in text.strip("\n").splitlines() if line.strip()]
    if not rows:
        raise MapError(f"{source}: empty inline map")
    width = len(rows[0])
    for number, row in enumerate(rows, start=1):
        if len(row) != width:
            raise MapError(f"{source}: row {number} has {len(row)} cells, expected {width}")
        if set(row) - set("#."):
            bad = sorted(set(row) - set("#."))[0]
            raise MapError(f"{source}: row {number} has {bad!r}; use '#' or '.'")
    picture = np.array([[c == "#" for c in row] for row in rows], dtype=bool)
    return picture[::-1].T.copy()


def format_inline_map(blocked: np.ndarray) -> str:
    picture = blocked.T[::-1]
    return "\n".join("".join("#" if b else "." for b in row) for row in picture) + "\n"


def _cell(table: dict[str, Any], key: str, source: str) -> tuple[int, int]:
    value = table.get("start")
    if (
        not isinstance(value, list)
        or len(value) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)
    ):
        raise ScenarioError(f"{source}: [{key}] start must be [x, y] with whole numbers")
    return (value[0], value[1])


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ScenarioError(f"{path}: cannot read: {error}") from None
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(f"{path}: not valid TOML: {error}") from None
    return scenario_from_dict(data, path)


def scenario_from_dict(data: dict[str, Any], path: Path) -> Scenario:
    source = str(path)
    map_table = data.get("map")
    if not isinstance(map_table, dict):
        raise ScenarioError(f"{source}: needs a [map] table with path or inline")
    map_path = None
    if "inline" in map_table:
        blocked = parse_inline_map(str(map_table["inline"]), f"{source} [map] inline")
    elif "path" in map_table:
        map_path = (path.parent / str(map_table["path"])).resolve()
        blocked = read_map(map_path)
    else:
        raise ScenarioError(f"{source}: [map] needs path or inline")
    grid = Grid(blocked, corner_cutting=bool(map_table.get("corner_cutting", True)))
    for key in ("robot", "target"):
        if not isinstance(data.get(key), dict):
            raise ScenarioError(f"{source}: needs a [{key}] table with start = [x, y]")
    try:
        robot = _cell(data["robot"], "robot", source)
        world = World(grid, robot, _cell(data["target"], "target", source))
    except WorldError as error:
        raise ScenarioError(f"{source}: {error}") from None
    target = dict(data["target"])
    target.pop("start")
    planner = dict(data.get("planner", {}))
    episode = data.get("episode", {})
    clock = str(episode.get("clock", "logical"))
    if clock not in CLOCKS:
        raise ScenarioError(f"{source}: [episode] clock must be logical or realtime, got {clock!r}")
    return Scenario(
        world=world,
        planner=str(planner.pop("name", "limited-astar")),
        planner_params=planner,
        target_policy=str(target.pop("policy", "minimax")),
        policy_params=target,
        clock=clock,
        seed=int(episode.get("seed", 0)),
        max_moves=int(episode.get("max_moves", MOVE_LIMIT)),
        map_path=map_path,
    )


def scenario_to_dict(scenario: Scenario, base: Path, inline: bool | None = None) -> dict[str, Any]:
    """The TOML tables; the map is referenced by path when it has one (unless ``inline``)."""
    world = scenario.world
    use_inline = inline if inline is not None else scenario.map_path is None
    if use_inline:
        map_table: dict[str, Any] = {"inline": format_inline_map(world.grid.blocked)}
    else:
        assert scenario.map_path is not None
        map_table = {"path": os.path.relpath(scenario.map_path, base)}
    map_table["corner_cutting"] = world.grid.corner_cutting
    return {
        "map": map_table,
        "robot": {"start": list(world.robot)},
        "target": {"start": list(world.target), "policy": scenario.target_policy,
                   **scenario.policy_params},
        "planner": {"name": scenario.planner, **scenario.planner_params},
        "episode": {"clock": scenario.clock, "seed": scenario.seed,
                    "max_moves": scenario.max_moves},
    }


def save_scenario(
    scenario: Scenario, path: str | os.PathLike[str], inline: bool | None = None
) -> None:
    """Write the scenario atomically."""
    path = Path(path)
    tables = scenario_to_dict(scenario, path.resolve().parent, inline)
    write_atomically(path, tomli_w.dumps(tables).encode("utf-8"))
