"""A lesson being played: which step is open, its episode, how far it has run, the answers.

:class:`LessonRun` is the one state machine both front ends drive: they draw its episode
through its :class:`Playback` like any other, show its narration, call :meth:`tick` on their
timer, and pass on Next, Back, answers, clicks and (in play steps) the learner's moves. It
imports no UI library, so a test can play a whole lesson without a window.

Going back (or to any step) rebuilds the episode from the last step that set the world and
replays the runs in between: episodes are deterministic, so the learner sees exactly what they
saw before, and no snapshot of a step has to be kept. That can take long (a course map's
searches), so a front end's controller does it on a :meth:`twin` in a worker thread
(:mod:`game.engine.lessons.opening`) and takes over the step it opened (:meth:`adopt`); the
check and handouts call :meth:`goto` and :meth:`finish`, which do it on the caller's thread.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator

from game.engine.episode import UI_TIME_LIMIT, Episode
from game.engine.guard import move_time_limit
from game.engine.lessons import answers
from game.engine.lessons.figures import figures
from game.engine.lessons.figures import render as render_markers
from game.engine.lessons.format import Lesson, LessonError, Step
from game.engine.lessons.paced import PacedRun
from game.engine.lessons.play_steps import PlaySteps
from game.engine.lessons.progress import Attempt, FigureCheck, Progress, Verdict
from game.engine.lessons.quantities import Facts
from game.engine.lessons.worlds import WorldMissing, build_scenario
from game.engine.playback import Playback
from game.engine.players import HumanRobot
from game.engine.session import PlannerFactory, build_episode, build_planner, build_policy
from game.engine.stepper import Stepper
from planners.errors import InterceptError
from planners.maps.grid import Cell
from planners.maps.scenario import Scenario
from planners.registry import create_planner
from planners.targets import Steered


class LessonRun(PlaySteps, PacedRun):
    """Plays a :class:`Lesson` step by step over the engine's own Episode and Playback."""

    def __init__(self, lesson: Lesson, make_planner: PlannerFactory = create_planner,
                 time_limit: float | None = UI_TIME_LIMIT) -> None:
        self.lesson = lesson
        self.make_planner = make_planner
        self.time_limit = time_limit
        self.progress = Progress()
        self.feedback: Verdict | None = None
        self.index = 0
        self.scenario: Scenario | None = None
        self.playback: Playback | None = None
        self.missing: str | None = None  # why the step's world is absent
        self.started = self.reached = False
        self.failure: str | None = None  # why the run cannot reach its point
        self._check_worlds()
        self._enter(0)

    # -- where we are -----------------------------------------------------------------------

    @property
    def step(self) -> Step:
        return self.lesson.steps[self.index]

    @property
    def count(self) -> int:
        return len(self.lesson.steps)

    @property
    def at_last(self) -> bool:
        return self.index == self.count - 1

    @property
    def available(self) -> bool:
        """False when the step's world is absent (an optional course map): it is skipped."""
        return self.stepper is not None

    @property
    def stepper(self) -> Stepper | None:
        return self.playback.stepper if self.playback is not None else None

    @property
    def running(self) -> bool:
        """The step's run has started and its point is not reached yet."""
        return self.available and self.started and not self.reached and self.failure is None

    @property
    def asking(self) -> bool:
        """The step's question waits for a right answer."""
        return (self.available and self.reached and self.step.question is not None
                and self.index not in self.progress.solved)

    @property
    def play_mode(self) -> str | None:
        """"evade" or "race" while the learner plays this step's episode."""
        return self.step.world.play if self.available and not self.reached else None

    @property
    def facts(self) -> Facts:
        assert self.scenario is not None and self.stepper is not None
        return Facts(self.scenario, self.stepper, self.make_planner)

    @property
    def episode(self) -> Episode:
        assert self.stepper is not None
        return self.stepper.episode

    # -- what to show -----------------------------------------------------------------------

    def narration(self, colour_word: dict[str, str] | None = None) -> str:
        """The step's Markdown as the learner reads it (the introduction with the first)."""
        colour_word = colour_word or {}
        parts = [self.lesson.intro] if self.index == 0 and self.lesson.intro else []
        parts.append(self.step.narration)
        if self.missing is not None:
            parts.append(f"*This step is skipped here: {self.missing}.*")
        return render_markers("\n\n".join(parts), colour_word)

    def highlights(self) -> list[Cell]:
        """The cells the step asks the front end to mark."""
        if not self.available:
            return []
        cells: list[Cell] = []
        for item in self.step.highlight:
            cells += [item] if isinstance(item, tuple) else list(self.facts.cells(item))
        return cells

    def check_figures(self) -> list[FigureCheck]:
        """Every figure quoted in the step's text (its narration, and its question's ask, hint
        and explanation) against what the project computes here."""
        text = self.step.narration + "\n" + self.step.after
        if self.index == 0:
            text = self.lesson.intro + "\n" + text
        question = self.step.question
        if question is not None:
            text += "\n".join(("", *question.texts()))
        checks = []
        for figure in figures(text):
            try:
                checks.append(FigureCheck(figure, self.facts.value(figure.quantity)))
            except InterceptError as error:
                checks.append(FigureCheck(figure, None, str(error)))
        return checks

    # -- moving through the lesson ----------------------------------------------------------

    def start(self) -> None:
        """Start a run that waits (``pause = true``)."""
        self.started = True

    def next(self) -> bool:
        """Go on: first to the end of an unfinished run, then (once a question is answered)
        to the next step. Returns whether anything changed."""
        target = self.next_target()
        if target is None:
            return False
        if target == (self.index, True):
            self.finish()
        else:
            self.goto(*target)
        return True

    def next_target(self) -> tuple[int, bool] | None:
        """Where Next goes, as (step, reached): this step with its run finished, or the next
        step; None when it stays (a question waits, and ``feedback`` says so; the end)."""
        if self.running and self.step.world.play is None:
            return self.index, True
        if self.asking:
            self.feedback = Verdict(False, "Answer the question first.")
            return None
        return None if self.at_last else (self.index + 1, False)

    def back(self) -> bool:
        if self.index == 0:
            return False
        self.goto(self.index - 1, reached=True)
        return True

    def goto(self, index: int, reached: bool = False) -> None:
        """Open step ``index``, replaying the steps before it from their world; ``reached``
        opens it as it was at the end of its run (going back)."""
        if not 0 <= index < self.count:
            raise IndexError(f"the lesson has steps 1 to {self.count}")
        self.feedback = None
        self._enter(index, reached)

    def _enter(self, index: int, reached: bool = False) -> None:
        self.index = index
        self.progress.visited.add(index)
        self.scenario, self.playback, self.missing = None, None, None
        first = self._build_world(index)
        if self.playback is not None:
            for earlier in range(first, index):
                if self.stopped:
                    return
                self._replay(earlier)
        self.index = index
        if reached and self.available:
            self._replay(index)
        else:
            self._open_step()

    def world_step(self, index: int) -> int:
        """The last step up to ``index`` that sets the world (where opening ``index`` starts
        replaying), read from the lesson alone."""
        return max(k for k in range(index + 1) if k == 0 or not self.lesson.steps[k].world.empty)

    def twin(self) -> LessonRun:
        """A run of its own at the same place, with a copy of the learner's progress: it opens
        a step in a worker thread, building its own episodes, while the front end keeps
        drawing this one."""
        twin = copy.copy(self)
        twin.progress = copy.deepcopy(self.progress)
        twin.playback = None
        return twin

    def adopt(self, twin: LessonRun) -> None:
        """Take over the step ``twin`` opened (on the front end's thread, once it is done);
        the episode shown until now is dropped, its search stopped."""
        old = self.playback
        self.index, self.scenario, self.playback = twin.index, twin.scenario, twin.playback
        self.missing, self.started, self.reached = twin.missing, twin.started, twin.reached
        self.failure = twin.failure
        self.progress.visited |= twin.progress.visited
        self.progress.presses = twin.progress.presses
        if self.playback is not None:
            self.playback.halt = self._halt
        if old is not None:
            old.cancel()

    def _worlds(self, last: int) -> Iterator[tuple[int, Scenario | None, str | None]]:
        """Each step up to ``last`` that sets the world, with its scenario, or None and why
        when its world is absent (then so is every change of it until a new world loads)."""
        scenario: Scenario | None = None
        missing: str | None = None
        for k, step in enumerate(self.lesson.steps[:last + 1]):
            if k > 0 and step.world.empty:
                continue
            if missing is not None and not step.world.loads:
                yield k, None, missing
                continue
            try:
                scenario, missing = build_scenario(step.world, scenario, self.lesson.base), None
            except WorldMissing as error:
                if not step.optional:
                    raise LessonError(f"{self.lesson.path}:{step.line}: {error}") from None
                scenario, missing = None, str(error)
            except InterceptError as error:
                raise LessonError(f"{self.lesson.path}:{step.line}: {error}") from None
            yield k, scenario, missing

    def _build_world(self, index: int) -> int:
        """Set up the world of the last step up to ``index`` that set one; returns it."""
        first, self.scenario, self.missing = list(self._worlds(index))[-1]
        if self.scenario is not None:
            self.playback = Playback(self._episode(self.scenario, self.lesson.steps[first]))
            self.playback.halt = self._halt
        return first

    def _check_worlds(self) -> None:
        """Build every step's world, planner and policy once, so that a mistake in the lesson
        (a missing map, an unknown planner) is reported when it opens, not half-way."""
        for k, scenario, _ in self._worlds(self.count - 1):
            if scenario is None:
                continue
            try:
                build_planner(scenario, self.make_planner)
                build_policy(scenario)
            except InterceptError as error:
                line = self.lesson.steps[k].line
                raise LessonError(f"{self.lesson.path}:{line}: {error}") from None

    def _episode(self, scenario: Scenario, step: Step) -> Episode:
        play = step.world.play
        planner = (HumanRobot() if play == "race"
                   else build_planner(scenario, self.make_planner))
        policy = Steered() if play == "evade" else None
        return build_episode(scenario, planner=planner, policy=policy,
                             time_limit=move_time_limit(planner, self.time_limit))

    def _open_step(self, replaying: bool = False) -> None:
        """Set the open step's run going; a replay starts at once and keeps the learner's
        moves, a fresh visit of a play step forgets them."""
        step = self.step
        self.started = replaying or not step.pause
        self.reached = step.run is None
        self.failure = None
        if not replaying and self.available and step.world.play is not None:
            self.progress.presses[self.index] = []
        self._check_reached(None)

    def _replay(self, index: int) -> None:
        """Run step ``index`` to its point at once (its presses again, for a play step)."""
        self.index = index
        self._open_step(replaying=True)
        if self.lesson.steps[index].world.play is not None:
            for direction in self.progress.presses.get(index, []):
                if self.stopped:
                    return
                self._play_move(direction)
        else:
            self.finish()

    # -- running ----------------------------------------------------------------------------

    def step_event(self) -> bool:
        """One search event of the step's run, as watch mode's key does (past the point too);
        False in a play step or an absent world."""
        if not self.available or self.play_mode is not None or self.episode.finished:
            return False
        assert self.playback is not None
        self.started = True
        self._check_reached(self.playback.step_event())
        return True

    def step_move(self) -> bool:
        """The rest of this move's search and the move (watch mode's one move)."""
        if not self.available or self.play_mode is not None or self.episode.finished:
            return False
        assert self.playback is not None
        self.started = True
        self._check_reached(self.playback.step_move())  # a long search goes on in tick
        return True

    def back_move(self) -> bool:
        """Back one move of the step's run (its search drawn again); the point is to be
        reached again."""
        if not self.available or self.play_mode is not None or self.episode.moves == 0 and \
                self.episode.pending is None:
            return False
        assert self.playback is not None
        self.playback.back()  # its search drawn again at once, or from a later tick
        if self.step.run is not None:
            self.reached, self.failure = False, None
            self._check_reached(None)
        return True

    # -- questions --------------------------------------------------------------------------

    def answer(self, given: str | Cell, move_on: bool = True) -> Verdict:
        """Check an answer to the step's question: a choice (its text, number or letter), a
        number, or a cell (clicked, or typed X,Y). Right moves on to the next step (unless
        ``move_on`` is False: a front end's controller opens it in the background)."""
        question = self.step.question
        if not self.asking or question is None:
            return Verdict(False, "There is no question to answer here.")
        try:
            correct = answers.is_right(question, given, self.facts)
        except InterceptError as error:
            self.feedback = Verdict(False, str(error))
            return self.feedback
        self.progress.attempts.setdefault(self.index, []).append(Attempt(str(given), correct))
        if not correct:
            self.feedback = Verdict(False, answers.why_wrong(question, given), self.index)
            return self.feedback
        self.progress.solved.add(self.index)
        verdict = Verdict(True, f"Right. {answers.why_right(question)}".strip(), self.index)
        if move_on and not self.at_last:
            self.goto(self.index + 1)
        self.feedback = verdict
        return verdict

    def accepts(self, given: str | Cell) -> bool:
        """Whether ``given`` would be right, without counting it as an attempt."""
        question = self.step.question
        if not self.asking or question is None:
            return False
        try:
            return answers.is_right(question, given, self.facts)
        except InterceptError:
            return False

    def right_answer(self) -> str | Cell:
        """The answer the question accepts (for a teacher's reveal and for tests)."""
        assert self.step.question is not None
        return answers.right_answer(self.step.question, self.facts)
