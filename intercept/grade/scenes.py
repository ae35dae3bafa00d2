"""The scenes a class is graded on: a scenes file, or a suite (the course's ten by default,
random start pairs with a seed for hidden ones), each with the hash of its content.

A scenes file is TOML, one ``[[scene]]`` table per scene::

    [[scene]]
    name = "hidden-1"          # optional: scene1, scene2, ... by default
    map = "maps/a.txt.gz"      # any map format Intercept reads, relative to this file
    robot = [0, 2]
    target = [5, 3]

The grader reads the maps; submissions get the grid, never the file or its path.
"""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from intercept.suites import BenchScene, SuiteError
from planners.maps.files import MAX_BYTES, read_limited, read_map
from planners.maps.grid import Cell, Grid

#: The one course scene the default leaves out: a 5000 x 5000 map no oracle solves.
NOT_BY_DEFAULT = ("map7",)


@dataclass(frozen=True)
class GradeScene:
    """A scene's grid and starts, and ``digest``, the hash of exactly those."""

    name: str
    blocked: np.ndarray
    robot: Cell
    target: Cell
    digest: str

    @classmethod
    def of(cls, name: str, blocked: np.ndarray, robot: Cell, target: Cell) -> GradeScene:
        blocked = np.ascontiguousarray(blocked, dtype=bool)
        digest = hashlib.sha256(repr((blocked.shape, robot, target)).encode())
        digest.update(np.packbits(blocked).tobytes())
        return cls(name, blocked, robot, target, digest.hexdigest()[:16])

    def grid(self) -> Grid:
        return Grid(self.blocked)


def from_bench(scenes: list[BenchScene], named: bool) -> list[GradeScene]:
    """Suite scenes as grade scenes (map7 only if ``named``: it was asked for by name)."""
    chosen = [s for s in scenes if named or s.name not in NOT_BY_DEFAULT]
    return [GradeScene.of(s.name, s.world().grid.blocked, s.robot, s.target) for s in chosen]


def read_scene_file(path: Path) -> list[GradeScene]:
    """The scenes of a scenes file; a bad one is a SuiteError naming the file and scene."""
    try:
        text = read_limited(path, MAX_BYTES, SuiteError).decode("utf-8")
        tables = tomllib.loads(text).get("scene")
    except UnicodeDecodeError:
        raise SuiteError(f"{path}: not a scenes file: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as error:
        raise SuiteError(f"{path}: not a scenes file: {error}") from None
    if not isinstance(tables, list) or not tables:
        raise SuiteError(f"{path}: no [[scene]] tables")
    scenes = []
    for number, table in enumerate(tables, 1):
        where = f"{path}: scene {number}"
        if not isinstance(table, dict) or set(table) - {"name", "map", "robot", "target"}:
            raise SuiteError(f"{where}: keys are name, map, robot, target")
        name = str(table.get("name", f"scene{number}"))
        try:
            blocked = read_map(path.parent / str(table["map"]))
            robot, target = _cell(table["robot"]), _cell(table["target"])
        except KeyError as missing:
            raise SuiteError(f"{where}: missing {missing}") from None
        except ValueError as error:
            raise SuiteError(f"{where}: {error}") from None
        scenes.append(GradeScene.of(name, blocked, robot, target))
    names = [scene.name for scene in scenes]
    if len(set(names)) != len(names):
        raise SuiteError(f"{path}: scene names repeat")
    return scenes


def _cell(value: object) -> Cell:
    if (isinstance(value, list) and len(value) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        return (value[0], value[1])
    raise ValueError(f"a cell is [x, y], got {value!r}")
