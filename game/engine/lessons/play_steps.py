"""The learner's side of a lesson's play steps (evade, race): their moves, playing a step
again, the best score and the table beside the project's own players. Mixed into
:class:`game.engine.lessons.run.LessonRun` (``self`` is the run)."""

from __future__ import annotations

from typing import Any

from game.engine.lessons.figures import Quantity, Value, format_value
from game.engine.players import HumanRobot
from planners.maps.grid import Cell
from planners.targets import Steered


class PlaySteps:
    """Needs the run's ``play_mode``, ``episode``, ``stepper``, ``progress``, ``facts``..."""

    play_mode: Any
    playback: Any
    failure: Any
    progress: Any
    index: int
    stepper: Any
    lesson: Any
    scenario: Any

    def press(self, direction: Cell | None, wait: bool = True) -> bool:
        """One move of the learner in a play step: the target's step (evade; None waits) or
        the robot's (race). Returns False when the move is not allowed (or, without ``wait``,
        while the last one is still being planned). ``wait``: the move is played before this
        returns; else the planner's reply is planned in the background, played by ``tick``."""
        if self.play_mode is None or self.failure is not None or self.playback.finishing:
            return False
        if self.play_mode == "race" and direction is None:
            direction = (0, 0)
        if not self._play_move(direction, wait):
            return False
        self.progress.presses[self.index].append(direction)
        return True

    def _play_move(self, direction: Cell | None, wait: bool = True) -> bool:
        episode = self.episode
        if episode.finished:
            return False
        if isinstance(episode.planner, HumanRobot):
            assert direction is not None
            robot = episode.robot
            if not episode.world.grid.is_legal_robot_move(
                    robot, (robot[0] + direction[0], robot[1] + direction[1])):
                return False
            episode.planner.direction = direction
        elif isinstance(episode.policy, Steered) and direction is not None:
            episode.policy.press(direction)
        assert self.stepper is not None
        self._check_reached(self.stepper.step_move() if wait else self.playback.step_move())
        self._record_score()
        return True

    def restart_play(self) -> None:
        """Play the step again from its start (the best score so far is kept)."""
        if self.step.world.play is not None and self.available:
            self.goto(self.index)

    def _record_score(self) -> None:
        episode = self.episode
        if episode.ending is None:
            return
        if isinstance(episode.planner, HumanRobot):  # race: fewer is better
            if episode.ending.caught:
                best = self.progress.best.get(self.index, episode.moves)
                self.progress.best[self.index] = min(best, episode.moves)
        else:  # evade: more is better
            best = self.progress.best.get(self.index, episode.moves)
            self.progress.best[self.index] = max(best, episode.moves)

    def score_table(self) -> list[tuple[str, str]]:
        """After a play step: the learner beside the project's own players on the same world
        (empty while playing, and outside play)."""
        if not self.available or self.episode.ending is None:
            return []
        episode, facts = self.episode, self.facts
        play = next((self.lesson.steps[k].world.play for k in range(self.index, -1, -1)
                     if not self.lesson.steps[k].world.empty), None)
        ending = episode.ending
        best = next((self.progress.best[k] for k in range(self.index, -1, -1)
                     if k in self.progress.best), None)
        if play == "evade":
            caught = f"{episode.moves} moves" + ("" if ending.caught else " (never caught)")
            rows = [("you survived", caught),
                    ("the minimax rule survives", _moves(facts.value(Quantity("catch"))))]
        elif play == "race":
            rows = [("you", f"{episode.moves} moves" if ending.caught
                     else f"not caught in {episode.moves} moves"),
                    (self.scenario.planner if self.scenario else "planner",
                     _moves(facts.value(Quantity("catch")))),
                    ("optimum (oracle)", _moves(facts.value(Quantity("optimum"))))]
        else:
            return []
        if best is not None:
            rows.append(("your best in this lesson", f"{best} moves"))
        return rows


def _moves(value: Value) -> str:
    return "never caught" if value == "never" else f"{format_value(value)} moves"
