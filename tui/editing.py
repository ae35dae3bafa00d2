"""One mouse gesture on the grid in edit mode: paint, erase, or drag the robot or the target.

A press on the robot or the target picks it up and the release puts it down (if the cell is
free); a press elsewhere paints walls, or erases them when it starts on a wall, along a line
between successive drag points so a fast drag leaves no gaps. One gesture is one undo step.
"""

from __future__ import annotations

from game.engine.editor import WorldEditor, line_cells
from planners.maps.grid import Cell


class Gesture:
    def __init__(self, editor: WorldEditor, cell: Cell) -> None:
        self.editor = editor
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
        return self.editor.paint(line_cells(a, b), obstacle=self.kind == "paint") > 0
