"""World-to-screen arithmetic for the map view, with no pygame so it is tested on its own.

Continuous world coordinates: cell (x, y) covers [x, x + 1) x [y, y + 1). The screen draws x to
the right and y up, so the top pixel row shows the largest y.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from game.engine.layers import Window
from planners.maps.grid import Cell

MAX_ZOOM = 64.0  # pixels per cell
#: Pixels left round the whole map when it is fitted, so the robot's and the target's markers
#: (drawn larger than a cell when cells are small) stay whole at the map's edge.
FIT_MARGIN = 10


@dataclass(frozen=True)
class Rect:
    left: int
    top: int
    width: int
    height: int

    def as_tuple(self) -> tuple[int, int, int, int]:
        """(left, top, width, height), what pygame.Rect takes."""
        return (self.left, self.top, self.width, self.height)

    def contains(self, px: float, py: float) -> bool:
        return self.left <= px < self.left + self.width and self.top <= py < self.top + self.height


@dataclass
class Viewport:
    """Which part of a ``map_size`` map is shown in the ``screen`` rectangle, and how big."""

    map_size: tuple[int, int]
    screen: Rect
    zoom: float = 1.0  # pixels per cell
    centre: tuple[float, float] = (0.0, 0.0)  # world point at the middle of the screen

    def __post_init__(self) -> None:
        if self.centre == (0.0, 0.0):
            self.fit()

    @property
    def min_zoom(self) -> float:
        """Zoomed out far enough to see the whole map with a margin."""
        return self.fit_zoom() / 2

    def fit_zoom(self) -> float:
        width, height = self.map_size
        margin = 2 * FIT_MARGIN if min(self.screen.width, self.screen.height) > 4 * FIT_MARGIN \
            else 0
        return min((self.screen.width - margin) / width, (self.screen.height - margin) / height)

    def fit(self) -> None:
        """Show the whole map."""
        self.zoom = self.fit_zoom()
        self.centre = (self.map_size[0] / 2, self.map_size[1] / 2)

    def resize_map(self, map_size: tuple[int, int]) -> None:
        """A new map: fit it when its size changed, else keep the view."""
        if map_size != self.map_size:
            self.map_size = map_size
            self.fit()

    # -- conversions ------------------------------------------------------------------------

    def to_screen(self, wx: float, wy: float) -> tuple[float, float]:
        s = self.screen
        return (
            s.left + s.width / 2 + (wx - self.centre[0]) * self.zoom,
            s.top + s.height / 2 - (wy - self.centre[1]) * self.zoom,
        )

    def to_world(self, px: float, py: float) -> tuple[float, float]:
        s = self.screen
        return (
            self.centre[0] + (px - s.left - s.width / 2) / self.zoom,
            self.centre[1] - (py - s.top - s.height / 2) / self.zoom,
        )

    def cell_at(self, px: float, py: float) -> Cell | None:
        """The map cell under a pixel, or None off the map or outside the view."""
        if not self.screen.contains(px, py):
            return None
        wx, wy = self.to_world(px, py)
        cell = (math.floor(wx), math.floor(wy))
        inside = 0 <= cell[0] < self.map_size[0] and 0 <= cell[1] < self.map_size[1]
        return cell if inside else None

    def cell_centre(self, cell: Cell) -> tuple[int, int]:
        px, py = self.to_screen(cell[0] + 0.5, cell[1] + 0.5)
        return (round(px), round(py))

    # -- moving -----------------------------------------------------------------------------

    def pan(self, dx: float, dy: float) -> None:
        """Drag the map by (dx, dy) pixels; the centre stays over the map."""
        cx = self.centre[0] - dx / self.zoom
        cy = self.centre[1] + dy / self.zoom
        self.centre = (min(max(cx, 0.0), self.map_size[0]), min(max(cy, 0.0), self.map_size[1]))

    def zoom_at(self, factor: float, px: float, py: float) -> None:
        """Zoom by ``factor`` keeping the world point under pixel (px, py) where it is."""
        before = self.to_world(px, py)
        self.zoom = min(max(self.zoom * factor, self.min_zoom), MAX_ZOOM)
        after = self.to_world(px, py)
        self.centre = (
            self.centre[0] + before[0] - after[0],
            self.centre[1] + before[1] - after[1],
        )

    def zoom_centre(self, factor: float) -> None:
        s = self.screen
        self.zoom_at(factor, s.left + s.width / 2, s.top + s.height / 2)

    def centre_on(self, cell: Cell) -> None:
        self.centre = (cell[0] + 0.5, cell[1] + 0.5)

    # -- what to draw -----------------------------------------------------------------------

    def window(self) -> Window:
        """The visible cells, sampled so that each sample covers at least a pixel: a sample of
        a zoomed-out map is a block holding a wall if any of its cells does, and with more
        samples than pixels scaling the image down would drop whole rows of blocks (thin
        walls vanished from map7's whole view).

        The step is a power of two (a level of the block counts), and ``x0`` and ``y0`` are
        multiples of it, so samples stay on the same blocks while panning (no shimmer).
        """
        step = 1 if self.zoom >= 1.0 else 2 ** math.ceil(math.log2(1.0 / self.zoom) - 1e-9)
        s = self.screen
        left, top = self.to_world(s.left, s.top)
        right, bottom = self.to_world(s.left + s.width, s.top + s.height)
        x0 = max(0, math.floor(left) // step * step)
        y0 = max(0, math.floor(bottom) // step * step)
        x1 = min(self.map_size[0], math.ceil(right))
        y1 = min(self.map_size[1], math.ceil(top))
        return (x0, y0, max(x0, x1), max(y0, y1), step)

    def window_rect(self, window: Window) -> Rect:
        """Where a window's sampled image goes: each sample covers ``step`` cells."""
        x0, y0, x1, y1, step = window
        columns = -(-(x1 - x0) // step)
        rows = -(-(y1 - y0) // step)
        left, top = self.to_screen(x0, y0 + rows * step)
        right, bottom = self.to_screen(x0 + columns * step, y0)
        return Rect(round(left), round(top), round(right) - round(left), round(bottom) - round(top))
