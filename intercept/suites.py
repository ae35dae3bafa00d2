"""Benchmark scenes: the course's 11 (from SCENES.md), seeded random maps, Moving AI maps, and
random start pairs on all of them.

A :class:`BenchScene` is small and picklable (a map path or a generated array, two starts), so
worker processes load maps themselves. Nothing here prints.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from planners.distances import UNREACHED, Reach
from planners.errors import InterceptError
from planners.maps.files import read_map
from planners.maps.grid import Cell, Grid, chebyshev
from planners.maps.world import World

#: The repository this module runs from, or None when it is installed (site-packages).
CLONE = Path(__file__).resolve().parents[1]
#: The shared data directory beside a clone (reference maps, never copied in); installed, there
#: is no default: the course maps are not part of the package, so --maps must say where they are.
SHARED = CLONE.parent / "shared" if (CLONE / "pyproject.toml").is_file() else None
COURSE_MAPS = SHARED / "maps" / "ece276b" if SHARED is not None else None
MOVINGAI_MAPS = SHARED / "maps" / "movingai" if SHARED is not None else None
#: What an error says when no default place holds the course maps.
NO_CLONE = ("the course maps are not installed with Intercept, and this copy does not run "
            "from a clone (looked for ../shared beside a repository; none)")
#: Course maps the pairs suite leaves out: the oracle cannot solve random pairs on the
#: 5000 x 5000 map7, so they could not be compared with the optimum.
TOO_LARGE_FOR_THE_ORACLE = ("map7",)
#: Draws in a row that may fail to give a usable start pair before a suite is refused: a map
#: too small or too full would otherwise be drawn from for ever.
MAX_MISSES = 1000

_SCENE_ROW = re.compile(
    r"^\|\s*(?P<scene>\w+)\s*\|\s*(?P<map>\w+)\s*\|\s*\((?P<rx>\d+),\s*(?P<ry>\d+)\)\s*\|"
    r"\s*\((?P<tx>\d+),\s*(?P<ty>\d+)\)\s*\|\s*(?P<paper>[^|]*?)\s*\|\s*$"
)


class SuiteError(InterceptError):
    """A suite that cannot be built; the message is one line for the user."""


@dataclass(frozen=True)
class BenchScene:
    """One benchmark world. ``blocked`` holds a generated map; otherwise ``map_path`` is read."""

    name: str
    robot: Cell
    target: Cell
    map_path: Path | None = None
    blocked: np.ndarray | None = None
    paper_moves: int | None = None

    def world(self) -> World:
        if self.blocked is not None:
            return World(Grid(self.blocked), self.robot, self.target)
        assert self.map_path is not None
        return World(_grid(self.map_path), self.robot, self.target)


@functools.lru_cache(maxsize=2)
def _grid(path: Path) -> Grid:
    return Grid(read_map(path))


def course_scenes(
    directory: Path | None = None, names: list[str] | None = None
) -> list[BenchScene]:
    """The scenes listed in SCENES.md of the course map directory, optionally only ``names``."""
    if directory is None and COURSE_MAPS is None:
        raise SuiteError(f"{NO_CLONE}: pass --maps DIR, the folder of the course maps that "
                         "holds SCENES.md (maps/ece276b of the course's shared data)")
    directory = COURSE_MAPS if directory is None else directory
    listing = directory / "SCENES.md"
    if not listing.is_file():
        raise SuiteError(f"no course maps at {directory} (SCENES.md missing); pass --maps DIR")
    scenes = []
    for line in listing.read_text(encoding="utf-8").splitlines():
        row = _SCENE_ROW.match(line)
        if row is None:
            continue
        paper = row["paper"]
        scenes.append(BenchScene(
            name=row["scene"],
            robot=(int(row["rx"]), int(row["ry"])),
            target=(int(row["tx"]), int(row["ty"])),
            map_path=directory / f"{row['map']}.txt.gz",
            paper_moves=int(paper) if paper.isdigit() else None,
        ))
    if not scenes:
        raise SuiteError(f"{listing}: no scene rows found")
    return select(scenes, names)


def select(scenes: list[BenchScene], names: list[str] | None) -> list[BenchScene]:
    """The scenes named (in the order given), or all of them."""
    if not names:
        return scenes
    by_name = {scene.name: scene for scene in scenes}
    unknown = [name for name in names if name not in by_name]
    if unknown:
        raise SuiteError(f"unknown scene {unknown[0]!r}; choose from {', '.join(by_name)}")
    return [by_name[name] for name in names]


def random_scenes(
    width: int, height: int, density: float, count: int, seed: int
) -> list[BenchScene]:
    """``count`` random maps (each cell blocked with probability ``density``), seeded, with
    robot and target starts drawn from the same connected free region."""
    if width < 2 or height < 2:
        raise SuiteError(f"random maps need at least 2x2 cells, got {width}x{height}")
    if not 0.0 <= density < 1.0:
        raise SuiteError(f"density must be in [0, 1), got {density}")
    if count < 1:
        raise SuiteError(f"count must be at least 1, got {count}")
    rng = np.random.default_rng(seed)
    scenes = []
    misses = 0
    while len(scenes) < count:
        blocked = rng.random((width, height)) < density
        starts = start_pair(Grid(blocked), rng)
        if starts is not None:
            scenes.append(BenchScene(f"random{len(scenes)}", *starts, blocked=blocked))
            misses = 0
        elif (misses := misses + 1) == MAX_MISSES:
            raise SuiteError(f"no {width}x{height} map of density {density:g} in {MAX_MISSES} "
                             "draws had two connected free cells; lower --density")
    return scenes


def movingai_scenes(paths: list[Path], per_map: int, seed: int) -> list[BenchScene]:
    """``per_map`` seeded start pairs on each Moving AI map, each pair in one connected region."""
    if not paths:
        raise SuiteError("the movingai suite needs map files: --maps FILE [FILE ...]")
    rng = np.random.default_rng(seed)
    scenes = []
    for path in paths:
        grid = _grid(path)
        for number in range(per_map):
            starts = start_pair(grid, rng)
            if starts is None:
                raise SuiteError(f"{path}: no free region with two cells")
            scenes.append(BenchScene(f"{path.stem}-{number}", *starts, map_path=path))
    return scenes


def pair_scenes(paths: list[Path], per_map: int, seed: int, random_maps: int,
                size: tuple[int, int], density: float) -> list[BenchScene]:
    """Random start pairs, ``per_map`` on each map file, plus ``random_maps`` random maps: the
    scenes nobody tuned a planner for. Pairs more than two cells apart (nearer ones are caught
    by the first move whatever the planner). Each map draws from its own seeded stream, so
    adding a map leaves the others' pairs as they were."""
    scenes = []
    for number, path in enumerate(paths):
        grid = _grid(path)
        rng = np.random.default_rng([seed, number])
        misses = 0
        while len(scenes) < (number + 1) * per_map:
            starts = start_pair(grid, rng)
            if starts is None:
                raise SuiteError(f"{path}: no free region with two cells")
            if chebyshev(*starts) > 2:
                name = f"{_stem(path)}-{len(scenes) - number * per_map}"
                scenes.append(BenchScene(name, *starts, map_path=path))
                misses = 0
            elif (misses := misses + 1) == MAX_MISSES:
                raise SuiteError(f"{path}: no start pair more than two cells apart in "
                                 f"{MAX_MISSES} draws (is the map that small?)")
    if random_maps:
        width, height = size
        scenes += random_scenes(width, height, density, random_maps, seed)
    return scenes


