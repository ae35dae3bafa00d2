"""Race: the player steers a robot against the minimax target; afterwards the player's moves
are shown beside the planner's on the same scene, and the optimum's when an oracle exists."""

from __future__ import annotations

import pygame

from game.desktop.keys import ROBOT_KEYS, Binding, direction_of
from game.desktop.modes.base import CANCEL, EpisodeMode, Line
from game.desktop.render import WindowScene
from game.engine.background import BackgroundCall
from game.engine.episode import Episode
from game.engine.palette import palette
from game.engine.race import Result, comparison_runs, play_to_end, player_move, race_episode
from planners.maps.grid import Cell


class RaceMode(EpisodeMode):
    name = "Race"
    hint = "QWE/AD/ZXC or numpad move, S stay, R restart: catch the target in fewer moves"
    bindings = (CANCEL, Binding((pygame.K_r,), "restart", "R", "race again"))
    extra_help = (("Q W E / A S D / Z X C", "move your robot (S or numpad 5 stays)"),
                  ("Numpad 1-9", "move your robot"))

    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        self.results: list[Result] = []  # filled when the race ends
        comparison = getattr(self, "comparison", None)
        if comparison is not None:
            comparison.stop()
        #: The planner's (and the optimum's) runs on the race's scene, in a worker thread.
        self.comparison: BackgroundCall | None = None
        return race_episode(self.session, start)

    def handle(self, event: pygame.event.Event) -> bool:
        direction = direction_of(event, ROBOT_KEYS)
        if direction is not None:
            self.move(direction)
            return True
        return super().handle(event)

    def move(self, direction: Cell) -> None:
        episode = self.episode
        if episode.finished:
            self.ui.notify("The race is over: press R to race again")
            return
        if not player_move(episode, direction):
            self.ui.notify("That way is blocked")
            return
        self.playback.step_move()
        self.changed()

    def action_restart(self) -> None:
        self.rebuild()

    def finished(self) -> None:
        """Say why, and start the planner's and the optimum's runs on the same scene."""
        super().finished()
        runs = comparison_runs(self.session, self.episode.moves,
                               lambda text: self.ui.notify(text, error=True))
        self.comparison = BackgroundCall(
            lambda stop: [play_to_end(label, episode, stop) for label, episode in runs])

    def update(self, elapsed_ms: float) -> None:
        super().update(elapsed_ms)
        comparison = self.comparison
        if comparison is None or not comparison.done:
            return
        self.comparison = None
        if comparison.error is not None:
            error = comparison.error
            self.ui.notify(f"comparison failed: {type(error).__name__}: {error}", error=True)
        else:
            self.results = [result for result in comparison.result if result is not None]

    def scene(self) -> WindowScene:
        scene = super().scene()
        scene.overlay = None
        if self.results:
            scene.other_trail = self.results[0].trail
        return scene

    def panel(self) -> list[Line]:
        lines: list[Line] = [("You are the robot", "title"), *self.status_lines()]
        if self.comparison is not None:
            lines.append(("Playing the planner on the same scene...", "dim"))
        if not self.results:
            return lines
        lines.append(("Same scene, minimax target:", "title"))
        lines.append((f"  you: {self.episode.moves} moves", "good"))
        for result in self.results:
            lines.append((f"  {result.label}: {result.outcome}", "text"))
        lines.append((f"  ({palette().mark_words['route']}: the planner's route)", "dim"))
        return lines
