"""The grid widget: a viewport over the world, drawn with the Line API from numpy arrays.

It keeps only view state (origin, zoom, following) and the Strips of the last frame; the world
it draws arrives as a :class:`~tui.render.TerminalScene` through :meth:`GridView.show`. Mouse
presses and drags on cells go up as messages; what they mean (painting, nothing) is the app's
business.
"""

from __future__ import annotations

from textual import events
from textual.binding import Binding
from textual.message import Message
from textual.signal import Signal
from textual.strip import Strip
from textual.widget import Widget

from game.engine.pyramid import BlockCounts
from planners.maps.grid import Cell, Grid
from tui.render import TerminalScene, palette_for, render_scene
from tui.viewport import LEVELS, Viewport

PAN_STEP = 4


class GridView(Widget, can_focus=True):
    """Half-block picture of the scene; follows the robot unless the user pans away."""

    #: A drag on the grid paints (or pans); it must not start selecting the panels' text.
    ALLOW_SELECT = False

    BINDINGS = [
        Binding("shift+left", "pan(-1, 0)", "Pan", show=False),
        Binding("shift+right", "pan(1, 0)", "Pan", show=False),
        Binding("shift+up", "pan(0, 1)", "Pan", show=False),
        Binding("shift+down", "pan(0, -1)", "Pan", show=False),
        Binding("plus,equals_sign", "zoom(-1)", "Zoom in", show=False),
        Binding("minus", "zoom(1)", "Zoom out", show=False),
        Binding("0", "fit", "Fit map", show=False),
        Binding("f", "follow", "Follow robot", show=False),
    ]

    class CellPressed(Message):
        """A mouse button went down on ``cell`` (button 1 = left). A character shows two cells,
        one above the other: ``cell`` is the upper one (the robot's or the target's when either
        half holds it), ``lower`` the other (None when the character is one cell, magnified,
        or the other half is off the map)."""

        def __init__(self, cell: Cell, button: int, lower: Cell | None = None) -> None:
            super().__init__()
            self.cell, self.button, self.lower = cell, button, lower

    class CellDragged(Message):
        """The mouse moved onto ``cell`` with the left button held."""

        def __init__(self, cell: Cell) -> None:
            super().__init__()
            self.cell = cell

    class DragEnded(Message):
        """The left button went up after a press on the grid."""

    class CellHovered(Message):
        """The mouse is over ``cell`` (None: off the map)."""

        def __init__(self, cell: Cell | None) -> None:
            super().__init__()
            self.cell = cell

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.viewport = Viewport()
        self.following = True
        self.scene: TerminalScene | None = None
        #: Published with every scene shown, so the legend lists what is drawn now.
        self.scene_shown: Signal[TerminalScene] = Signal(self, "scene-shown")
        self._shown_shaded = False  # whether the scene last published was drawn shaded
        self._strips: list[Strip] | None = None
        self._counts: tuple[Grid, BlockCounts] | None = None
        self._painting = False
        self._pan_from: tuple[int, int] | None = None

    # -- drawing ---------------------------------------------------------------------------

    def show(self, scene: TerminalScene) -> None:
        """Draw a new scene (follows the robot if following). A new map that fits the view
        is fitted to it (enlarged when small); a map already shown keeps its place unless
        the robot leaves the view, so a click after zooming lands where it was aimed."""
        first = self.scene is None or self.scene.grid.shape != scene.grid.shape  # a new map
        self.scene = scene
        if first:
            self._fit_small()
            self._place(recentre=True)
        elif self.following and not self._fits():
            self._place(recentre=False)
        self._strips = None
        self.refresh()
        self._publish()

    def _fits(self) -> bool:
        assert self.scene is not None
        span_x, span_y = self.viewport.span
        return span_x >= self.scene.grid.width and span_y >= self.scene.grid.height

    def _fit_small(self) -> None:
        """A map that fits at one character per two cells is shown as large as fits."""
        assert self.scene is not None
        grid = self.scene.grid
        view = self.viewport
        if view.level == (1, 1) and view.fit_zoom(grid.width, grid.height) == 1:
            zoom, magnify = view.fit_level(grid.width, grid.height)
            view.set_zoom(zoom, (grid.width // 2, grid.height // 2), magnify)

    def _place(self, recentre: bool) -> None:
        """Centre a map that fits in the view; otherwise keep the robot in view."""
        assert self.scene is not None
        grid = self.scene.grid
        span_x, span_y = self.viewport.span
        if span_x >= grid.width and span_y >= grid.height:
            self.viewport.centre_on((grid.width // 2, grid.height // 2))
        elif recentre:
            self.viewport.centre_on(self.scene.robot)
        else:
            self.viewport.follow(self.scene.robot)

    @property
    def shaded(self) -> bool:
        """Zoomed out: a character's pixel is a block, its walls shaded by their share."""
        return self.viewport.zoom > 1

    def _redraw(self) -> None:
        self._strips = None
        self.refresh()
        if self.scene is not None and self.shaded != self._shown_shaded:
            self._publish()  # zoomed out or back in: the legend explains the shades, or stops

    def _publish(self) -> None:
        assert self.scene is not None
        self._shown_shaded = self.shaded
        self.scene_shown.publish(self.scene)


    def on_mount(self) -> None:
        self.app.theme_changed_signal.subscribe(self, lambda _theme: self._redraw())

    @property
    def magnify(self) -> int:
        """Characters per cell across (1: two cells per character, half blocks)."""
        return self.viewport.magnify

    @magnify.setter
    def magnify(self, value: int) -> None:
        """Projector mode sets 2: each cell two characters wide and one line high (the zoom
        keys still work from there)."""
        if value not in (1, 2):
            raise ValueError(f"magnify must be 1 or 2, got {value}")
        keep = self.scene.robot if self.scene and self.following else self.viewport.centre()
        self.viewport.set_zoom(1, keep, magnify=value)
        self._redraw()

    def on_resize(self, event: events.Resize) -> None:
        centre = self.viewport.centre()
        self.viewport.cols, self.viewport.rows = max(1, event.size.width), max(1, event.size.height)
        if self.scene is not None and self.following:
            self._fit_small()
            self._place(recentre=True)
        else:
            self.viewport.centre_on(centre)
        self._redraw()

    def render_line(self, y: int) -> Strip:
        if self.scene is None:
            return Strip.blank(self.size.width)
        if self._strips is None:
            palette = palette_for(self.app.current_theme.dark)
            self._strips = render_scene(self.scene, self.viewport, palette, self._block_counts())
        return self._strips[y] if y < len(self._strips) else Strip.blank(self.size.width)

    def _block_counts(self) -> BlockCounts | None:
        """Blocked counts per block of the current grid, kept while the grid stays the same."""
        assert self.scene is not None
        if self.viewport.zoom == 1:
            return None
        grid = self.scene.grid
        if self._counts is None or self._counts[0] is not grid:
            self._counts = (grid, BlockCounts(grid.blocked))
        return self._counts[1]

    # -- view actions ----------------------------------------------------------------------

    def action_pan(self, dx: int, dy: int) -> None:
        self.following = False
        self.viewport.pan(dx * PAN_STEP, dy * PAN_STEP)
        self._redraw()

    def action_zoom(self, direction: int) -> None:
        """One level closer (-1: a cell over more characters) or farther (+1)."""
        index = LEVELS.index(self.viewport.level) + direction
        if 0 <= index < len(LEVELS):
            keep = self.scene.robot if self.scene and self.following else self.viewport.centre()
            zoom, magnify = LEVELS[index]
            self.viewport.set_zoom(zoom, keep, magnify)
            self._redraw()

    def action_fit(self) -> None:
        """Show the whole map, as large as fits (zoomed out, or in for a small map)."""
        if self.scene is not None:
            grid = self.scene.grid
            zoom, magnify = self.viewport.fit_level(grid.width, grid.height)
            self.viewport.set_zoom(zoom, (grid.width // 2, grid.height // 2), magnify)
            self.following = False
            self._redraw()

    def action_follow(self) -> None:
        self.following = True
        if self.scene is not None:
            self._place(recentre=True)
        self._redraw()

    def reveal(self, cell: Cell) -> None:
        """Pan so ``cell`` is in view (the editing cursor)."""
        if self.viewport.follow(cell, margin=0.0):
            self.following = False
            self._redraw()

    # -- mouse -----------------------------------------------------------------------------

    def cell_at(self, x: int, y: int, upper: bool = True) -> Cell | None:
        """The map cell under widget position (x, y), or None outside the map."""
        cell = self.viewport.cell_at(x, y, upper)
        if self.scene is None or not self.scene.grid.in_bounds(cell):
            return None
        return cell

    def on_mouse_down(self, event: events.MouseDown) -> None:
        if event.button == 1:
            cell = self.cell_at(event.x, event.y)
            lower = self.cell_at(event.x, event.y, upper=False) if self.magnify == 1 else None
            if self.scene is not None and lower in (self.scene.robot, self.scene.target):
                cell, lower = lower, cell  # a press on a character holding the robot takes it
            if cell is not None:
                self._painting = True
                self.capture_mouse()
                self.post_message(self.CellPressed(cell, event.button, lower))
        else:
            self._pan_from = (event.x, event.y)
            self.capture_mouse()

    def on_mouse_move(self, event: events.MouseMove) -> None:
        cell = self.cell_at(event.x, event.y)
        if self._painting and cell is not None:
            self.post_message(self.CellDragged(cell))
        elif self._pan_from is not None:
            dx, dy = self._pan_from[0] - event.x, 2 * (event.y - self._pan_from[1])
            self._pan_from = (event.x, event.y)
            if dx or dy:
                self.following = False
                self.viewport.pan(dx, dy)
                self._redraw()
        else:
            self.post_message(self.CellHovered(cell))

    def on_mouse_up(self, event: events.MouseUp) -> None:
        if self._painting:
            self.post_message(self.DragEnded())
        self._painting, self._pan_from = False, None
        self.release_mouse()

    def on_mouse_scroll_up(self, event: events.MouseScrollUp) -> None:
        event.stop()
        self.action_pan(*((-1, 0) if event.shift else (0, 1)))

    def on_mouse_scroll_down(self, event: events.MouseScrollDown) -> None:
        event.stop()
        self.action_pan(*((1, 0) if event.shift else (0, -1)))
