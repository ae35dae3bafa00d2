"""The Intercept terminal app: watch a planner chase the target, edit the world, evade the
planner as the target or race it as the robot.

The engine's :class:`Session` owns what is played (the edited world, the planner and target
chosen) and a :class:`Playback` paces its episode; the app turns keys, clicks and timer ticks
into calls on them, and widgets only draw what they are handed. Errors from user input or
plug-in planners become notifications.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

from textual import on, work
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, VerticalScroll
from textual.keys import KEY_DISPLAY_ALIASES, format_key
from textual.reactive import reactive
from textual.timer import Timer
from textual.widgets import Footer, Header, Markdown

from game.engine import planner_output
from game.engine.editor import WorldEditor, parse_size
from game.engine.episode import Episode
from game.engine.guard import UI_LIMITS, Limits, planner_factory, planner_info
from game.engine.playback import PRESENT_SPEED, Playback
from game.engine.race import Result, comparison_runs, play_to_end, player_move
from game.engine.replay import Replay
from game.engine.scores import ScoreBook
from game.engine.session import OutsideRoot, Session
from planners.errors import InterceptError
from planners.maps.grid import Cell
from planners.maps.scenario import CodeNotAllowed, Scenario
from planners.registry import is_builtin
from planners.targets import Steered
from tui.editing import Gesture, Tools
from tui.export import (
    export_path,
    save_episode_gif,
    save_scene_png,
    screenshot_directory,
)
from tui.grid_view import GridView
from tui.modes import ROBOT_KEYS, evade_ending, mode_rows, new_episode
from tui.palette_commands import InterceptCommands
from tui.panels import Legend, SettingsPanel, StatsPanel, planner_explanation
from tui.present import PRESENT_MAGNIFY, PRESENT_THEME
from tui.render import TerminalScene
from tui.screens import ConfirmQuitScreen, ConfirmScreen, HelpScreen, PathScreen

TICKS_PER_SECOND = 20
RACE_POLICY = "minimax"  # what the settings panel shows as the target during a race

#: Actions by the modes they make sense in (everything else works everywhere).
PACED_ACTIONS = {"play", "step_event", "step_move", "slower", "faster"}  # watch, evade
EPISODE_ACTIONS = {"back", "restart", "export_gif", "resume"}  # watch, evade, race
PLAYER_ACTIONS = {"player"}  # evade, race
EDIT_ACTIONS = {"toggle_wall", "place_robot", "place_target", "generate", "clear", "undo", "redo",
                "resize", "brush", "density"}

ARROWS = [
    Binding(key, f"arrow({dx}, {dy})", "", show=False)
    for key, dx, dy in (("up", 0, 1), ("down", 0, -1), ("left", -1, 0), ("right", 1, 0))
]
PLAYER_KEYS = [
    Binding(key, f"player({dx}, {dy})", "", show=False) for key, (dx, dy) in ROBOT_KEYS.items()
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
        Binding("k", "resume", "Go on", show=False,
                tooltip="After a change of planner or parameters: go on from where the chase "
                        "stood, not from the start"),
        Binding("space", "toggle_wall", "Wall", tooltip="Toggle the obstacle under the cursor"),
        Binding("r", "place_robot", "Robot", tooltip="Put the robot at the cursor"),
        Binding("t", "place_target", "Target", tooltip="Put the target at the cursor"),
        Binding("g", "generate('random')", "Random", tooltip="Random obstacles"),
        Binding("z", "generate('maze')", "Maze", tooltip="Generate a maze"),
        Binding("o", "generate('rooms')", "Rooms", tooltip="Generate rooms and doors"),
        Binding("left_square_bracket", "brush(-1)", "Smaller brush", show=False),
        Binding("right_square_bracket", "brush(1)", "Bigger brush", show=False),
        Binding("comma", "density(-1)", "Fewer random obstacles", show=False),
        Binding("full_stop", "density(1)", "More random obstacles", show=False),
        Binding("x", "clear", "Clear map", show=False),
        Binding("u", "undo", "Undo", show=False),
        Binding("y", "redo", "Redo", show=False),
        Binding("ctrl+r", "resize", "Resize", show=False, tooltip="Resize the map"),
        Binding("e", "toggle_edit", "Edit", tooltip="Edit the world / back to watching"),
        Binding("v", "toggle_evade", "Evade", tooltip="You are the target: steer with arrows"),
        Binding("c", "toggle_race", "Race",
                tooltip="You are the robot: arrows or the numpad (1-9) against the minimax target"),
        Binding("f5,p", "export_png", "PNG", show=False,
                tooltip="Save a PNG of the whole map in the working directory"),
        Binding("f6,P", "export_gif", "GIF", show=False,
                tooltip="Save a GIF of the episode (trails) in the working directory"),
        Binding("shift+f6,G", "export_gif(True)", "GIF with searches", show=False,
                tooltip="Save a GIF of the episode with the search that decided each move"),
        Binding("n", "toggle_narration", "Narration", show=False),
        Binding("ctrl+s", "save", "Save", show=False),
        Binding("ctrl+o", "load", "Load", show=False),
        Binding("ctrl+t", "change_theme", "Theme", show=False),
        Binding("escape", "escape", "Stop search", show=False,
                tooltip="Stop the search being planned (else give the grid the keys)"),
        Binding("question_mark,f1", "help", "Help"),
        Binding("q", "quit", "Quit"),
        *ARROWS,
        *PLAYER_KEYS,
    ]

    mode: reactive[str] = reactive("watch", bindings=True, init=False)
    playing: reactive[bool] = reactive(False, bindings=True, init=False)

    def __init__(self, scenario: Scenario, limits: Limits = UI_LIMITS, root: Path | None = None,
                 present: bool = False, scores: ScoreBook | None = None) -> None:
        """``root``: served to a browser (``intercept serve``): files only inside that folder
        (pictures are saved there too), no file contents in messages, overwrites and nothing
        run from a scenario's code. ``present``: projector mode (high contrast, cells two
        characters wide, slower). ``scores``: the best evade scores (default: the user's)."""
        super().__init__()
        self.serving = root is not None
        self.session = Session(scenario, scores if scores is not None else ScoreBook(),
                               make_planner=planner_factory(limits), time_limit=limits.seconds,
                               root=root)
        self.session.planner()  # a bad planner or parameter fails here, before the app runs
        self.present = present
        self.cursor = scenario.world.robot
        self._gesture: Gesture | None = None
        self.tools = Tools()
        self._generated = 0
        self._timer: Timer | None = None
        #: After a race: the planner's (and the optimum's) runs on its scene; None while running.
        self.race_results: list[Result] | None = None
        self._race_stop = threading.Event()  # set: the running comparison stops
        #: Where the chase stood before the last change of planner (k goes on from there).
        self._resume: tuple[Cell, Cell] | None = None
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

    def _new_episode(self, start: tuple[Cell, Cell] | None = None) -> None:
        """A fresh episode on the edited world with the current planner and policy (from
        ``start`` when given), at the speed chosen so far; a search still running stops."""
        speed = self.playback.speed if hasattr(self, "playback") else (
            PRESENT_SPEED if self.present else None)
        if hasattr(self, "playback"):
            self.playback.cancel()
        self.playback = Playback(new_episode(self.mode, self.session, start))
        if speed is not None:
            self.playback.speed = speed
        self._announced = None
        self.race_results = None
        self._race_stop.set()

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
        log = planner_output.log_path()
        if log is not None and not is_builtin(self.scenario.planner):
            where = "a log on the server" if self.serving else str(log)
            self.notify(f"The plug-in's prints go to {where}", title="Intercept")

    def on_unmount(self) -> None:
        self._race_stop.set()  # a race comparison still running ends with the app

    def _narration_text(self) -> str:
        # By name: a plug-in's planner object is a proxy to its worker process.
        return planner_explanation(planner_info(self.session.planner_name, self.session.limits))

    # -- drawing -------------------------------------------------------------------------

    def _scene(self) -> TerminalScene:
        episode = self.episode
        if self.mode == "edit":  # the world being edited: its starts, no search
            world = episode.world
            robot, target = world.robot, world.target
            gesture = self._gesture
            if gesture is not None and gesture.carrying and world.grid.is_free(gesture.last):
                robot, target = ((gesture.last, target) if gesture.carrying == "robot"
                                 else (robot, gesture.last))
            return TerminalScene(world.grid, robot, target, cursor=self.cursor)
        overlay = None if self.mode == "race" else self.playback.overlay
        route = self.race_results[0].trail if self.race_results else ()
        return TerminalScene(episode.world.grid, episode.robot, episode.target, overlay,
                             episode.trail("robot"), episode.trail("target"), route=route)

    def _refresh_view(self) -> None:
        self.query_one(GridView).show(self._scene())
        progress = self.playback.progress()  # a search running in the background
        rows = (self.tools.rows() if self.mode == "edit"
                else [*([("search", progress)] if progress else []),
                      *mode_rows(self.mode, self.session, self.episode, self.race_results)])
        self.query_one(StatsPanel).show(self.playback.stepper, self.mode, self._speed_text(), rows)
        self.sub_title = self._title()
        self._announce_if_ended()

    def _speed_text(self) -> str:
        return self.playback.speed_label + (" (playing)" if self.playing else "")

    def _title(self, readout: str = "") -> str:
        return f"{self.session.planner_name} vs {self.episode.policy.name} ({self.mode}){readout}"

    def _announce_if_ended(self) -> None:
        """Tell the user once how the episode ended (a planner error included) and stop."""
        ending = self.episode.ending
        if ending is None or ending is self._announced:
            return
        self._announced = ending
        self.playing = False
        if self.mode == "race":
            self._compare_race(self.episode)
        said = evade_ending(self.session, self.episode) if self.mode == "evade" else None
        if said is not None:
            self.notify(said[0], title="Evade", severity=said[1])
        elif ending.caught:
            self.notify(f"Caught! {ending.reason}", title="Intercept")
        else:
            self.notify(ending.reason, title="Episode ended", severity="error")

    def _compare_race(self, episode: Episode) -> None:
        """Build the planner's (and the oracle's) runs of the race's scene here, then play
        them off the UI thread: on a big map that takes a while and the app keeps answering.
        A new race stops a comparison still running."""
        def report(text: str) -> None:
            self.notify(text, severity="error")

        try:
            runs = comparison_runs(self.session, episode.moves, report)
        except InterceptError as error:  # the chosen planner cannot be built
            report(f"the comparison failed: {error}")
            self._race_compared(episode, [])
            return
        self._race_stop.set()
        self._race_stop = threading.Event()
        self._chase_runs(episode, runs, self._race_stop)

    @work(thread=True, group="race")
    def _chase_runs(self, episode: Episode, runs: list[tuple[str, Episode]],
                    stop: threading.Event) -> None:
        results: list[Result] = []
        for label, run in runs:
            try:
                result = play_to_end(label, run, stop)
            except Exception as error:  # a plug-in planner's fault must not crash the app
                self.call_from_thread(self.notify, f"{label} failed: {type(error).__name__}: "
                                      f"{error}", severity="error")
                continue
            if result is None:  # stopped: a new race began
                return
            results.append(result)
        self.call_from_thread(self._race_compared, episode, results)

    def _race_compared(self, episode: Episode, results: list[Result]) -> None:
        if episode is self.episode and self.mode == "race":
            self.race_results = results
            self._refresh_view()

    # -- modes ---------------------------------------------------------------------------

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action in PACED_ACTIONS:
            return self.mode in ("watch", "evade")
        if action in EPISODE_ACTIONS:
            return self.mode != "edit"
        if action in PLAYER_ACTIONS:
            return self.mode in ("evade", "race")
        if action in EDIT_ACTIONS:
            return self.mode == "edit"
        return True

    def watch_mode(self, old: str, new: str) -> None:
        self.playing = False
        if {"evade", "race"} & {old, new}:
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

    def action_toggle_race(self) -> None:
        self.mode = "watch" if self.mode == "race" else "race"
        if self.mode == "race":
            self.notify("You are the robot: arrows or 1-9 (numpad) move, 5 stays. Catch the "
                        "target, then see how the planner did on the same scene.")

    def action_toggle_narration(self) -> None:
        pane = self.query_one("#narration")
        pane.display = not pane.display

    def action_escape(self) -> None:
        if self.playback.cancel():
            self.notify("Search stopped: this move will be planned again")
            self._after_key()
        else:
            self.action_focus_grid()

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
                keys = ", ".join(f"`{key_display(key)}`"
                                 for key in binding.key.split(","))
                name = binding.action.partition("(")[0]
                when = ("watch, evade" if name in PACED_ACTIONS
                        else "watch, evade, race" if name in EPISODE_ACTIONS
                        else "edit" if name in EDIT_ACTIONS else "always")
                lines.append(f"| {keys} | {binding.tooltip or binding.description} | {when} |")
        lines += ["", "Arrows: pan (watch), steer the target (evade), move the robot (race), "
                  "move the cursor (edit). In a race 1-9 move like the numpad (5 stays); in evade "
                  "5 waits.",
                  "In edit mode a click toggles a wall and a drag paints (or erases) a line; "
                  "dragging the robot or the target moves it."]
        return "\n".join(lines)

    # -- watching ------------------------------------------------------------------------

    def action_play(self) -> None:
        if self.episode.finished:
            self.notify("The episode has ended: r restarts, b goes back.", severity="warning")
            return
        self.playback.toggle_play()
        self.playing = self.playback.playing

    def _tick(self) -> None:
        if not self.query(GridView):  # a last tick while the app closes: nothing to draw on
            return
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
        self.race_results = None  # the race goes on: it is compared again when it ends
        self._after_key()

    def action_restart(self) -> None:
        """Watching replays the same episode; a player's episode starts afresh (a new
        keyboard target, so old key presses are not replayed)."""
        if self.mode in ("evade", "race"):
            self._new_episode()
        else:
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
        elif self.mode in ("evade", "race"):
            self.action_player(dx, dy)
        else:
            grid.action_pan(dx, dy)

    def action_player(self, dx: int, dy: int) -> None:
        """The player's move: the target's in evade (4 directions or stay), the robot's in a
        race (8 directions or stay); the other side replies."""
        episode = self.episode
        if episode.finished:
            self.notify("The episode has ended: r plays again.", severity="warning")
            return
        if self.mode == "evade":
            if dx and dy:
                self.notify("The target moves in 4 directions only.", severity="warning",
                            timeout=1.5)
                return
            policy = episode.policy
            assert isinstance(policy, Steered)
            if dx or dy:
                policy.press((dx, dy))
            if self.playing:  # playing on: the key steers the next move
                return
        elif not player_move(episode, (dx, dy)):
            self.notify("That way is blocked.", severity="warning", timeout=1.5)
            return
        self.playback.step_move()
        self._refresh_view()

    # -- settings ------------------------------------------------------------------------

    @on(SettingsPanel.Changed)
    def settings_changed(self, event: SettingsPanel.Changed) -> None:
        try:
            self._apply_settings(event.planner, event.params, event.policy)
        except InterceptError as error:
            self.notify(str(error), title="Settings not applied", severity="error")
            return
        finally:
            self._show_settings()  # the session's choice, with each planner's own values
        self.action_focus_grid()  # so space plays again instead of reopening the drop-down

    def _apply_settings(self, name: str, params: dict[str, Any], policy_name: str) -> None:
        """The session builds the new planner and policy first, so a bad value changes nothing.
        The keyboard policy means evade mode; the chosen policy waits for its return. A race is
        always against the minimax target: a new planner races on (it is the one compared),
        another target policy goes back to watching."""
        racing_on = self.mode == "race" and policy_name == RACE_POLICY
        policy = None if policy_name == "keyboard" or racing_on else policy_name
        self.session.choose(planner=name, params=params, policy=policy)
        if policy_name == "keyboard":
            self.mode = "evade"
        elif self.mode == "evade" or (self.mode == "race" and not racing_on):
            self.mode = "watch"
        self._use_session_choice()

    def _show_settings(self) -> None:
        """Bring the settings panel in line with choices made elsewhere (a file, evade mode)."""
        policy = {"evade": "keyboard", "race": RACE_POLICY}.get(self.mode,
                                                                self.session.target_policy)
        self.run_worker(self.query_one(SettingsPanel).show(
            self.session.planner_name, self.session.planner_params, policy))

    def _use_session_choice(self) -> None:
        """Restart with the new choice; a chase under way can go on from where it stood (k)."""
        episode = self.episode
        self._resume = ((episode.robot, episode.target)
                        if episode.moves and not episode.finished and self.mode != "edit"
                        else None)
        self._new_episode()
        self.query_one("#narration-text", Markdown).update(self._narration_text())
        self._refresh_view()
        if self._resume is not None:
            self.notify(f"Restarted with {self.session.planner_name}; k goes on from where "
                        f"the chase stood instead (robot {self._resume[0]}, target "
                        f"{self._resume[1]}).")

    def action_resume(self) -> None:
        if self._resume is None:
            self.notify("Nothing to go on from: k follows a change of planner or parameters "
                        "made during a chase.", severity="warning")
            return
        start, self._resume = self._resume, None
        try:
            self._new_episode(start)
        except InterceptError as error:  # the cells are no longer free (the world was edited)
            self.notify(str(error), severity="error")
            return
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
        self.editor.generate(kind, seed=self.scenario.seed + self._generated,
                             density=self.tools.density)
        self._edited()

    def action_brush(self, step: int) -> None:
        self.tools.change_brush(step)
        self._refresh_view()

    def action_density(self, steps: int) -> None:
        self.tools.change_density(steps)
        self._refresh_view()

    def action_clear(self) -> None:
        self.editor.clear()
        self._edited()

    def action_undo(self) -> None:
        if self.editor.undo():
            self._edited()

    def action_redo(self) -> None:
        if self.editor.redo():
            self._edited()

    def action_resize(self) -> None:
        width, height = self.editor.shape
        self.push_screen(PathScreen("Resize the map to WIDTHxHEIGHT:", f"{width}x{height}",
                                    placeholder="WIDTHxHEIGHT"), self.resize_to)

    def resize_to(self, text: str | None) -> None:
        if text is None:
            return
        try:
            width, height = parse_size(text)
            self.editor.resize(width, height)
        except InterceptError as error:
            self.notify(f"Cannot resize to {text!r}: {error}", severity="error")
            return
        self.cursor = self.editor.robot
        self._edited()
        self.query_one(GridView).action_follow()
        self.notify(f"Resized to {width}x{height}")

    @on(GridView.CellPressed)
    def cell_pressed(self, event: GridView.CellPressed) -> None:
        if self.mode != "edit":
            return
        self.cursor = event.cell
        self._gesture = Gesture(self.editor, event.cell, self.tools.brush_size)
        self._after_gesture(self._gesture.start())

    @on(GridView.CellDragged)
    def cell_dragged(self, event: GridView.CellDragged) -> None:
        if self.mode == "edit" and self._gesture is not None:
            self.cursor = event.cell
            self._after_gesture(self._gesture.drag_to(event.cell))

    @on(GridView.DragEnded)
    def drag_ended(self) -> None:
        gesture, self._gesture = self._gesture, None
        if gesture is None:
            return
        changed = gesture.release()
        if gesture.carrying and not changed and gesture.last not in (self.editor.robot,
                                                                     self.editor.target):
            self.notify(f"The {gesture.carrying} needs a free cell apart from the other one.",
                        severity="warning")
        self._after_gesture(changed)

    def _after_gesture(self, changed: bool) -> None:
        if changed:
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
        except InterceptError as error:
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
        except (InterceptError, OSError) as error:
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
        except (InterceptError, OSError) as error:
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

    def _export_error(self, error: Exception, name: str) -> str:
        """A picture not written; when served, without the server's folders in it."""
        if not self.serving:
            return str(error)
        reason = getattr(error, "strerror", None)
        return f"{name} could not be written" + (f" ({reason})" if reason else "")

    # -- pictures ------------------------------------------------------------------------

    def _dark(self) -> bool:
        return self.current_theme.dark

    def action_export_png(self) -> None:
        try:
            path = save_scene_png(self._scene(), self._dark(),
                                  export_path(self.session.map_name, ".png", self.session.root))
        except (OSError, InterceptError) as error:
            self.notify(self._export_error(error, "The PNG"), title="PNG not saved",
                        severity="error")
            return
        self._saved(path, "PNG")

    def action_export_gif(self, searches: bool = False) -> None:
        try:
            replay = Replay.of(self.episode, searches)
        except (RuntimeError, InterceptError) as error:
            self.notify(str(error), title="GIF not saved", severity="error")
            return
        self.notify("Writing the GIF" + (" with each move's search" if searches else "") + "...",
                    title="GIF")
        self._write_gif(replay, export_path(self.session.map_name, ".gif", self.session.root),
                        self._dark())

    @work(thread=True, group="export")
    def _write_gif(self, replay: Replay, path: Path, dark: bool) -> None:
        """Off the UI thread: a long episode makes up to a couple of hundred pictures (and
        runs its searches again for the searches' GIF)."""
        try:
            frames = save_episode_gif(replay, dark, path)
        except (OSError, InterceptError) as error:
            self.call_from_thread(self.notify, self._export_error(error, path.name),
                                  title="GIF not saved", severity="error")
            return
        self.call_from_thread(self._saved, path, "GIF", f" ({frames} frames)")

    def _saved(self, path: Path, kind: str, detail: str = "") -> None:
        """Say where the picture went; in a browser (``intercept serve``) the user is not at
        the server's folder, so the browser downloads a copy too."""
        shown = path.relative_to(self.session.root) if self.session.root else path
        self.notify(f"Saved {shown}{detail}", title=kind)
        if self.is_web:
            self.deliver_binary(path, save_filename=path.name)

    def deliver_screenshot(self, filename: str | None = None, path: str | None = None,
                           time_format: str | None = None) -> str | None:
        """Textual's SVG screenshot, saved in the working directory like the other pictures
        (its default, ~/Downloads, fails when that folder does not exist)."""
        return super().deliver_screenshot(filename, path or screenshot_directory(), time_format)

    # -- quitting ------------------------------------------------------------------------

    async def action_quit(self) -> None:
        if not self.editor.dirty:
            self.exit()
            return
        self.push_screen(ConfirmQuitScreen(), lambda quit_: self.exit() if quit_ else None)


def key_display(key: str) -> str:
    """A key as a person types it ("[", "?", "ctrl+s", "shift+left"), not Textual's name for
    it (``left_square_bracket``) nor its footer shorthand (``^s``)."""
    *modifiers, name = key.split("+")
    shown = name if name in KEY_DISPLAY_ALIASES else format_key(name)  # "backspace", not "⌫"
    return "+".join([*modifiers, shown.lower() if len(shown) > 1 else shown])