def default_pair_maps() -> list[Path]:
    """The course maps (but map7) and the Moving AI maps in ../shared."""
    if COURSE_MAPS is None or MOVINGAI_MAPS is None:
        raise SuiteError(f"{NO_CLONE}: pass --maps FILE ..., the map files to draw pairs on")
    course = sorted(p for p in COURSE_MAPS.glob("*.txt.gz")
                    if _stem(p) not in TOO_LARGE_FOR_THE_ORACLE)
    maps = course + sorted(MOVINGAI_MAPS.glob("*.map"))
    if not maps:
        raise SuiteError(f"no maps in {COURSE_MAPS} or {MOVINGAI_MAPS}; pass --maps FILE ...")
    return maps


def _stem(path: Path) -> str:
    return path.name.split(".")[0]


def start_pair(grid: Grid, rng: np.random.Generator, tries: int = 20) -> tuple[Cell, Cell] | None:
    """A random robot cell and a random other cell the robot can reach, or None."""
    free = ~grid.blocked
    count = int(free.sum())
    for _ in range(tries if count >= 2 else 0):
        robot = _nth_cell(free, int(rng.integers(count)))
        region = reachable(grid, robot)
        size = int(region.sum())
        if size < 2:
            continue
        while True:
            target = _nth_cell(region, int(rng.integers(size)))
            if target != robot:
                return robot, target
    return None


def _nth_cell(mask: np.ndarray, n: int) -> Cell:
    """The ``n``-th marked cell in np.argwhere's order (x-major), found without listing them
    all: on map7 that list would be 24 million pairs of numbers per draw."""
    through_column = np.cumsum(mask.sum(axis=1))
    x = int(np.searchsorted(through_column, n, side="right"))
    before = int(through_column[x - 1]) if x else 0
    return x, int(np.flatnonzero(mask[x])[n - before])


def reachable(grid: Grid, start: Cell) -> np.ndarray:
    """Cells the robot can reach from ``start`` (its moves, corner rule included), [x, y]:
    one breadth-first pass over the region (planners.distances), so a large map costs its
    region, not one sweep of the whole map per step of the region's depth."""
    reach = Reach(grid)
    reach.start(start)
    reach.extend()
    reached = reach.dist.reshape(grid.width + 2, grid.height + 2)[1:-1, 1:-1] != UNREACHED
    return reached & ~grid.blocked
