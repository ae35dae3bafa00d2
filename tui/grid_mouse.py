"""The grid's mouse in the terminal app: presses and drags go to the edit controller (paint,
erase, drag a start), hovering names the cell and, once searched, its g, h and f. Mixed into
:class:`tui.app.InterceptApp` (Textual finds the handlers by their names: ``@on`` is not seen
on a mixin)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from game.engine.controllers.edit import EditController
from planners.maps.grid import Cell
from tui.grid_view import GridView


class GridMouse:
    """The mouse on the grid (``self`` is the app)."""

    hovered: Cell | None = None  # the cell under the mouse

    def _brush(self) -> tuple[Cell, Cell] | None:
        """In edit mode, the box a press under the mouse would paint (drawn as an outline)."""
        edit = self._edit()
        return None if edit is None or self.hovered is None else edit.brush_at(self.hovered)

    def _edit(self) -> EditController | None:
        app: Any = self
        control = app.control
        return control if isinstance(control, EditController) else None

    def _gesture(self, step: Callable[[EditController], None]) -> None:
        """Give a press, drag or release to the edit controller (in edit mode only)."""
        app: Any = self
        edit = self._edit()
        if edit is not None:
            with app.reporting_bugs():
                step(edit)
            app.refresh_view()

    def on_grid_view_cell_pressed(self, event: GridView.CellPressed) -> None:
        self._gesture(lambda edit: edit.press(event.cell))

    def on_grid_view_cell_dragged(self, event: GridView.CellDragged) -> None:
        self._gesture(lambda edit: edit.drag(event.cell))

    def on_grid_view_drag_ended(self, event: GridView.DragEnded) -> None:
        self._gesture(lambda edit: edit.release())

    def on_grid_view_cell_hovered(self, event: GridView.CellHovered) -> None:
        """Show the cell under the mouse and, if the search has seen it, its g, h and f."""
        app: Any = self
        cell: Cell | None = event.cell
        self.hovered = cell
        if self._edit() is not None:
            app.refresh_view()  # the brush's outline follows the mouse
        if cell is None:
            app.sub_title = app._title()
            return
        values = app.control.values_at(cell)
        readout = "" if values is None else "  g={:.1f} h={:.1f} f={:.1f}".format(*values)
        app.sub_title = app._title(f"  {cell}{readout}")
