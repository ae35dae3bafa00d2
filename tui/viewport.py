"""Which cells the grid view shows: pure arithmetic between screen positions and cells.

The view is ``cols`` characters by ``rows`` lines; each character holds two pixels stacked (half
blocks), so it shows ``cols`` x ``2 * rows`` pixels. Zoomed out, one pixel stands for a
``zoom`` x ``zoom`` block of cells; zoomed in, one cell takes ``magnify`` x ``magnify`` pixels
(room for the x on EXPANDED cells). ``origin`` is the cell at the bottom-left pixel; it is kept a
multiple of ``zoom`` so blocks stay put while panning and the map's edge starts a block.
"""

from __future__ import annotations

from dataclasses import dataclass

from planners.maps.grid import Cell

#: Zoom levels as (cells per pixel, pixels per cell), from the closest to the farthest. Pixels
#: per cell stay even so a cell never splits a character.
LEVELS: tuple[tuple[int, int], ...] = (
    (1, 4), (1, 2), *((zoom, 1) for zoom in (1, 2, 4, 8, 16, 32, 64, 128)),
)
ZOOMS = tuple(zoom for zoom, magnify in LEVELS if magnify == 1)


@dataclass
class Viewport:
    cols: int = 1
    rows: int = 1
    zoom: int = 1
    origin: Cell = (0, 0)
    magnify: int = 1

    @property
    def pixel_rows(self) -> int:
        return 2 * self.rows

    @property
    def level(self) -> tuple[int, int]:
        return (self.zoom, self.magnify)

    @property
    def span(self) -> tuple[int, int]:
        """How many cells the view covers along x and y (a partly shown cell included)."""
        return (-(-self.cols * self.zoom // self.magnify),
                -(-self.pixel_rows * self.zoom // self.magnify))

    def _snapped(self, x: int, y: int) -> Cell:
        return (x // self.zoom * self.zoom, y // self.zoom * self.zoom)

    def cell_at(self, col: int, row: int, upper: bool = True) -> Cell:
        """The cell under character (col, row), row 0 at the top; ``upper`` half or lower."""
        pixel_y = self.pixel_rows - 1 - 2 * row - (0 if upper else 1)
        return (self.origin[0] + col * self.zoom // self.magnify,
                self.origin[1] + pixel_y * self.zoom // self.magnify)

    def pan(self, dx: int, dy: int) -> None:
        """Move by (dx, dy) steps: a cell zoomed in or at zoom 1, a block when zoomed out."""
        self.origin = (self.origin[0] + dx * self.zoom, self.origin[1] + dy * self.zoom)

    def centre_on(self, cell: Cell) -> None:
        span_x, span_y = self.span
        self.origin = self._snapped(cell[0] - span_x // 2, cell[1] - span_y // 2)

    def follow(self, cell: Cell, margin: float = 0.2) -> bool:
        """Recentre when ``cell`` comes within ``margin`` of the view's edge; True if moved."""
        span_x, span_y = self.span
        mx, my = int(span_x * margin), int(span_y * margin)
        x, y = cell[0] - self.origin[0], cell[1] - self.origin[1]
        if mx <= x < span_x - mx and my <= y < span_y - my:
            return False
        self.centre_on(cell)
        return True

    def fit_level(self, width: int, height: int) -> tuple[int, int]:
        """The closest level (zoom, magnify) that shows a whole width x height map: a small
        map gets cells several characters wide instead of a corner of the view."""
        for zoom, magnify in LEVELS:
            if (self.cols * zoom // magnify >= width
                    and self.pixel_rows * zoom // magnify >= height):
                return zoom, magnify
        return LEVELS[-1]

    def fit_zoom(self, width: int, height: int) -> int:
        """The smallest zoom that shows a whole width x height map."""
        for zoom in ZOOMS:
            if self.cols * zoom >= width and self.pixel_rows * zoom >= height:
                return zoom
        return ZOOMS[-1]

    def set_zoom(self, zoom: int, keep: Cell, magnify: int = 1) -> None:
        """Zoom to ``zoom`` cells per pixel (or ``magnify`` pixels per cell) keeping cell
        ``keep`` at the centre."""
        self.zoom, self.magnify = zoom, magnify
        self.centre_on(keep)

    def centre(self) -> Cell:
        span_x, span_y = self.span
        return (self.origin[0] + span_x // 2, self.origin[1] + span_y // 2)
