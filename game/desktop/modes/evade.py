"""Evade: the player steers the target while the planner chases; the score is moves survived."""

from __future__ import annotations

import pygame

from game.desktop.keys import TARGET_KEYS, Binding, direction_of
from game.desktop.modes.base import CANCEL, EpisodeMode, Line
from game.engine.episode import Episode
from game.engine.evade import best_evade, evade_score, record_evade
from planners.maps.grid import Cell
from planners.targets import Steered


class EvadeMode(EpisodeMode):
    name = "Evade"
    hint = "Arrows or WASD run  Space wait  R restart: survive as many moves as you can"
    bindings = (
        CANCEL,
        Binding((pygame.K_SPACE,), "wait", "Space", "stay put for one move"),
        Binding((pygame.K_r,), "restart", "R", "start again"),
    )
    extra_help = (("Arrows / WASD", "move the target one cell (4 directions)"),)

    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        return self.session.episode(self.session.planner(), Steered(), start=start)

    def handle(self, event: pygame.event.Event) -> bool:
        direction = direction_of(event, TARGET_KEYS)
        if direction is not None:
            self.run(direction)
            return True
        return super().handle(event)

    def run(self, direction: Cell | None) -> None:
        """One round: the target goes ``direction`` (None: stays) and the planner replies."""
        if self.episode.finished:
            self.ui.notify("Caught! Press R to play again")
            return
        if self.playback.finishing:
            self.ui.notify("The robot is still planning its move (Esc stops it)")
            return
        policy = self.episode.policy
        assert isinstance(policy, Steered)
        if direction is not None:
            policy.press(direction)
        self.playback.step_move()
        self.changed()

    def action_wait(self) -> None:
        self.run(None)

    def action_restart(self) -> None:
        self.rebuild()  # a fresh Steered policy: restarting must not replay old key presses

    @property
    def score(self) -> int:
        return evade_score(self.episode)

    def finished(self) -> None:
        result = record_evade(self.session, self.episode)
        if result is None:
            super().finished()  # the planner failed: no score
            return
        if result.notice is not None:  # the scores file was unusable: say so, never crash
            self.ui.notify(f"Caught after {result.score} moves. {result.notice}", error=True)
            return
        news = "a new best!" if result.new_best else f"best {result.best}"
        self.ui.notify(f"Caught after {result.score} moves: {news}  (R to play again)")

    def panel(self) -> list[Line]:
        best = best_evade(self.session)
        return [
            ("You are the target", "title"),
            (f"Chased by: {self.session.planner_name}", "text"),
            (f"Score (moves survived): {self.score}", "good"),
            (f"Best on {self.session.map_name}: {best if best is not None else '-'}", "text"),
            *([(self.session.scores.notice, "warn")] if self.session.scores.notice else []),
            *self.status_lines(),
        ]
