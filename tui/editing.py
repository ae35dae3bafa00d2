"""Edit mode's tools: the brush and random density chosen, and one mouse gesture on the grid
(paint, erase, or drag the robot or the target).

A press on the robot or the target picks it up and the release puts it down (if the cell is
free); a press elsewhere paints walls with the brush, or erases them when it starts on a wall,
along a line between successive drag points so a fast drag leaves no gaps. One gesture is one
undo step. The brush sizes and the density step are the engine's, as in the desktop editor.
"""

from __future__ import annotations

from dataclasses import dataclass

from game.engine.editor import BRUSHES, DENSITY_STEP, WorldEditor, line_cells
from planners.maps.grid import Cell


@dataclass
class Tools:
    """The brush (an index into BRUSHES) and the density of random obstacles."""

    brush: int = 0
    density: float = 0.2

    @property
    def brush_size(self) -> int:
        return BRUSHES[self.brush]

    def change_brush(self, step: int) -> None:
        self.brush = min(max(self.brush + step, 0), len(BRUSHES) - 1)

    def change_density(self, steps: int) -> None:
        self.density = min(1.0, max(0.0, round(self.density + steps * DENSITY_STEP, 2)))

    def rows(self) -> list[tuple[str, str]]:
        return [("brush", f"{self.brush_size} x {self.brush_size}"),
                ("density", f"{self.density:.2f} (random)")]


class Gesture:
    def __init__(self, editor: WorldEditor, cell: Cell, brush: int = 1) -> None:
        self.editor = editor
        self.brush = brush
        self.last = cell
        if cell in (editor.robot, editor.target):
            self.kind = "robot" if cell == editor.robot else "target"
        else:
            self.kind = "erase" if editor.blocked[cell] else "paint"
            editor.begin_stroke()

    @property
    def carrying(self) -> str | None:
        """"robot" or "target" while one is being dragged."""
        return self.kind if self.kind in ("robot", "target") else None

    def start(self) -> bool:
        """Paint the pressed cell; True when the world changed."""
        return self._paint(self.last, self.last)

    def drag_to(self, cell: Cell) -> bool:
        """The mouse moved onto ``cell``; True when the world changed."""
        previous, self.last = self.last, cell
        return self._paint(previous, cell)

    def release(self) -> bool:
        """The button went up; True when the world changed (a start was put down)."""
        if self.carrying is None:
            self.editor.end_stroke()
            return False
        return self.editor.place(self.carrying, self.last)

    def _paint(self, a: Cell, b: Cell) -> bool:
        if self.carrying is not None:
            return False
        cells = {c for centre in line_cells(a, b)
                 for c in self.editor.brush_cells(centre, self.brush)}
        return self.editor.paint(cells, obstacle=self.kind == "paint") > 0
