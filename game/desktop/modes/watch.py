"""Watch: the planner's search animated event by event, paced by the engine's Playback, and
the planner and its parameters set live."""

from __future__ import annotations

from typing import Any

import pygame

from game.desktop.keys import Binding
from game.desktop.modes.base import CANCEL, EpisodeMode, Line
from game.engine.episode import Episode
from game.engine.guard import planner_info
from game.engine.legend import DRAWN, NO_SEARCH, reports_no_search, searched
from planners.errors import InterceptError
from planners.maps.grid import Cell
from planners.registry import PlannerError, planner_names, planner_parameters

N_FACTOR = 1.25


class WatchMode(EpisodeMode):
    name = "Watch"
    hint = "Space play/pause  Right event  N move  Left back  Up/Down speed  E planner  [ ] n"
    bindings = (
        CANCEL,
        Binding((pygame.K_SPACE,), "toggle_play", "Space", "play / pause"),
        Binding((pygame.K_RIGHT,), "step_move", "Shift+Right", "one whole move", shift=True),
        Binding((pygame.K_RIGHT,), "step_event", "Right", "one search event"),
        Binding((pygame.K_n,), "step_move", "N", "one whole move"),
        Binding((pygame.K_LEFT,), "back", "Left", "back one move"),
        Binding((pygame.K_UP,), "faster", "Up", "faster"),
        Binding((pygame.K_DOWN,), "slower", "Down", "slower"),
        Binding((pygame.K_r,), "restart", "R", "restart the episode"),
        Binding((pygame.K_p,), "switch_planner", "P", "next planner", shift=False, args=(1,)),
        Binding((pygame.K_p,), "switch_planner", "Shift+P", "previous planner", shift=True,
                args=(-1,)),
        Binding((pygame.K_RIGHTBRACKET,), "scale_nodes", "]", "larger node limit n",
                args=(N_FACTOR,)),
        Binding((pygame.K_LEFTBRACKET,), "scale_nodes", "[", "smaller node limit n",
                args=(1 / N_FACTOR,)),
        Binding((pygame.K_e,), "edit_planner", "E",
                "choose the planner and edit its parameters"),
    )
    extra_help = (("E, then Enter", "apply and restart"),
                  ("E, then Shift+Enter", "apply and go on from the current cells"))

    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        return self.session.episode(self.session.planner(), self.session.policy(), start=start)

    @property
    def playing(self) -> bool:
        return self.playback.playing

    # -- actions ----------------------------------------------------------------------------

    def action_toggle_play(self) -> None:
        self.playback.toggle_play()

    def action_step_event(self) -> None:
        self.playback.step_event()
        self.changed()

    def action_step_move(self) -> None:
        self.playback.step_move()
        self.changed()

    def action_back(self) -> None:
        self.playback.back()
        self._reported = False
        self.changed()

    def action_faster(self) -> None:
        self.playback.faster()

    def action_slower(self) -> None:
        self.playback.slower()

    def action_switch_planner(self, step: int) -> None:
        self.session.next_planner(step)
        self.rebuild()

    def action_scale_nodes(self, factor: float) -> None:
        n = self.session.node_limit()
        if n is None:
            self.ui.notify(f"{self.session.planner_name} has no node limit n")
            return
        changed = round(n * factor)
        self.session.set_node_limit(changed if changed != n else n + (1 if factor > 1 else -1))
        self.rebuild()

    # -- the planner editor -----------------------------------------------------------------

    def setting_line(self, name: str) -> str:
        """A planner and its parameters as the editor writes them: ``name key=value ...``."""
        values = self.session.parameters_of(name)
        return " ".join([name, *(f"{key}={value}" for key, value in values.items())])

    def action_edit_planner(self) -> None:
        """A prompt with every registered planner (Up/Down) and its parameters as text."""
        params = planner_parameters(planner_info(self.session.planner_name, self.session.limits))
        types = ", ".join(f"{p.name}: {p.kind.__name__}" for p in params) or "no parameters"
        self.ui.prompt(
            f"Planner ({types}; Enter restarts, Shift+Enter goes on from here)",
            self.setting_line(self.session.planner_name),
            lambda text: self.apply_setting(text, restart=True),
            [self.setting_line(name) for name in planner_names()],
            alternate=lambda text: self.apply_setting(text, restart=False),
        )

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
            self.ui.notify(str(error), error=True)
            return
        if restart:
            self.rebuild()
        else:
            self.continue_here()

    # -- panel ------------------------------------------------------------------------------

    def move_lines(self) -> list[Line]:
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
        lines: list[Line] = [(f"Last move: {searched(last.expansions)}, "
                              f"{last.seconds * 1000.0:.2f} ms", "text")]
        shown = stepper.searched_round
        if shown is not None and shown is not last:
            lines.append((f"  no search: it follows the path of move {shown.number}", "dim"))
            lines.append((f"  drawn: move {shown.number}'s search, "
                          f"{searched(shown.expansions)}", "dim"))
        return lines

    def panel(self) -> list[Line]:
        session = self.session
        params = self.episode.planner.parameters()
        sizes = self.playback.overlay.sizes()
        playback = self.playback
        state = "playing" if playback.playing else "finishing this move" if playback.finishing \
            else "paused"
        lines: list[Line] = [
            ("Planner: " + session.planner_name, "title"),
            *[(f"  {k} = {v}", "text") for k, v in params.items()],
            (f"Target: {session.target_policy}", "text"),
            (f"Speed: {self.playback.speed_label} ({state})", "dim"),
            *self.status_lines(),
            *self.move_lines(),
            (f"{DRAWN.capitalize()}: OPEN {sizes['open']}   EXPANDED {sizes['expanded']}   "
             f"OUTER {sizes['outer']}", "text"),
        ]
        if reports_no_search(playback.overlay, playback.stepper.last_round is not None):
            lines.append((f"  ({NO_SEARCH})", "dim"))
        full_after = self.playback.overlay.full_after
        if full_after is not None:
            lines.append((f"OPEN full after {_expansions(full_after)}", "text"))
        if self.playback.overlay.learned:
            lines.append((f"Learned h values: {len(self.playback.overlay.learned)}", "text"))
        return lines


def _expansions(count: int) -> str:
    return f"{count} expansion" if count == 1 else f"{count} expansions"
