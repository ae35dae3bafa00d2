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

import inspect
import os
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w

from planners.code_spec import code_file
from planners.course_rules import MOVE_LIMIT
from planners.errors import InterceptError, shown_path
from planners.maps.atomic import write_atomically
from planners.maps.files import MAX_BYTES, MapError, check_size, read_limited, read_map
from planners.maps.grid import Grid, GridError
from planners.maps.world import World, WorldError
from planners.targets import POLICIES, PolicyError, create_policy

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

    def overridden(
        self,
        robot: tuple[int, int] | None = None,
        target: tuple[int, int] | None = None,
        planner: str | None = None,
        params: dict[str, Any] | None = None,
        policy: str | None = None,
        seed: int | None = None,
        max_moves: int | None = None,
    ) -> Scenario:
        """The scenario with what a command line or a lesson step sets on top of it: other
        starts, another planner (its parameters start afresh), more parameters, another target
        policy (its settings start afresh), a seed, a move limit. None keeps a field."""
        scenario = self
        if robot is not None or target is not None:
            scenario = replace(scenario, world=scenario.world.moved(robot, target))
        if planner is not None and planner != scenario.planner:
            scenario = scenario.with_planner(planner)
        if params:
            scenario = scenario.with_planner(scenario.planner,
                                             {**scenario.planner_params, **params})
        if policy is not None and policy != scenario.target_policy:
            scenario = replace(scenario, target_policy=policy, policy_params={})
        if seed is not None:
            scenario = replace(scenario, seed=seed)
        if max_moves is not None:
            scenario = replace(scenario, max_moves=max_moves)
        return scenario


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
    check_size(width, len(rows), source)
    picture = np.array([[c == "#" for c in row] for row in rows], dtype=bool)
    return picture[::-1].T.copy()


def format_inline_map(blocked: np.ndarray) -> str:
    picture = blocked.T[::-1]
    return "\n".join("".join("#" if b else "." for b in row) for row in picture) + "\n"


class CodeNotAllowed(ScenarioError):
    """The scenario names a planner file, and running it was not allowed.

    ``code`` is the file (resolved against the scenario's folder), so a front end can ask the
    user about exactly that file and load again with ``allow_code=True``.
    """

    def __init__(self, source: str, code: Path) -> None:
        super().__init__(
            f"{source}: [planner] name runs the Python file {code}; "
            "allow it only if you trust the file (--allow-code)"
        )
        self.code = code


_TABLES = {
    "map": {"path", "inline", "corner_cutting"},
    "robot": {"start"},
    "target": None,  # start, policy and the policy's own parameters
    "planner": None,  # name and the planner's own parameters
    "episode": {"clock", "seed", "max_moves"},
}


def _table(data: dict[str, Any], key: str, source: str, required: bool) -> dict[str, Any]:
    value = data.get(key)
    if value is None and not required:
        return {}
    if not isinstance(value, dict):
        found = f", got {value!r}" if key in data else " (it is missing)"
        raise ScenarioError(f"{source}: [{key}] must be a table{found}")
    known = _TABLES[key]
    if known is not None and set(value) - known:
        unknown = sorted(set(value) - known)[0]
        raise ScenarioError(f"{source}: [{key}] has no key {unknown!r} "
                            f"(it takes: {', '.join(sorted(known))})")
    return value


def _typed(table: dict[str, Any], table_name: str, key: str, kind: type, default: Any,
           source: str) -> Any:
    """``table[key]`` if it has exactly the type ``kind`` (no bool for int, no int for bool)."""
    value = table.get(key, default)
    ok = isinstance(value, kind) and not (kind is int and isinstance(value, bool))
    if not ok:
        raise ScenarioError(
            f"{source}: [{table_name}] {key} must be {_KIND_NAMES[kind]}, got {value!r}")
    return value


_KIND_NAMES = {bool: "true or false", int: "a whole number", str: "text"}


def _cell(table: dict[str, Any], key: str, source: str) -> tuple[int, int]:
    value = table.get("start")
    if (
        not isinstance(value, list)
        or len(value) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)
    ):
        raise ScenarioError(f"{source}: [{key}] start must be [x, y] with whole numbers")
    return (value[0], value[1])


def load_scenario(path: str | os.PathLike[str], allow_code: bool = False) -> Scenario:
    """Read a scenario file. A planner given as ``file.py:Class`` resolves against the
    scenario's folder and raises :class:`CodeNotAllowed` unless ``allow_code``: opening a
    scenario must never run code its author chose without the user saying so."""
    path = Path(path)
    data = read_limited(path, MAX_BYTES, ScenarioError)
    try:
        tables = tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: cannot read: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(f"{path}: not valid TOML: {error}") from None
    return scenario_from_dict(tables, path, allow_code)


