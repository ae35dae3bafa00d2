"""The Intercept terminal app: watch a planner chase the target, edit the world, evade the
planner as the target or race it as the robot.

Each mode is an engine controller (:mod:`game.engine.controllers`), the same ones the desktop
game drives: they own the episode, its pacing, the rules and every message. The app maps keys,
clicks and widgets to their action ids (:mod:`tui.keys`), ticks the active one on a timer and
pulls its picture: the grid is redrawn when the scene's version changes, the panel when its
rows do. Drawing never starts anything.
"""

from __future__ import annotations

from collections.abc import Hashable
from contextlib import AbstractContextManager
from pathlib import Path
from typing import Any

from textual.app import App, ComposeResult
from textual.containers import Horizontal, VerticalScroll
from textual.reactive import reactive
from textual.widgets import Footer, Header, Markdown

from game.engine import planner_output
from game.engine.controllers.actions import ACTIONS, EDIT, EVADE, RACE, WATCH, applies
from game.engine.controllers.base import Controller, EpisodeController, Row, reporting_bugs
from game.engine.controllers.edit import EditController
from game.engine.controllers.evade import EvadeController
from game.engine.controllers.race import RaceController
from game.engine.controllers.watch import WatchController
from game.engine.episode import WALL_TIMER, PlanningTimer
from game.engine.explanation import planner_explanation
from game.engine.guard import UI_LIMITS, Limits, planner_factory, planner_info
from game.engine.scores import ScoreBook
from game.engine.session import Session
from planners.maps.scenario import Scenario
from planners.registry import is_builtin
from tui.grid_mouse import GridMouse
from tui.grid_view import GridView
from tui.host import TerminalHost
from tui.keys import bindings, help_markdown
from tui.palette_commands import InterceptCommands
from tui.panels import Legend, SettingsPanel, StatsPanel
from tui.pictures import Pictures
from tui.present import PRESENT_MAGNIFY, PRESENT_THEME
from tui.render import TerminalScene
from tui.screens import ConfirmQuitScreen, HelpScreen
from tui.settings_sync import RACE_POLICY, SettingsSync

TICKS_PER_SECOND = 20
THEMES = ("textual-dark", "textual-light")  # what ctrl+t switches between


