"""Editing a world: obstacles, starts, generators, resizing, undo/redo, saving and loading.

Both front ends edit through this class, so they share its rules: the robot's and the target's
cells are never painted over, every change can be undone, a failed load keeps the current
world, and saves are atomic.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from planners.errors import InterceptError
from planners.maps.files import format_of, read_map, write_map
from planners.maps.generators import generate
from planners.maps.grid import Cell, Grid
from planners.maps.scenario import Scenario, load_scenario, save_scenario
from planners.maps.world import World, WorldError

UNDO_LIMIT = 200
#: The largest map an editor makes: the largest course map (map7, 5000 x 5000), half of what
#: a map file may hold (planners.maps.files.MAX_CELLS): an edited map also has layers, a
#: block counts and undo copies, already hundreds of megabytes; 60000 x 60000 would need tens of
#: gigabytes and failed inside the drawing code.
MAX_EDITABLE_CELLS = 5000 * 5000


class SizeError(InterceptError):
    """A map size the editor cannot read or make."""


@dataclass
class _State:
    blocked: np.ndarray
    robot: Cell
    target: Cell


@dataclass
class WorldEditor:
    """A mutable copy of a world: its obstacles and starts. What is played on it (planner,
    target, clock) belongs to the :class:`~game.engine.session.Session`."""

    initial: World
    map_path: Path | None = None  # the map file the world came from, if any
    dirty: bool = False
    recent: list[Path] = field(default_factory=list)

    def __post_init__(self) -> None:
        #: The file the world was last loaded from or saved to (a map or a scenario): what an
        #: editor's title names. A scenario with its map inline has no ``map_path``.
        self.file: Path | None = self.map_path
        world = self.initial
        self.blocked = world.grid.blocked.copy()
        self.corner_cutting = world.grid.corner_cutting
        self.robot, self.target = world.robot, world.target
        self._undo: list[_State] = []
        self._redo: list[_State] = []
        self._stroke_open = False

    # -- reading -----------------------------------------------------------------------------

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.blocked.shape[0]), int(self.blocked.shape[1]))

    def world(self) -> World:
        """The edited world as an immutable value for an episode."""
        return World(Grid(self.blocked, self.corner_cutting), self.robot, self.target)

    def in_bounds(self, cell: Cell) -> bool:
        return 0 <= cell[0] < self.shape[0] and 0 <= cell[1] < self.shape[1]

    # -- undo --------------------------------------------------------------------------------

    def _remember(self) -> None:
        self._undo.append(_State(self.blocked.copy(), self.robot, self.target))
        del self._undo[:-UNDO_LIMIT]
        self._redo.clear()
        self.dirty = True

    def begin_stroke(self) -> None:
        """Group the paint calls of one mouse drag into a single undo step."""
        self._remember()
        self._stroke_open = True

    def end_stroke(self) -> None:
        self._stroke_open = False

    def _swap(self, source: list[_State], sink: list[_State]) -> bool:
        if not source:
            return False
        sink.append(_State(self.blocked.copy(), self.robot, self.target))
        state = source.pop()
        self.blocked, self.robot, self.target = state.blocked, state.robot, state.target
        self.dirty = True
        return True

    def undo(self) -> bool:
        return self._swap(self._undo, self._redo)

    def redo(self) -> bool:
        return self._swap(self._redo, self._undo)

    # -- editing -----------------------------------------------------------------------------

    def brush_cells(self, centre: Cell, size: int) -> list[Cell]:
        """The cells a square brush of ``size`` covers around ``centre``, inside the map."""
        low = -((size - 1) // 2)
        return [
            (centre[0] + dx, centre[1] + dy)
            for dx in range(low, low + size)
            for dy in range(low, low + size)
            if self.in_bounds((centre[0] + dx, centre[1] + dy))
        ]

    def paint(self, cells: Iterable[Cell], obstacle: bool = True) -> int:
        """Set cells to obstacle (or free); the robot's and target's cells stay free.

        Returns how many cells changed. Outside a stroke each call is its own undo step.
        """
        chosen = [c for c in cells if self.in_bounds(c) and c not in (self.robot, self.target)]
        changed = [c for c in chosen if bool(self.blocked[c]) != obstacle]
        if not changed:
            return 0
        if not self._stroke_open:
            self._remember()
        xs, ys = np.array(changed).T
        self.blocked[xs, ys] = obstacle
        self.dirty = True
        return len(changed)

    def refusal(self, who: str, cell: Cell) -> str | None:
        """Why the robot or the target (``who``) cannot be put on ``cell``, in one line a front
        end shows as it is; None when it can."""
        current, other = (self.robot, "target") if who == "robot" else (self.target, "robot")
        if not self.in_bounds(cell):
            return f"{cell} is outside the map: the {who} stays at {current}"
        if self.blocked[cell]:
            return (f"the {who} cannot stand on an obstacle: {cell} is a wall "
                    f"(it stays at {current})")
        if cell == (self.target if who == "robot" else self.robot):
            return f"{cell} is the {other}'s cell: the {who} stays at {current}"
        return None

    def place(self, who: str, cell: Cell) -> bool:
        """Move the robot or the target to a free cell other than the other one's (False, and
        nothing changed, where :meth:`refusal` says why not)."""
        if self.refusal(who, cell) is not None:
            return False
        self._remember()
        if who == "robot":
            self.robot = cell
        else:
            self.target = cell
        return True

    def clear(self) -> None:
        self._remember()
        self.blocked[:] = False

    def generate(self, kind: str, seed: int = 0, density: float = 0.2) -> None:
        """Replace the obstacles with a generated map of the same size (starts kept free)."""
        blocked = generate(kind, *self.shape, seed=seed, density=density)
        self._remember()
        self.blocked = blocked
        self._free_starts()

    def resize(self, width: int, height: int) -> None:
        """Crop or extend (with free cells) to width x height; starts are pulled inside.
        Maps larger than MAX_EDITABLE_CELLS are refused."""
        if width < 2 or height < 2:
            raise SizeError(f"a map needs at least 2x2 cells, got {width}x{height}")
        if width * height > MAX_EDITABLE_CELLS:
            raise SizeError(
                f"{width}x{height} is {width * height:,} cells; at most "
                f"{MAX_EDITABLE_CELLS:,} (the largest course map, 5000x5000): a bigger one "
                "would not fit in memory to draw"
            )
        self._remember()
        resized = np.zeros((width, height), dtype=bool)
        w, h = min(width, self.shape[0]), min(height, self.shape[1])
        resized[:w, :h] = self.blocked[:w, :h]
        self.blocked = resized
        self.robot = (min(self.robot[0], width - 1), min(self.robot[1], height - 1))
        self.target = (min(self.target[0], width - 1), min(self.target[1], height - 1))
        if self.target == self.robot:
            self.target = next(
                (x, y) for x in range(width) for y in range(height) if (x, y) != self.robot
            )
        self._free_starts()

    def _free_starts(self) -> None:
        self.blocked[self.robot] = False
        self.blocked[self.target] = False

    # -- files -------------------------------------------------------------------------------

    def _note_recent(self, path: Path) -> None:
        path = path.resolve()
        self.recent = [path] + [p for p in self.recent if p != path][:9]

    def save(self, path: str | Path, scenario: Scenario) -> None:
        """Save the map (by its extension) or, for ``.toml``, ``scenario`` on the edited world
        with the map inline; atomic, so a failure leaves the old file."""
        path = Path(path)
        if path.suffix.lower() == ".toml":
            save_scenario(replace(scenario, world=self.world()), path, inline=True)
        else:
            write_map(self.blocked, path)
        self.dirty = False
        self.file = path
        self._note_recent(path)

    def load(self, path: str | Path, allow_code: bool = False) -> Scenario | None:
        """Load a scenario (``.toml``, returned so its planner and target can be taken too) or
        a map (None); on any error the current world is kept. A scenario that names planner
        code raises CodeNotAllowed unless ``allow_code`` (the user confirmed the file).

        A bare map keeps the current starts where they are free, else moves them to the first
        free cells.
        """
        path = Path(path)
        scenario = None
        if path.suffix.lower() == ".toml":
            scenario = load_scenario(path, allow_code=allow_code)
            world, map_path = scenario.world, scenario.map_path
        else:
            format_of(path)  # a clear error for an unknown extension before reading
            blocked = read_map(path)
            robot, target = self._starts_for(blocked)
            world, map_path = World(Grid(blocked, self.corner_cutting), robot, target), path
        self._remember()
        self.map_path = map_path
        self.blocked = world.grid.blocked.copy()
        self.corner_cutting = world.grid.corner_cutting
        self.robot, self.target = world.robot, world.target
        self.dirty = False
        self.file = path
        self._note_recent(path)
        return scenario

    def _starts_for(self, blocked: np.ndarray) -> tuple[Cell, Cell]:
        free = np.argwhere(~blocked)
        if len(free) < 2:
            raise WorldError("the map has fewer than two free cells: nowhere to put the starts")
        options = [tuple(int(v) for v in c) for c in free[:2]]
        keep = [
            c for c in (self.robot, self.target)
            if c[0] < blocked.shape[0] and c[1] < blocked.shape[1] and not blocked[c]
        ]
        robot = keep[0] if len(keep) == 2 else options[0]
        target = keep[1] if len(keep) == 2 else options[1]
        return robot, target


#: Square brush sides both editors offer, smallest first.
BRUSHES = (1, 2, 3, 5, 9, 15, 25, 51)
#: How much one key press changes the density of random obstacles.
DENSITY_STEP = 0.05


def line_cells(a: Cell, b: Cell) -> list[Cell]:
    """Cells on the segment from a to b, so a fast drag (the mouse skips cells between two
    motion events) paints a line without gaps."""
    steps = max(abs(b[0] - a[0]), abs(b[1] - a[1]))
    if steps == 0:
        return [a]
    return [
        (round(a[0] + (b[0] - a[0]) * i / steps), round(a[1] + (b[1] - a[1]) * i / steps))
        for i in range(steps + 1)
    ]


def parse_size(text: str) -> tuple[int, int]:
    """A map size as the user types it, the one grammar of the editors' resize and the bench's
    ``--size``: ``"WIDTHxHEIGHT"`` or one number for a square (spaces allowed), as (width,
    height); SizeError otherwise. Whether the size can be made is the caller's check."""
    parts = text.lower().replace(" ", "").split("x")
    if len(parts) not in (1, 2) or not all(part.isdigit() for part in parts):
        raise SizeError(f"expected WIDTHxHEIGHT such as 64x48, or one number for a square, "
                        f"got {text!r}")
    return int(parts[0]), int(parts[-1])
