"""Evade: the player steers the target while the planner chases; the score is the moves
survived (best per map in the session's ScoreBook)."""

from __future__ import annotations

from game.engine.controllers.actions import EVADE
from game.engine.controllers.base import EpisodeController, Row
from game.engine.episode import Episode
from game.engine.evade import best_evade, evade_score, record_evade
from planners.maps.grid import Cell
from planners.targets import Steered


class EvadeController(EpisodeController):
    mode = EVADE
    name = "Evade"

    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        return self.session.episode(self.session.planner(), Steered(), start=start)

    def do_move(self, direction: Cell) -> None:
        """One round: the target goes ``direction`` ((0, 0): stays) and the planner replies."""
        if self.episode.finished:
            self.host.notify("Caught! Restart to play again")
            return
        if direction[0] and direction[1]:
            self.host.notify("The target moves in 4 directions only", error=True)
            return
        if self.playback.finishing:
            self.host.notify("The robot is still planning its move (Esc stops it)")
            return
        policy = self.episode.policy
        assert isinstance(policy, Steered)
        if direction != (0, 0):
            policy.press(direction)
        self.playback.step_move()

    def do_wait(self) -> None:
        self.do_move((0, 0))

    def do_restart(self) -> None:
        self.rebuild()  # a fresh Steered policy: restarting must not replay old key presses

    @property
    def score(self) -> int:
        return evade_score(self.episode)

    def on_finished(self) -> None:
        result = record_evade(self.session, self.episode)
        if result is None:
            super().on_finished()  # the planner failed: no score
            return
        if result.notice is not None:  # the scores file was unusable: say so, never crash
            self.host.notify(f"Caught after {result.score} moves. {result.notice}", error=True)
            return
        news = "a new best!" if result.new_best else f"best on this map {result.best}"
        self.host.notify(f"Caught after {result.score} moves: {news}  (restart to play again)")

    def panel(self) -> list[Row]:
        best = best_evade(self.session)
        notice = self.session.scores.notice if self.session.scores is not None else None
        return [
            ("You are the target", "title"),
            (f"Chased by: {self.session.planner_name}", "text"),
            (f"Score (moves survived): {self.score}", "good"),
            (f"Best on {self.session.map_name}: {best if best is not None else '-'}", "text"),
            *([(notice, "warn")] if notice else []),
            *self.status_rows(),
        ]
