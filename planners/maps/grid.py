"""The occupancy grid and the moves the robot and the target may make on it.

Cells are ``(x, y)`` tuples. Arrays are indexed ``[x, y]`` exactly as the course maps are
(first index x, ``True``/1 = obstacle); screens draw x to the right and y up.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np

from planners.errors import InterceptError
from planners.maps.limits import check_size

Cell = tuple[int, int]


class GridError(InterceptError):
    """A map array or a cell's text that cannot be a grid or a cell."""

SQRT2 = math.sqrt(2.0)

#: The robot's eight moves, in the course baseline's order (x-major), without "stay".
ROBOT_STEPS: tuple[Cell, ...] = (
    (-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1),
)
#: The target's four moves, in the course protocol's tie order.
TARGET_STEPS: tuple[Cell, ...] = ((-1, 0), (0, -1), (0, 1), (1, 0))


def step_cost(dx: int, dy: int) -> float:
    """Cost of one robot step: 1 straight, sqrt(2) diagonal, 0 for staying."""
    if dx and dy:
        return SQRT2
    return 1.0 if (dx or dy) else 0.0


def euclidean(a: Cell, b: Cell) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def chebyshev(a: Cell, b: Cell) -> int:
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]))


def is_caught(robot: Cell, target: Cell) -> bool:
    """The course's capture rule: within one cell in both x and y."""
    return chebyshev(robot, target) <= 1


class Grid:
    """An immutable occupancy grid.

    ``blocked`` is a read-only boolean array indexed ``[x, y]``. ``corner_cutting`` says whether a
    diagonal move between two blocked orthogonal cells is allowed (the course allows it: it checks
    only the destination cell).
    """

    __slots__ = ("blocked", "corner_cutting", "_padded", "_stride")

    def __init__(self, blocked: np.ndarray, corner_cutting: bool = True) -> None:
        try:
            array = np.array(blocked, dtype=bool, order="C")  # a copy, x-major in memory
        except (TypeError, ValueError) as error:  # rows of different lengths, not numbers
            raise GridError(f"a grid needs rows of equal length: {error}") from None
        if array.ndim != 2 or array.shape[0] == 0 or array.shape[1] == 0:
            raise GridError(f"a grid needs a non-empty 2-D array, got shape {array.shape}")
        array.setflags(write=False)
        self.blocked = array
        self.corner_cutting = corner_cutting
        self._padded: bytes | None = None
        self._stride = array.shape[1] + 2

    @classmethod
    def empty(cls, width: int, height: int, corner_cutting: bool = True) -> Grid:
        check_size(width, height, "an empty map")
        return cls(np.zeros((width, height), dtype=bool), corner_cutting)

    @property
    def width(self) -> int:
        """Number of columns: the size along x (the array's first axis)."""
        return int(self.blocked.shape[0])

    @property
    def height(self) -> int:
        """Number of rows: the size along y (the array's second axis)."""
        return int(self.blocked.shape[1])

    @property
    def shape(self) -> tuple[int, int]:
        return (self.width, self.height)

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Grid)
            and self.corner_cutting == other.corner_cutting
            and np.array_equal(self.blocked, other.blocked)
        )

    def __hash__(self) -> int:
        return hash((self.shape, self.corner_cutting, self.blocked.tobytes()))

    def __repr__(self) -> str:
        return f"Grid({self.width}x{self.height}, {int(self.blocked.sum())} blocked)"

    def in_bounds(self, cell: Cell) -> bool:
        x, y = cell
        return 0 <= x < self.blocked.shape[0] and 0 <= y < self.blocked.shape[1]

    def is_free(self, cell: Cell) -> bool:
        return self.in_bounds(cell) and not self.blocked[cell[0], cell[1]]

    def with_blocked(self, blocked: np.ndarray) -> Grid:
        """A grid with other obstacles and the same movement rules."""
        return Grid(blocked, self.corner_cutting)

    def can_step(self, cell: Cell, dx: int, dy: int) -> bool:
        """Whether the robot may step from ``cell`` by (dx, dy), staying included."""
        x, y = cell
        if not self.is_free((x + dx, y + dy)):
            return False
        if dx and dy and not self.corner_cutting:
            return self.is_free((x + dx, y)) and self.is_free((x, y + dy))
        return True

    def is_legal_robot_move(self, source: Cell, dest: Cell) -> bool:
        """The course's check of a robot move: inside, free, at most one cell in x and in y."""
        dx, dy = dest[0] - source[0], dest[1] - source[1]
        return abs(dx) <= 1 and abs(dy) <= 1 and self.can_step(source, dx, dy)

    def robot_neighbours(self, cell: Cell) -> Iterator[tuple[Cell, float]]:
        """Cells the robot can reach in one move (not staying), with the move's cost."""
        x, y = cell
        for dx, dy in ROBOT_STEPS:
            if self.can_step(cell, dx, dy):
                yield (x + dx, y + dy), step_cost(dx, dy)

    def target_neighbours(self, cell: Cell) -> Iterator[Cell]:
        """Free 4-neighbours of ``cell`` in the protocol's tie order."""
        x, y = cell
        for dx, dy in TARGET_STEPS:
            if self.is_free((x + dx, y + dy)):
                yield (x + dx, y + dy)

    # -- fast flat access for search loops -------------------------------------------------

    @property
    def stride(self) -> int:
        """Row length of the padded flat layout used by :meth:`padded_free`."""
        return self._stride

    def padded_free(self) -> bytes:
        """The grid with a one-cell blocked border, flattened x-major: 1 = free.

        Search loops index this with ``(x + 1) * stride + (y + 1)``; the border makes bounds
        checks unnecessary. Built once per grid, on first use.
        """
        if self._padded is None:
            padded = np.zeros((self.width + 2, self.height + 2), dtype=np.uint8)
            padded[1:-1, 1:-1] = ~self.blocked
            self._padded = padded.tobytes()
        return self._padded

    def index(self, cell: Cell) -> int:
        """Flat index of a cell in the padded layout."""
        return (cell[0] + 1) * self._stride + cell[1] + 1

    def cell(self, index: int) -> Cell:
        """Inverse of :meth:`index`."""
        px, py = divmod(index, self._stride)
        return (px - 1, py - 1)

    def step_offsets(self) -> tuple[tuple[int, float, int, int], ...]:
        """The robot's moves as (flat offset, cost, orthogonal offset a, orthogonal offset b).

        For a diagonal, ``a`` and ``b`` are the two orthogonal cells it passes between (checked
        only without corner cutting); for a straight move both are 0 (the cell itself).
        """
        s = self._stride
        return tuple(
            (dx * s + dy, step_cost(dx, dy), dx * s if dx and dy else 0, dy if dx and dy else 0)
            for dx, dy in ROBOT_STEPS
        )


def parse_cell(text: str) -> Cell:
    """Parse ``"X,Y"`` into a cell; raises GridError with a readable message."""
    parts = text.replace(" ", "").split(",")
    if len(parts) != 2:
        raise GridError(f"expected a cell as X,Y, got {text!r}")
    try:
        return (int(parts[0]), int(parts[1]))
    except ValueError:
        raise GridError(f"expected whole numbers in X,Y, got {text!r}") from None