class InterceptApp(Pictures, SettingsSync, GridMouse, App[None]):
    """Watch, edit, evade and race on one world."""

    TITLE = "Intercept"
    CSS_PATH = "app.tcss"
    COMMANDS = App.COMMANDS | {InterceptCommands}
    BINDINGS = bindings()

    mode: reactive[str] = reactive(WATCH, bindings=True, init=False)

    def __init__(self, scenario: Scenario, limits: Limits = UI_LIMITS, root: Path | None = None,
                 present: bool = False, scores: ScoreBook | None = None,
                 timer: PlanningTimer = WALL_TIMER, debug: bool = False) -> None:
        """``root``: served to a browser (``intercept serve``): files only inside that folder
        (pictures are saved there too), no file contents in messages, overwrites confirmed and
        nothing run from a scenario's code. ``present``: projector mode (high contrast, cells
        two characters wide, slower). ``scores``: the best evade scores (default: the user's).
        ``timer``: where episodes read planning seconds (a test's stands still).
        ``debug`` (``--debug``): a bug in an action escapes with its traceback instead of
        becoming a notice."""
        super().__init__()
        self.serving = root is not None
        self.session = Session(scenario, scores if scores is not None else ScoreBook(),
                               make_planner=planner_factory(limits), time_limit=limits.seconds,
                               root=root, timer=timer)
        self.session.planner()  # a bad planner or parameter fails here, before the app runs
        self.present = present
        self.bug_tracebacks = debug  # not `debug`: Textual's own devtools flag
        #: Every message told to the user, in order: (text, error) (a public record for tests
        #: and the browser's log).
        self.messages: list[tuple[str, bool]] = []
        host = TerminalHost(self)
        self.controllers: dict[str, Controller] = {
            WATCH: WatchController(self.session, host), EDIT: EditController(self.session, host),
            EVADE: EvadeController(self.session, host), RACE: RaceController(self.session, host)}
        self._shown: tuple[Hashable, list[Row]] | None = None
        self._tick_bugs: set[str] = set()  # told once: a tick's bug comes back every tick
        self._setup = self._choice()

    def tell(self, text: str, error: bool = False) -> None:
        """Tell the user (every message of the app and its controllers comes here)."""
        self.messages.append((text, error))
        self.notify(text, title="Intercept", severity="error" if error else "information")

    def reporting_bugs(self) -> AbstractContextManager[None]:
        """Around every action given to a controller: a bug in it is told in one line and the
        app plays on (nothing the user made is lost), unless ``debug`` asks for its traceback."""
        return reporting_bugs(self.tell, self.bug_tracebacks)

    @property
    def control(self) -> Controller:
        return self.controllers[self.mode]

    @property
    def playback(self) -> Any:
        control = self.controllers[WATCH if self.mode == EDIT else self.mode]
        assert isinstance(control, EpisodeController)
        return control.playback

    @property
    def episode(self) -> Any:
        return self.playback.episode

    @property
    def editor(self) -> Any:
        return self.session.editor

    # -- layout ----------------------------------------------------------------------------

    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="body"):
            yield GridView(id="grid")
            with VerticalScroll(id="sidebar"):
                yield StatsPanel(id="stats")
                yield Legend(id="legend")
                yield SettingsPanel(self.session.planner_name, self.session.planner_params,
                                    self.session.target_policy)
            with VerticalScroll(id="narration"):
                yield Markdown(self._narration_text(), id="narration-text")
        yield Footer(compact=True)

    def on_mount(self) -> None:
        self.set_interval(1 / TICKS_PER_SECOND, self._tick)
        self.query_one("#narration").display = False
        if self.present:
            self.theme = PRESENT_THEME
            self.query_one(GridView).magnify = PRESENT_MAGNIFY
        self.query_one(GridView).focus()
        self.refresh_view()
        for notice in self.session.world().notices:
            self.tell(notice)
        log = planner_output.log_path()
        if log is not None and not is_builtin(self.session.scenario.planner):
            where = "a log on the server" if self.serving else str(log)
            self.tell(f"The plug-in's prints go to {where}")

    def on_unmount(self) -> None:
        race = self.controllers[RACE]
        assert isinstance(race, RaceController)
        race.stop_comparison()  # a race comparison still running ends with the app

    def _narration_text(self) -> str:
        # By name: a plug-in's planner object is a proxy to its worker process.
        return planner_explanation(planner_info(self.session.planner_name, self.session.limits))

    # -- pulling the picture ---------------------------------------------------------------

    def _tick(self) -> None:
        if self.query(GridView):  # not a last tick while the app closes
            with reporting_bugs(self.tell, self.bug_tracebacks, self._tick_bugs):
                self.control.tick(1 / TICKS_PER_SECOND)
            self.refresh_view()

    def scene(self) -> TerminalScene:
        scene = self.control.scene()
        return TerminalScene(scene.grid, scene.robot, scene.target, scene.overlay,
                             scene.robot_trail, scene.target_trail, cursor=scene.cursor,
                             brush=self._brush(), route=scene.route)

    def refresh_view(self) -> None:
        """Redraw what changed: the grid when the scene's version moved, the panel when its
        rows did."""
        control = self.control
        if self._choice() != self._setup:  # a scenario loaded in edit mode
            self.world_loaded()
        if self.mode != EDIT:
            control.activate()  # the episode follows the session's world and planner
        rows = control.panel()
        version = (self.mode, control.version, self._brush())
        shown = self._shown
        if shown is None or shown[0] != version:
            self.query_one(GridView).show(self.scene())
        if shown is None or shown[1] != rows or shown[0] != version:
            self.query_one(StatsPanel).show(control.name, rows)
            self.sub_title = self._title()
        self._shown = (version, rows)

    def _title(self, readout: str = "") -> str:
        policy = {EVADE: "you", RACE: RACE_POLICY}.get(self.mode, self.session.target_policy)
        return f"{self.session.planner_name} vs {policy} ({self.mode}){readout}"

    # -- actions ---------------------------------------------------------------------------

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "act" and parameters:
            return applies(str(parameters[0]), self.mode)
        found = ACTIONS.get(action)
        return True if found is None else self.mode in found.modes

    def action_act(self, action: str, *args: object) -> None:
        with self.reporting_bugs():
            self.control.handle(action, *args)
        self.refresh_view()

    def action_arrow(self, dx: int, dy: int) -> None:
        control = self.control
        if isinstance(control, EditController):
            control.move_cursor((dx, dy))
            self.query_one(GridView).reveal(control.cursor)
        elif self.mode in (EVADE, RACE):
            with self.reporting_bugs():
                control.handle("move", (dx, dy))
        else:
            self.query_one(GridView).action_pan(dx, dy)
        self.refresh_view()

    def watch_mode(self, old: str, new: str) -> None:
        self.controllers[old].deactivate()
        self.controllers[new].activate()
        if {EVADE, RACE} & {old, new}:
            self._show_settings()
        self.refresh_view()

    def _toggle(self, mode: str, greeting: str) -> None:
        self.mode = WATCH if self.mode == mode else mode
        if self.mode == mode and greeting:
            self.tell(greeting)

    def action_mode_watch(self) -> None:
        self.mode = WATCH

    def action_mode_edit(self) -> None:
        self._toggle(EDIT, "")

    def action_mode_evade(self) -> None:
        self._toggle(EVADE, "You are the target: arrow keys move it, the robot replies.")

    def action_mode_race(self) -> None:
        self._toggle(RACE, "You are the robot: arrows or 1-9 (numpad) move, 5 stays. Catch "
                     "the target, then see how the planner did on the same scene.")

    def action_narration(self) -> None:
        pane = self.query_one("#narration")
        pane.display = not pane.display

    def action_theme(self) -> None:
        """The app's light / dark palette (not Textual's theme picker)."""
        self.theme = THEMES[1] if self.current_theme.dark else THEMES[0]
        self.tell(f"{'dark' if self.current_theme.dark else 'light'} theme")

    def action_focus_grid(self) -> None:
        self.query_one(GridView).focus()

    def action_help(self) -> None:
        self.push_screen(HelpScreen(help_markdown()))

    async def action_quit(self) -> None:
        if not self.editor.dirty:
            self.exit()
            return
        self.push_screen(ConfirmQuitScreen(), lambda quit_: self.exit() if quit_ else None)
