"""Race: the player steers a robot against the minimax target; afterwards the player's moves
are shown beside the planner's on the same scene, and the optimum's when an oracle exists.
The comparison runs in the background (one BackgroundCall), polled by :meth:`tick`."""

from __future__ import annotations

from game.engine.background import BackgroundCall
from game.engine.controllers.actions import RACE
from game.engine.controllers.base import EpisodeController, ModeScene, Row
from game.engine.episode import Episode
from game.engine.race import Result, comparison_runs, play_to_end, player_move, race_episode
from planners.errors import InterceptError
from planners.maps.grid import Cell


class RaceController(EpisodeController):
    mode = RACE
    name = "Race"

    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        self.stop_comparison()
        #: The planner's (and the optimum's) runs on the race's scene, once compared.
        self.results: list[Result] = []
        return race_episode(self.session, start)

    def stop_comparison(self) -> None:
        comparison = getattr(self, "comparison", None)
        if comparison is not None:
            comparison.stop()
        #: The comparison running in a worker thread, if any.
        self.comparison: BackgroundCall | None = None

    def do_move(self, direction: Cell) -> None:
        episode = self.episode
        if episode.finished:
            self.host.notify("The race is over: restart to race again")
            return
        if not player_move(episode, direction):
            self.host.notify("That way is blocked", error=True)
            return
        self.playback.step_move()

    def do_wait(self) -> None:
        self.do_move((0, 0))

    def do_restart(self) -> None:
        self.rebuild()

    def do_back(self) -> None:
        self.stop_comparison()  # the race goes on: it is compared again when it ends
        self.results = []
        super().do_back()

    def on_finished(self) -> None:
        """Say why, and start the planner's and the optimum's runs on the same scene."""
        super().on_finished()
        try:
            runs = comparison_runs(self.session, self.episode.moves,
                                   lambda text: self.host.notify(text, error=True))
        except InterceptError as error:  # the chosen planner cannot be built
            self.host.notify(f"comparison failed: {error}", error=True)
            return
        self.comparison = BackgroundCall(
            lambda stop: [play_to_end(label, episode, stop) for label, episode in runs])

    def tick(self, seconds: float) -> bool:
        changed = super().tick(seconds)
        comparison = self.comparison
        if comparison is None or not comparison.ended:
            return changed
        self.comparison = None
        if comparison.error is not None:
            error = comparison.error
            self.host.notify(f"comparison failed: {type(error).__name__}: {error}", error=True)
        else:
            self.results = [result for result in comparison.result if result is not None]
        self.changed()
        return True

    def scene(self) -> ModeScene:
        scene = super().scene()
        scene.overlay = None
        if self.results:
            scene.route = self.results[0].trail
        scene.version = (scene.version, len(self.results))
        return scene

    def panel(self) -> list[Row]:
        rows: list[Row] = [("You are the robot", "title"), *self.status_rows()]
        if self.comparison is not None:
            rows.append(("Playing the planner on the same scene...", "dim"))
        if not self.results:
            return rows
        rows.append(("Same scene, minimax target:", "title"))
        rows.append((f"  you: {self.episode.moves} moves", "good"))
        for result in self.results:
            rows.append((f"  {result.label}: {result.outcome}", "text"))
        rows.append(("  (drawn: the planner's route)", "dim"))
        return rows
