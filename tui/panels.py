"""Side panels: settings (planner, parameters, target policy), live stats, legend.

Panels show state they are handed and report the user's choices as messages; they never drive
the episode themselves.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rich.text import Text
from textual import events
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import Input, Label, Select, Static
from textual.widgets.input import Selection

from game.engine.guard import UI_LIMITS, planner_info
from game.engine.layers import Layer
from game.engine.legend import (
    CROSS,
    HEAT,
    SHADE,
    Entry,
    legend_entries,
)
from game.engine.legend import ROUTE as ROUTE_KEY
from game.engine.session import TARGET_CHOICES
from planners.errors import InterceptError
from planners.registry import planner_names, planner_parameters
from tui.grid_view import GridView
from tui.render import (
    CROSS_COLOURS,
    HEAT_LEVELS,
    HEAT_PAINT_BASE,
    HIGHLIGHT,
    ROUTE,
    SHADE_BASE,
    TerminalScene,
    paint_colour,
    palette_for,
)

#: Policies the picker offers; the keyboard target is evade mode (key v).
PICKABLE_POLICIES = list(TARGET_CHOICES)


class ParamInput(Input):
    """A parameter box whose text a first click selects, so typing replaces the value (a
    plain Input puts the cursor where it was clicked and keeps the old text)."""

    _select_on_click = True

    def on_blur(self) -> None:
        self._select_on_click = True

    def on_mouse_up(self, event: events.MouseUp) -> None:
        if self._select_on_click and self.selection.is_empty:
            self.selection = Selection(0, len(self.value))
        self._select_on_click = False


class SettingsPanel(Vertical):
    """Planner picker, one Input per planner parameter, and the target policy picker."""

    class Changed(Message):
        """The user chose a planner, a parameter value or a policy; values are still text."""

        def __init__(self, planner: str, params: dict[str, str], policy: str) -> None:
            super().__init__()
            self.planner, self.params, self.policy = planner, params, policy

    def __init__(self, planner: str, params: dict[str, Any], policy: str) -> None:
        super().__init__(id="settings")
        self._planner, self._params, self._policy = planner, dict(params), policy

    def _planner_options(self) -> list[tuple[str, str]]:
        names = planner_names()
        if self._planner not in names:
            names.append(self._planner)  # a planner loaded from a file
        return [(n, n) for n in names]

    def compose(self) -> ComposeResult:
        yield Label("Planner")
        yield Select(self._planner_options(), value=self._planner, allow_blank=False,
                     id="planner", compact=True)
        yield Vertical(id="params")
        yield Label("Target")
        yield Select([(p, p) for p in PICKABLE_POLICIES], allow_blank=True, prompt="keyboard",
                     value=self._policy if self._policy in PICKABLE_POLICIES else Select.NULL,
                     id="policy", compact=True)

    async def on_mount(self) -> None:
        await self._show_parameters()

    async def show(self, planner: str, params: dict[str, Any], policy: str) -> None:
        """Show settings chosen elsewhere (a loaded scenario, evade mode) without reporting them."""
        self._planner, self._params, self._policy = planner, dict(params), policy
        with self.prevent(Select.Changed):
            picker = self.query_one("#planner", Select)
            picker.set_options(self._planner_options())
            picker.value = planner
            self.query_one("#policy", Select).value = (
                policy if policy in PICKABLE_POLICIES else Select.NULL
            )
        await self._show_parameters()

    async def _show_parameters(self) -> None:
        box = self.query_one("#params", Vertical)
        await box.remove_children()
        try:
            parameters = planner_parameters(planner_info(self._planner, UI_LIMITS))
        except InterceptError:  # an unknown planner: nothing to set
            parameters = []
        widgets = []
        for p in parameters:
            value = self._params.get(p.name, p.default)
            widgets += [Label(p.name),
                        ParamInput(str(value), id=f"param-{p.name}", compact=True)]
        await box.mount_all(widgets)

    def _values(self) -> dict[str, str]:
        inputs = self.query("#params Input").results(Input)
        return {i.id.removeprefix("param-"): i.value for i in inputs if i.id is not None}

    def _report(self, params: dict[str, str] | None = None) -> None:
        """Report the choice; ``params`` None: the values in the boxes."""
        policy = self.query_one("#policy", Select).value
        self.post_message(self.Changed(
            str(self.query_one("#planner", Select).value),
            self._values() if params is None else params,
            "keyboard" if policy is Select.NULL else str(policy),
        ))

    async def on_select_changed(self, event: Select.Changed) -> None:
        """Report real choices only: a Select also posts Changed when it is first shown."""
        event.stop()
        value = "keyboard" if event.value is Select.NULL else str(event.value)
        if event.select.id == "planner":
            if value == self._planner:
                return
            # No values: the planner gets back those set for it before (the app shows them).
            self._planner = value
            self._report(params={})
            return
        if value != self._policy:
            self._policy = value
            self._report()

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self._report()


#: How each style of a controller's panel row looks in the terminal.
ROW_STYLES = {"title": "bold", "text": "", "dim": "dim", "good": "bold green", "warn": "bold red",
              "choice": "bold"}


def rows_text(mode: str, rows: Sequence[tuple[str, str]]) -> Text:
    """The mode's panel rows (text and style), under the mode's name."""
    text = Text()
    text.append(f"{mode} mode\n", style="bold reverse")
    for line, style in rows:
        text.append(line + "\n", style=ROW_STYLES.get(style, ""))
    return text


class StatsPanel(Static):
    """The active mode's rows (its controller's), redrawn when they change."""

    def show(self, mode: str, rows: Sequence[tuple[str, str]]) -> None:
        self.update(rows_text(mode, rows))


def legend_text(palette: str, entries: Sequence[Entry]) -> Text:
    """The legend's entries (the engine's, for what the grid shows) with their swatches."""
    text = Text()
    for key, line in entries:
        if isinstance(key, Layer):
            text.append("██", style=paint_colour(palette, key + 1))
        elif key == CROSS:
            text.append("╳╳", style=f"{CROSS_COLOURS[palette]} on "
                                     f"{paint_colour(palette, Layer.EXPANDED + 1)}")
        elif key == HEAT:
            text.append("█", style=paint_colour(palette, HEAT_PAINT_BASE))
            text.append("█", style=paint_colour(palette, HEAT_PAINT_BASE + HEAT_LEVELS - 1))
        elif key == SHADE:  # the faintest wall shade, then a solid wall
            text.append("█", style=paint_colour(palette, SHADE_BASE))
            text.append("█", style=paint_colour(palette, Layer.OBSTACLE + 1))
        else:
            text.append("██", style=paint_colour(palette, ROUTE if key == ROUTE_KEY
                                                 else HIGHLIGHT))
        text.append(f" {line}\n")
    text.rstrip()
    return text


class Legend(Static):
    """What each colour on the grid means now, in the colours of the current theme: redrawn
    when the grid shows a scene whose legend differs (another planner, mode or step)."""

    def on_mount(self) -> None:
        self._entries: list[Entry] = []
        grids = self.screen.query(GridView)
        self._grid = grids.first() if grids else None
        if self._grid is not None:
            self._grid.scene_shown.subscribe(self, self._scene_shown, immediate=True)
            if self._grid.scene is not None:
                self._entries = _entries(self._grid.scene, self._grid.shaded)
        self._draw()
        self.app.theme_changed_signal.subscribe(self, lambda _theme: self._draw())

    def _scene_shown(self, scene: TerminalScene) -> None:
        assert self._grid is not None  # only its signal calls this
        entries = _entries(scene, self._grid.shaded)
        if entries != self._entries:
            self._entries = entries
            self._draw()

    def _draw(self) -> None:
        self.update(legend_text(palette_for(self.app.current_theme.dark), self._entries))


def _entries(scene: TerminalScene, shaded: bool) -> list[Entry]:
    return legend_entries(scene, route=bool(scene.route), highlights=bool(scene.highlights),
                          shaded=shaded)
