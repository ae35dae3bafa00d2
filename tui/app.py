"""The Intercept terminal app: watch a planner chase the target, edit the world, or evade.

The engine's :class:`Session` owns what is played (the edited world, the planner and target
chosen) and a :class:`Playback` paces its episode; the app turns keys, clicks and timer ticks
into calls on them, and widgets only draw what they are handed. Errors from user input or
plug-in planners become notifications.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from textual import on
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, VerticalScroll
from textual.reactive import reactive
from textual.timer import Timer
from textual.widgets import Footer, Header, Markdown

from game.engine.editor import WorldEditor
from game.engine.episode import Episode
from game.engine.guard import UI_LIMITS, Limits, planner_factory, planner_info
from game.engine.playback import PRESENT_SPEED, Playback
from game.engine.session import OutsideRoot, Session
from planners.maps.scenario import CodeNotAllowed, Scenario
from planners.targets import Steered
from tui.grid_view import GridView
from tui.palette_commands import InterceptCommands
from tui.panels import Legend, SettingsPanel, StatsPanel, planner_explanation
from tui.present import PRESENT_MAGNIFY, PRESENT_THEME
from tui.render import TerminalScene
from tui.screens import ConfirmQuitScreen, ConfirmScreen, HelpScreen, PathScreen

TICKS_PER_SECOND = 20

WATCH_ACTIONS = {"play", "step_event", "step_move", "back", "slower", "faster", "restart"}
EDIT_ACTIONS = {"toggle_wall", "place_robot", "place_target", "generate", "clear", "undo", "redo"}

ARROWS = [
    Binding(key, f"arrow({dx}, {dy})", "", show=False)
    for key, dx, dy in (("up", 0, 1), ("down", 0, -1), ("left", -1, 0), ("right", 1, 0))
]


class InterceptApp(App[None]):
    """Watch, edit and evade on one world."""

    TITLE = "Intercept"
    CSS_PATH = "app.tcss"
    COMMANDS = App.COMMANDS | {InterceptCommands}

    BINDINGS = [
        Binding("space", "play", "Play", tooltip="Play or pause"),
        Binding("s", "step_event", "Event", tooltip="Reveal one search event"),
        Binding("m", "step_move", "Move", tooltip="Finish the search and play the move"),
        Binding("b,backspace", "back", "Back", tooltip="Back one move"),
        Binding("left_square_bracket", "slower", "Slower", show=False),
        Binding("right_square_bracket", "faster", "Faster", show=False),
        Binding("r", "restart", "Restart", show=False),
        Binding("space", "toggle_wall", "Wall", tooltip="Toggle the obstacle under the cursor"),
        Binding("r", "place_robot", "Robot", tooltip="Put the robot at the cursor"),
        Binding("t", "place_target", "Target", tooltip="Put the target at the cursor"),
        Binding("g", "generate('random')", "Random", tooltip="Random obstacles"),
        Binding("z", "generate('maze')", "Maze", tooltip="Generate a maze"),
        Binding("x", "clear", "Clear map", show=False),
        Binding("u", "undo", "Undo", show=False),
        Binding("y", "redo", "Redo", show=False),
        Binding("e", "toggle_edit", "Edit", tooltip="Edit the world / back to watching"),
        Binding("v", "toggle_evade", "Evade", tooltip="You are the target: steer with arrows"),
        Binding("n", "toggle_narration", "Narration", show=False),
        Binding("ctrl+s", "save", "Save", show=False),
        Binding("ctrl+o", "load", "Load", show=False),
        Binding("ctrl+t", "change_theme", "Theme", show=False),
        Binding("escape", "focus_grid", "Focus grid", show=False),
        Binding("question_mark,f1", "help", "Help"),
        Binding("q", "quit", "Quit"),
        *ARROWS,
    ]

    mode: reactive[str] = reactive("watch", bindings=True, init=False)
    playing: reactive[bool] = reactive(False, bindings=True, init=False)

    def __init__(self, scenario: Scenario, limits: Limits = UI_LIMITS, root: Path | None = None,
                 present: bool = False) -> None:
        """``root``: served to a browser (``intercept serve``): files only inside that folder,
        no file contents in messages, overwrites and nothing run from a scenario's code.
        ``present``: projector mode (high contrast, cells two characters wide, slower)."""
        super().__init__()
        self.serving = root is not None
        self.session = Session(scenario, make_planner=planner_factory(limits),
                               time_limit=limits.seconds, root=root)
        self.session.planner()  # a bad planner or parameter fails here, before the app runs
        self.present = present
        self.cursor = scenario.world.robot
        self._stroke_obstacle: bool | None = None
        self._generated = 0
        self._timer: Timer | None = None
        self._new_episode()

    # -- the episode ---------------------------------------------------------------------

    @property
    def editor(self) -> WorldEditor:
        return self.session.editor

    @property
    def scenario(self) -> Scenario:
        return self.session.scenario

    @property
    def episode(self) -> Episode:
        return self.playback.episode

    def _new_episode(self) -> None:
        """A fresh episode on the edited world with the current planner and policy, at the
        speed chosen so far."""
        speed = self.playback.speed if hasattr(self, "playback") else (
            PRESENT_SPEED if self.present else None)
        policy = Steered() if self.mode == "evade" else None
        self.playback = Playback(self.session.episode(policy=policy))
        if speed is not None:
            self.playback.speed = speed
        self._announced = None

    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="body"):
            yield GridView(id="grid")
            with VerticalScroll(id="sidebar"):
                yield StatsPanel(id="stats")
                yield SettingsPanel(self.session.planner_name, self.session.planner_params,
                                    self.session.target_policy)
                yield Legend(id="legend")
            with VerticalScroll(id="narration"):
                yield Markdown(self._narration_text(), id="narration-text")
        yield Footer(compact=True)

    def on_mount(self) -> None:
        self._timer = self.set_interval(1 / TICKS_PER_SECOND, self._tick, pause=True)
        self.query_one("#narration").display = False
        if self.present:
            self.theme = PRESENT_THEME
            self.query_one(GridView).magnify = PRESENT_MAGNIFY
        self.query_one(GridView).focus()
        self._refresh_view()
        for notice in self.scenario.world.notices:
            self.notify(notice, title="Intercept")

    def _narration_text(self) -> str:
        # By name: a plug-in's planner object is a proxy to its worker process.
        return planner_explanation(planner_info(self.session.planner_name, self.session.limits))

    # -- drawing -------------------------------------------------------------------------

    def _scene(self) -> TerminalScene:
        episode = self.episode
        if self.mode == "edit":  # the world being edited: its starts, no search
            world = episode.world
            return TerminalScene(world.grid, world.robot, world.target, cursor=self.cursor)
        return TerminalScene(episode.world.grid, episode.robot, episode.target,
                             self.playback.overlay, episode.trail("robot"), episode.trail("target"))

    def _refresh_view(self) -> None:
        self.query_one(GridView).show(self._scene())
        self.query_one(StatsPanel).show(self.playback.stepper, self.mode, self._speed_text())
        self.sub_title = self._title()
        self._announce_if_ended()

    def _speed_text(self) -> str:
        return self.playback.speed_label + (" (playing)" if self.playing else "")

    def _title(self, readout: str = "") -> str:
        return f"{self.session.planner_name} vs {self.episode.policy.name} ({self.mode}){readout}"

    def _announce_if_ended(self) -> None:
        """Tell the user once how the episode ended (a planner error included) and stop."""
        ending = self.episode.ending
        if ending is not None and ending is not self._announced:
            self._announced = ending
            self.playing = False
            if ending.caught:
                self.notify(f"Caught! {ending.reason}", title="Intercept")
            else:
                self.notify(ending.reason, title="Episode ended", severity="error")

    # -- modes ---------------------------------------------------------------------------

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action in WATCH_ACTIONS:
            return self.mode != "edit"
        if action in EDIT_ACTIONS:
            return self.mode == "edit"
        return True

    def watch_mode(self, old: str, new: str) -> None:
        self.playing = False
        if "evade" in (old, new):
            self._new_episode()
            self._show_settings()
        if new == "edit":
            self.cursor = self.episode.world.robot
        self._refresh_view()

    def watch_playing(self, playing: bool) -> None:
        """The timer runs while playing; pausing here (a mode change, an ending) pauses the
        playback too."""
        if not playing:
            self.playback.playing = False
        if self._timer is None:
            return
        if playing:
            self._timer.resume()
        else:
            self._timer.pause()

    def action_toggle_edit(self) -> None:
        self.mode = "watch" if self.mode == "edit" else "edit"

    def action_toggle_evade(self) -> None:
        self.mode = "watch" if self.mode == "evade" else "evade"
        if self.mode == "evade":
            self.notify("You are the target: arrow keys move it, the robot replies.")

    def action_toggle_narration(self) -> None:
        pane = self.query_one("#narration")
        pane.display = not pane.display

    def action_focus_grid(self) -> None:
        self.query_one(GridView).focus()

    def action_help(self) -> None:
        self.push_screen(HelpScreen(self.help_markdown()))

    def help_markdown(self) -> str:
        """The key reference, from the bindings so it cannot drift from them."""
        lines = ["# Intercept", "",
                 "A robot replans its search before every move to catch a moving target.",
                 "Shift+arrows or the mouse wheel pan, right-drag pans, `+`/`-` zoom, "
                 "`0` fits the map, `f` follows the robot. Ctrl+P opens the command palette.", "",
                 "| key | action | when |", "|---|---|---|"]
        for binding in self.BINDINGS:
            if isinstance(binding, Binding) and binding.description:
                keys = binding.key.replace(",", ", ")
                name = binding.action.partition("(")[0]
                when = ("watch, evade" if name in WATCH_ACTIONS
                        else "edit" if name in EDIT_ACTIONS else "always")
                lines.append(f"| `{keys}` | {binding.tooltip or binding.description} | {when} |")
        lines += ["", "Arrows: pan (watch), steer the target (evade), move the cursor (edit).",
                  "In edit mode a click toggles a wall and a drag paints (or erases) a stroke."]
        return "\n".join(lines)

    # -- watching ------------------------------------------------------------------------

    def action_play(self) -> None:
        if self.episode.finished:
            self.notify("The episode has ended: r restarts, b goes back.", severity="warning")
            return
        self.playback.toggle_play()
        self.playing = self.playback.playing

    def _tick(self) -> None:
        if self.playback.advance(1 / TICKS_PER_SECOND):
            self._refresh_view()
        self.playing = self.playback.busy  # a move's search going on in the background too

    def _after_key(self) -> None:
        self.playing = self.playback.busy
        self._refresh_view()

    def action_step_event(self) -> None:
        self.playback.step_event()
        self._after_key()

    def action_step_move(self) -> None:
        self.playback.step_move()
        self._after_key()

    def action_back(self) -> None:
        self.playback.back()
        self._after_key()

    def action_restart(self) -> None:
        self.playback.restart()
        self._after_key()

    def action_slower(self) -> None:
        self.playback.slower()
        self._refresh_view()

    def action_faster(self) -> None:
        self.playback.faster()
        self._refresh_view()

    def action_arrow(self, dx: int, dy: int) -> None:
        grid = self.query_one(GridView)
        if self.mode == "edit":
            x, y = self.cursor[0] + dx, self.cursor[1] + dy
            if self.editor.in_bounds((x, y)):
                self.cursor = (x, y)
                grid.reveal(self.cursor)
                self._refresh_view()
        elif self.mode == "evade":
            policy = self.episode.policy
            assert isinstance(policy, Steered)
            policy.press((dx, dy))
            if not self.playing:
                self.playback.step_move()
                self._refresh_view()
        else:
            grid.action_pan(dx, dy)

    # -- settings ------------------------------------------------------------------------

    @on(SettingsPanel.Changed)
    def settings_changed(self, event: SettingsPanel.Changed) -> None:
        try:
            self._apply_settings(event.planner, event.params, event.policy)
        except ValueError as error:
            self.notify(str(error), title="Settings not applied", severity="error")

    def _apply_settings(self, name: str, params: dict[str, Any], policy_name: str) -> None:
        """The session builds the new planner and policy first, so a bad value changes nothing.
        The keyboard policy means evade mode; the chosen policy waits for its return."""
        policy = None if policy_name == "keyboard" else policy_name
        self.session.choose(planner=name, params=params, policy=policy)
        if policy_name == "keyboard":
            self.mode = "evade"
        elif self.mode == "evade":
            self.mode = "watch"
        self._use_session_choice()

    def _show_settings(self) -> None:
        """Bring the settings panel in line with choices made elsewhere (a file, evade mode)."""
        policy = "keyboard" if self.mode == "evade" else self.session.target_policy
        self.run_worker(self.query_one(SettingsPanel).show(
            self.session.planner_name, self.session.planner_params, policy))

    def _use_session_choice(self) -> None:
        self._new_episode()
        self.query_one("#narration-text", Markdown).update(self._narration_text())
        self._refresh_view()

    # -- editing -------------------------------------------------------------------------

    def _edited(self) -> None:
        """The world changed: start a fresh episode on it."""
        self.session.world_edited()
        self._new_episode()
        self._refresh_view()

    def action_toggle_wall(self) -> None:
        if self.editor.paint([self.cursor], obstacle=not self.editor.blocked[self.cursor]):
            self._edited()

    def action_place_robot(self) -> None:
        self._place("robot")

    def action_place_target(self) -> None:
        self._place("target")

    def _place(self, who: str) -> None:
        if self.editor.place(who, self.cursor):
            self._edited()
        else:
            self.notify(f"The {who} needs a free cell apart from the other one.",
                        severity="warning")

    def action_generate(self, kind: str) -> None:
        self._generated += 1  # each press a new map, the same ones every session
        self.editor.generate(kind, seed=self.scenario.seed + self._generated)
        self._edited()

    def action_clear(self) -> None:
        self.editor.clear()
        self._edited()

    def action_undo(self) -> None:
        if self.editor.undo():
            self._edited()

    def action_redo(self) -> None:
        if self.editor.redo():
            self._edited()

    @on(GridView.CellPressed)
    def cell_pressed(self, event: GridView.CellPressed) -> None:
        if self.mode != "edit":
            return
        self.cursor = event.cell
        self._stroke_obstacle = not bool(self.editor.blocked[event.cell])
        self.editor.begin_stroke()
        self._paint_stroke(event.cell)

    @on(GridView.CellDragged)
    def cell_dragged(self, event: GridView.CellDragged) -> None:
        if self.mode == "edit" and self._stroke_obstacle is not None:
            self.cursor = event.cell
            self._paint_stroke(event.cell)

    @on(GridView.DragEnded)
    def drag_ended(self) -> None:
        if self._stroke_obstacle is not None:
            self.editor.end_stroke()
            self._stroke_obstacle = None

    def _paint_stroke(self, cell: tuple[int, int]) -> None:
        assert self._stroke_obstacle is not None
        if self.editor.paint([cell], obstacle=self._stroke_obstacle):
            self._edited()
        else:
            self._refresh_view()

    @on(GridView.CellHovered)
    def cell_hovered(self, event: GridView.CellHovered) -> None:
        """Show the cell under the mouse and, if the search has seen it, its g, h and f."""
        if event.cell is None:
            self.sub_title = self._title()
            return
        values = self.playback.overlay.values_at(event.cell)
        readout = "" if values is None else "  g={:.1f} h={:.1f} f={:.1f}".format(*values)
        self.sub_title = self._title(f"  {event.cell}{readout}")

    # -- files ---------------------------------------------------------------------------

    def _default_path(self) -> str:
        recent = self.editor.recent[0] if self.editor.recent else self.editor.map_path
        return str(recent) if recent is not None else "map.txt"

    def action_save(self) -> None:
        self.push_screen(PathScreen("Save the map (.txt, .map, .png) or scenario (.toml) to:",
                                    self._default_path()), self.save_to)

    def action_load(self) -> None:
        self.push_screen(PathScreen("Load a map or scenario from:", self._default_path()),
                         self.load_from)

    def save_to(self, path: str | None) -> None:
        if path is None:
            return
        try:
            target = self.session.inside_root(path)
        except ValueError as error:
            self.notify(str(error), title="Not saved", severity="error")
            return
        if self.serving and target.exists():
            self.push_screen(ConfirmScreen(f"{path} exists. Overwrite it?", "Overwrite", "Keep"),
                             lambda yes: self._save(path) if yes else None)
        else:
            self._save(path)

    def _save(self, path: str) -> None:
        try:
            self.session.save(path)
        except (ValueError, OSError) as error:
            self.notify(self._error_text(error, path), title="Not saved", severity="error")
            return
        self.notify(f"Saved {path}")

    def load_from(self, path: str | None, allow_code: bool = False) -> None:
        if path is None:
            return
        before = self.session.scenario
        try:
            self.session.load(path, allow_code=allow_code)
            self.session.planner()
            self.session.policy()
        except CodeNotAllowed as refused:
            self._ask_to_run(path, refused)
            return
        except (ValueError, OSError) as error:
            message = self._error_text(error, path)
            if self.session.scenario.world is not before.world:  # the world came, the planner not
                self.session.choose(before.planner, before.planner_params,
                                    before.target_policy, before.policy_params)
                self.notify(f"{message}; keeping the current planner and target", severity="error")
            else:
                self.notify(message, title="Not loaded", severity="error")
                return
        self.cursor = self.editor.robot
        self._use_session_choice()
        self._show_settings()
        self.notify("; ".join((f"Loaded {Path(path).name}", *self.scenario.world.notices)))

    def _ask_to_run(self, path: str, refused: CodeNotAllowed) -> None:
        """A scenario that names planner code: ask the user (never a browser's visitor)."""
        if self.serving:
            self.notify(f"{Path(path).name} names planner code ({refused.code.name}), which is "
                        "not run here", title="Not loaded", severity="error")
            return
        self.push_screen(
            ConfirmScreen(f"{Path(path).name} runs the Python file {refused.code}. "
                          "Run it? Only if you trust it.", "Run it", "Cancel"),
            lambda yes: self.load_from(path, allow_code=True) if yes else None)

    def _error_text(self, error: Exception, path: str) -> str:
        """The error for the user; when served, without anything read from the file (a
        message may quote the line it could not read)."""
        if not self.serving:
            return str(error)
        if isinstance(error, OutsideRoot):
            return str(error)
        return f"{Path(path).name}: not a map or scenario this app can use"

    # -- quitting ------------------------------------------------------------------------

    async def action_quit(self) -> None:
        if not self.editor.dirty:
            self.exit()
            return
        self.push_screen(ConfirmQuitScreen(), lambda quit_: self.exit() if quit_ else None)
