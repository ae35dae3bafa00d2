"""Playing a lesson through as a learner would, for the end-to-end tests of every front end."""

from __future__ import annotations

from collections.abc import Callable

from game.engine.controllers.lesson import LessonController
from game.engine.lessons.run import LessonRun
from planners.maps.grid import Cell, chebyshev


def wrong_answer(run: LessonRun) -> str | Cell:
    """An answer the step's question rejects."""
    question = run.step.question
    assert question is not None
    if question.kind == "choice":
        return next(c for c in question.choices if c != question.answer)
    right = run.right_answer()
    if question.kind == "number":
        return str(float(str(right)) + question.tolerance + 1)
    accepted = list(run.facts.cells(question.answer))
    grid = run.episode.world.grid
    return next((x, y) for x in range(grid.width) for y in range(grid.height)
                if all(chebyshev((x, y), a) > question.tolerance for a in accepted))


def evade_moves(run: LessonRun) -> Cell | None:
    """The learner as the target: step away from the robot along x, else wait."""
    target, robot = run.episode.target, run.episode.robot
    dx = 1 if target[0] >= robot[0] else -1
    return (dx, 0) if run.episode.world.grid.is_free((target[0] + dx, target[1])) else None


def race_moves(run: LessonRun) -> Cell:
    """The learner as the robot: the first legal step that does not go away from the target."""
    episode = run.episode
    robot, target = episode.robot, episode.target
    step = (_sign(target[0] - robot[0]), _sign(target[1] - robot[1]))
    for dx, dy in (step, (step[0], 0), (0, step[1]), (1, 1), (-1, -1), (1, -1), (-1, 1)):
        if episode.world.grid.is_legal_robot_move(robot, (robot[0] + dx, robot[1] + dy)):
            return (dx, dy)
    return (0, 0)


def _sign(value: int) -> int:
    return (value > 0) - (value < 0)


def play_step(run: LessonRun, press: Callable[[Cell | None], bool] | None = None) -> None:
    """Reach the step's point: finish its run, or play it for the learner (``press`` is how
    the front end under test passes a move on; the runner's own by default)."""
    press = press or run.press
    if not run.started:
        run.start()
    for _ in range(2000):
        if run.play_mode is None:
            break
        press(evade_moves(run) if run.play_mode == "evade" else race_moves(run))
    run.finish()


def settled(pace: LessonController) -> bool:
    """Nothing of the lesson is being computed: no step being opened in the background, no
    learner's move being planned."""
    playback = pace.run.playback
    return pace.opening is None and not (playback is not None and playback.finishing)


def wait_for_opening(pace: LessonController) -> None:
    """Let the step being opened in the background be done (the next tick takes it over)."""
    if pace.opening is not None:
        pace.opening.call.wait(60)
