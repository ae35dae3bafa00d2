"""Watch: the planner's search animated event by event, paced by the engine's Playback, and
the planner and its parameters set live."""

from __future__ import annotations

from typing import Any

from game.engine.controllers.actions import WATCH
from game.engine.controllers.base import EpisodeController, Prompt, Row
from game.engine.episode import Episode
from game.engine.guard import planner_info
from game.engine.legend import DRAWN, NO_SEARCH, reports_no_search, searched
from planners.errors import InterceptError
from planners.maps.grid import Cell
from planners.registry import PlannerError, planner_names, planner_parameters

N_FACTOR = 1.25


class WatchController(EpisodeController):
    mode = WATCH
    name = "Watch"

    #: Where the chase stood before the last change of planner ("resume" goes on from there).
    resume_from: tuple[Cell, Cell] | None = None

    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        return self.session.episode(self.session.planner(), self.session.policy(), start=start)

    # -- pacing -------------------------------------------------------------------------------

    def do_play(self) -> None:
        if self.episode.finished:
            ending = self.episode.ending
            assert ending is not None
            self.host.notify(f"The episode has ended ({ending.reason}): restart, or go back "
                             "a move", error=not ending.caught)
            return
        self.playback.toggle_play()

    def do_step_event(self) -> None:
        self.playback.step_event()

    def do_step_move(self) -> None:
        self.playback.step_move()

    def do_faster(self) -> None:
        self.playback.faster()

    def do_slower(self) -> None:
        self.playback.slower()

    # -- the planner --------------------------------------------------------------------------

    def do_next_planner(self) -> None:
        self.session.next_planner(1)
        self.planner_changed()

    def do_previous_planner(self) -> None:
        self.session.next_planner(-1)
        self.planner_changed()

    def do_next_target(self) -> None:
        self.session.next_target()
        self.planner_changed()

    def do_larger_n(self) -> None:
        self._scale_nodes(N_FACTOR)

    def do_smaller_n(self) -> None:
        self._scale_nodes(1 / N_FACTOR)

    def _scale_nodes(self, factor: float) -> None:
        n = self.session.node_limit()
        if n is None:
            self.host.notify(f"{self.session.planner_name} has no node limit n")
            return
        changed = round(n * factor)
        self.session.set_node_limit(changed if changed != n else n + (1 if factor > 1 else -1))
        self.planner_changed()

    def planner_changed(self) -> None:
        """Restart with the session's new choice; a chase under way can go on from where it
        stood instead (the "resume" action)."""
        episode = self.episode
        self.resume_from = ((episode.robot, episode.target)
                            if episode.moves and not episode.finished else None)
        self.rebuild()

    def do_resume(self) -> None:
        if self.resume_from is None:
            self.host.notify("Nothing to go on from: this follows a change of planner or "
                             "parameters made during a chase", error=True)
            return
        start, self.resume_from = self.resume_from, None
        self.rebuild(start)

    def setting_line(self, name: str) -> str:
        """A planner and its parameters as the editor writes them: ``name key=value ...``."""
        values = self.session.parameters_of(name)
        return " ".join([name, *(f"{key}={value}" for key, value in values.items())])

    def do_edit_planner(self) -> None:
        """A prompt with every registered planner (Up/Down) and its parameters as text."""
        params = planner_parameters(planner_info(self.session.planner_name, self.session.limits))
        types = ", ".join(f"{p.name}: {p.kind.__name__}" for p in params) or "no parameters"
        self.host.ask(Prompt(
            f"Planner ({types}; Enter restarts, Shift+Enter goes on from here)",
            self.setting_line(self.session.planner_name),
            lambda text: self.apply_setting(text, restart=True),
            [self.setting_line(name) for name in planner_names()],
            alternate=lambda text: self.apply_setting(text, restart=False),
        ))

    def apply_setting(self, text: str, restart: bool) -> None:
        """Choose ``name key=value ...``; the session checks every value first, so a bad one
        is reported and changes nothing."""
        name, *pairs = text.split() or [""]
        params: dict[str, Any] = {}
        try:
            current = self.session.parameters_of(name)
            for pair in pairs:
                key, equals, value = pair.partition("=")
                if not equals:
                    raise PlannerError(f"write parameters as key=value, not {pair!r}")
                if key not in current or str(current[key]) != value:  # only what was edited:
                    params[key] = value  # a default such as None is not text to convert back
            self.session.choose(planner=name, params=params)
        except (InterceptError, TypeError) as error:  # PlannerError: a bad name, key or value
            self.host.notify(str(error), error=True)
            return
        if restart:
            self.rebuild()
        else:
            self.continue_here()

    # -- panel --------------------------------------------------------------------------------

    def speed_row(self) -> Row:
        playback = self.playback
        state = ("ended" if playback.finished else "playing" if playback.playing
                 else "finishing this move" if playback.finishing else "paused")
        return (f"Speed: {playback.speed_label} ({state})", "dim")

    def move_rows(self) -> list[Row]:
        """Expansions and milliseconds of the move being planned, else of the last one, and
        which move's search the overlay shows when the last move searched nothing."""
        stepper = self.playback.stepper
        planning = stepper.planning()
        if planning is not None:
            expansions, seconds = planning
            return [(f"This move: {searched(expansions)}, {seconds * 1000.0:.2f} ms", "text")]
        last = stepper.last_round
        if last is None:
            return [("This move: not planned yet", "text")]
        rows: list[Row] = [(f"Last move: {searched(last.expansions)}, "
                            f"{last.seconds * 1000.0:.2f} ms", "text")]
        shown = stepper.searched_round
        if stepper.researching:
            rows.append((f"  drawing move {last.number}'s search again...", "dim"))
        elif shown is not None and shown is not last:
            rows.append((f"  no search: it follows the path of move {shown.number}", "dim"))
            rows.append((f"  drawn: move {shown.number}'s search, {searched(shown.expansions)}",
                         "dim"))
        return rows

    def search_rows(self) -> list[Row]:
        overlay = self.playback.overlay
        sizes = overlay.sizes()
        rows: list[Row] = [
            (f"{DRAWN.capitalize()}: OPEN {sizes['open']}   EXPANDED {sizes['expanded']}   "
             f"OUTER {sizes['outer']}", "text")]
        if reports_no_search(overlay, self.playback.stepper.last_round is not None):
            rows.append((f"  ({NO_SEARCH})", "dim"))
        if overlay.full_after is not None:
            rows.append((f"OPEN full after {_expansions(overlay.full_after)}", "text"))
        if overlay.learned:
            rows.append((f"Learned h values: {len(overlay.learned)}", "text"))
        return rows

    def panel(self) -> list[Row]:
        params = self.episode.planner.parameters()
        return [
            ("Planner: " + self.session.planner_name, "title"),
            *[(f"  {k} = {v}", "text") for k, v in params.items()],
            (f"Target: {self.session.target_policy}", "text"),
            self.speed_row(),
            *self.status_rows(),
            *self.move_rows(),
            *self.search_rows(),
        ]


def _expansions(count: int) -> str:
    return f"{count} expansion" if count == 1 else f"{count} expansions"