def scenario_from_dict(data: dict[str, Any], path: Path, allow_code: bool = False) -> Scenario:
    source = shown_path(path)
    unknown = sorted(set(data) - set(_TABLES))
    if unknown:
        raise ScenarioError(f"{source}: unknown table [{unknown[0]}] "
                            f"(a scenario has {', '.join(f'[{t}]' for t in _TABLES)})")
    if not isinstance(data.get("map"), dict):
        raise ScenarioError(f"{source}: needs a [map] table with path or inline")
    map_table = _table(data, "map", source, required=True)
    map_path = None
    if "inline" in map_table:
        inline = _typed(map_table, "map", "inline", str, "", source)
        blocked = parse_inline_map(inline, f"{source} [map] inline")
    elif "path" in map_table:
        map_path = (path.parent / _typed(map_table, "map", "path", str, "", source)).resolve()
        try:
            blocked = read_map(map_path)
        except MapError as error:
            raise ScenarioError(f"{source}: [map] path: {error}") from None
    else:
        raise ScenarioError(f"{source}: [map] needs path or inline")
    corner_cutting = _typed(map_table, "map", "corner_cutting", bool, True, source)
    try:
        grid = Grid(blocked, corner_cutting=corner_cutting)
    except GridError as error:
        raise ScenarioError(f"{source}: [map] {error}") from None
    for key in ("robot", "target"):
        if not isinstance(data.get(key), dict):
            raise ScenarioError(f"{source}: needs a [{key}] table with start = [x, y]")
    robot_table = _table(data, "robot", source, required=True)
    try:
        robot = _cell(robot_table, "robot", source)
        world = World(grid, robot, _cell(data["target"], "target", source))
    except WorldError as error:
        raise ScenarioError(f"{source}: {error}") from None
    target = dict(data["target"])
    target.pop("start")
    policy = _typed(target, "target", "policy", str, "minimax", source)
    target.pop("policy", None)
    _check_policy(policy, target, source)
    planner = dict(_table(data, "planner", source, required=False))
    name = _typed(planner, "planner", "name", str, "limited-astar", source)
    planner.pop("name", None)
    name = _planner_spec(name, path, allow_code, source)
    episode = _table(data, "episode", source, required=False)
    clock = _typed(episode, "episode", "clock", str, "logical", source)
    if clock not in CLOCKS:
        raise ScenarioError(f"{source}: [episode] clock must be logical or realtime, got {clock!r}")
    max_moves = _typed(episode, "episode", "max_moves", int, MOVE_LIMIT, source)
    if max_moves < 1:
        raise ScenarioError(f"{source}: [episode] max_moves must be at least 1, got {max_moves}")
    seed = _typed(episode, "episode", "seed", int, 0, source)
    if seed < 0:
        raise ScenarioError(f"{source}: [episode] seed must be 0 or more, got {seed}")
    return Scenario(
        world=world,
        planner=name,
        planner_params=planner,
        target_policy=policy,
        policy_params=target,
        clock=clock,
        seed=seed,
        max_moves=max_moves,
        map_path=map_path,
    )


def _check_policy(name: str, params: dict[str, Any], source: str) -> None:
    """Build the target policy once, so a bad name or parameter is reported with the file."""
    if name in POLICIES:
        takes = [p.name for p in inspect.signature(POLICIES[name]).parameters.values()
                 if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
        unknown = sorted(set(params) - set(takes))
        if unknown:
            raise ScenarioError(
                f"{source}: [target] has no key {unknown[0]!r} "
                f"(it takes start, policy{''.join(', ' + p for p in takes)})")
    try:
        create_policy(name, **params)
    except PolicyError as error:
        raise ScenarioError(f"{source}: [target] {error}") from None


def _planner_spec(name: str, path: Path, allow_code: bool, source: str) -> str:
    """A registry name unchanged; a file spec resolved against the scenario's folder, and
    refused unless running code was allowed."""
    code = code_file(name)
    if code is None:
        return name
    code = (path.parent / code).resolve()
    if not allow_code:
        raise CodeNotAllowed(source, code)
    return f"{code}:{name.rpartition(':')[2]}"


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
        "planner": {"name": _relative_spec(scenario.planner, base), **scenario.planner_params},
        "episode": {"clock": scenario.clock, "seed": scenario.seed,
                    "max_moves": scenario.max_moves},
    }


def _relative_spec(spec: str, base: Path) -> str:
    """A planner file relative to the scenario's folder, as the loader resolves it."""
    code = code_file(spec)
    if code is None:
        return spec
    return f"{os.path.relpath(code.resolve(), base)}:{spec.rpartition(':')[2]}"


def save_scenario(
    scenario: Scenario, path: str | os.PathLike[str], inline: bool | None = None
) -> None:
    """Write the scenario atomically."""
    path = Path(path)
    tables = scenario_to_dict(scenario, path.resolve().parent, inline)
    write_atomically(path, tomli_w.dumps(tables).encode("utf-8"))
