"""One chase under the course protocol: the robot plans, the target replies, until caught.

The engine owns the clock and the rules (../shared/benchmark/course-protocol.md): it times the
planner, turns planning time into target moves, checks every robot move, records every round so
a UI can rewind, and ends with a clear reason. Planners and policies never see the clock.
"""

from __future__ import annotations

import copy
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from game.engine.faults import answer_cell, at_move, planner_fault
from planners.course_rules import MOVE_LIMIT, TARGET_PERIOD_SECONDS
from planners.errors import InterceptError
from planners.events import Event
from planners.maps.grid import Cell, is_caught
from planners.maps.world import World
from planners.protocol import Planner, Search
from planners.targets import TargetPolicy

CHECKPOINT_EVERY = 50
TIME_CHECK_EVERY = 256  # expansions between two looks at the clock, with a time limit
UI_TIME_LIMIT = 10.0  # seconds one planning call of a plug-in may take in the front ends
#: What every "too slow" ending adds, so the user knows the limit is theirs to change.
RAISE_LIMIT = "--time-limit SECONDS raises the limit"


class LogicalClock:
    """One target move per robot move, however long the planner took: deterministic."""

    name = "logical"

    def movetime(self, seconds: float) -> int:
        return 1


class RealTimeClock:
    """The course's clock: the target moves once per started ``period`` of planning time."""

    name = "realtime"

    def __init__(self, period: float = TARGET_PERIOD_SECONDS) -> None:
        self.period = period

    def movetime(self, seconds: float) -> int:
        return max(1, math.ceil(seconds / self.period))


Clock = LogicalClock | RealTimeClock


@dataclass(frozen=True)
class PlanningTimer:
    """Where an episode reads planning seconds: the wall clock, and the CPU time of the
    thread of a background search. Passed in, so a test can give one that stands still."""

    wall: Callable[[], float] = time.perf_counter
    thread: Callable[[], float] = time.thread_time


WALL_TIMER = PlanningTimer()  # the real clocks: what every user's episode is timed by


class ClockError(InterceptError):
    """A clock name that is neither logical nor realtime."""


def make_clock(name: str) -> Clock:
    if name == "logical":
        return LogicalClock()
    if name == "realtime":
        return RealTimeClock()
    raise ClockError(f"unknown clock {name!r}; choose logical or realtime")


@dataclass(frozen=True)
class Round:
    """What happened in one move of the episode."""

    number: int
    robot_before: Cell
    robot_after: Cell
    target_before: Cell
    target_after: Cell
    seconds: float
    expansions: int
    movetime: int


@dataclass(frozen=True)
class Ending:
    """Why the episode stopped. ``caught`` is the only success. When the planner raised,
    ``traceback`` keeps where (shown by ``--debug``), so a student can find the bug."""

    caught: bool
    reason: str
    traceback: str | None = None


@dataclass
class _Snapshot:
    """State before a round, so rewinding restores the target policy and its random stream."""

    policy: TargetPolicy
    rng: np.random.Generator
    planner: Planner | None = None  # a checkpoint every CHECKPOINT_EVERY rounds


class PendingMove:
    """A robot move being planned; the engine times each step of its search.

    With a ``time_limit`` the search runs in chunks of expansions and stops with an error once
    it has used more planning time than that, even in the middle of one ``step(None)``.
    Planning time is read from ``timer``: the wall clock, unless a background search charges
    the planner its own thread's CPU time (the front end's drawing is not the planner's). (A
    planner in a worker process is also stopped by its own hard limit, which counts wall-clock
    time, not only the time spent in these steps.) Everything the planner does wrong, including
    an answer that is not a cell, ends the move with ``error`` set to the reason; ``move`` is
    the checked answer.
    """

    def __init__(
        self, search: Search | None, error: str | None = None, time_limit: float | None = None,
        timer: PlanningTimer = WALL_TIMER,
    ) -> None:
        self.search = search
        self.seconds = 0.0
        self.error = error
        self.traceback: str | None = None
        self.time_limit = time_limit
        self.move: Cell | None = None
        self.timer: Callable[[], float] = timer.wall
        self._thread_timer = timer.thread

    def charge_thread_time(self) -> None:
        """From now on, time the planner by the CPU time of the thread stepping it (a
        background search: the front end's drawing meanwhile is not the planner's time)."""
        self.timer = self._thread_timer

    @property
    def decided(self) -> bool:
        """The planning call is over: the planner answered (``move``) or failed (``error``)."""
        return self.error is not None or (self.search is not None and self.search.finished)

    @property
    def expansions(self) -> int:
        return self.search.expansions if self.search is not None else 0

    def step(self, expansions: int | None = 1) -> list[Event]:
        """Advance the planner's search; a planner exception ends the move with an error.
        ``None`` runs it to the end."""
        if self.time_limit is None:
            return self._timed_step(expansions) if not self.decided else []
        events: list[Event] = []
        while not self.decided and (expansions is None or expansions > 0):
            chunk = TIME_CHECK_EVERY if expansions is None else min(expansions, TIME_CHECK_EVERY)
            events += self._timed_step(chunk)
            if expansions is not None:
                expansions -= chunk
            if self.seconds > self.time_limit and not self.decided:
                self.error = (f"too slow: over the {self.time_limit:g} s limit for one move "
                              f"({RAISE_LIMIT})")
        return events

    def _timed_step(self, expansions: int | None) -> list[Event]:
        assert self.search is not None
        started = self.timer()
        try:
            events = self.search.step(expansions)
            if self.search.finished:
                self.move = answer_cell(self.search.move)
            return events
        except (Exception, SystemExit) as error:  # plug-in code: report, never crash or exit
            self.error, self.traceback = planner_fault(error)
            return []
        finally:
            self.seconds += self.timer() - started


@dataclass
class Episode:
    """A chase from ``world`` with a planner and a target policy.

    Drive it with :meth:`play_round` (one whole move), or :meth:`begin` / :meth:`commit` to step
    the planner's search event by event, and :meth:`rewind` to go back. Headless runs that never
    rewind pass ``rewindable=False`` and keep no snapshots (a learning planner's copies would
    grow with its tables over MOVE_LIMIT moves).
    """

    world: World
    planner: Planner
    policy: TargetPolicy
    clock: Clock = field(default_factory=LogicalClock)
    max_moves: int = MOVE_LIMIT
    seed: int = 0
    time_limit: float | None = None
    rewindable: bool = True
    timer: PlanningTimer = WALL_TIMER
    rounds: list[Round] = field(default_factory=list, init=False)
    ending: Ending | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        self._snapshots: list[_Snapshot] = []
        self._pending: PendingMove | None = None
        self._before_round: _Snapshot | None = None
        self.robot, self.target = self.world.robot, self.world.target
        self.policy.reset(self.world.grid, self.target, self.robot)
        self._reset_planner()

    # -- state ----------------------------------------------------------------------------

    @property
    def moves(self) -> int:
        return len(self.rounds)

    @property
    def finished(self) -> bool:
        return self.ending is not None

    def close(self) -> None:
        """Release the planner now (a plug-in's worker and what it started), not when it is
        collected: a headless run's process may exit without collecting it."""
        if (close := getattr(self.planner, "close", None)) is not None:
            close()

    @property
    def pending(self) -> PendingMove | None:
        return self._pending

    def trail(self, who: str) -> list[Cell]:
        """Cells visited by ``"robot"`` or ``"target"``, start first."""
        start = self.world.robot if who == "robot" else self.world.target
        attribute = "robot_after" if who == "robot" else "target_after"
        return [start] + [getattr(r, attribute) for r in self.rounds]

    # -- playing --------------------------------------------------------------------------

    def begin(self, record: bool = False) -> PendingMove:
        """Start planning the next robot move (or return the one already started)."""
        if self.finished:
            raise RuntimeError("the episode has ended")
        if self._pending is None:
            self._before_round = self._snapshot() if self.rewindable else None
            try:
                search = self.planner.search(self.robot, self.target, record=record)
                self._pending = PendingMove(search, time_limit=self.time_limit,
                                            timer=self.timer)
            except (Exception, SystemExit) as error:  # plug-in code
                self._pending = PendingMove(None)
                self._pending.error, self._pending.traceback = planner_fault(error)
        return self._pending

    def commit(self) -> Round | None:
        """Finish the pending move's search, apply the rules, and record the round."""
        pending = self.begin()
        pending.step(None)
        self._pending = None
        if pending.error is not None:
            self.ending = Ending(False, at_move(pending.error, self.moves + 1), pending.traceback)
            return None
        move = pending.move
        assert move is not None
        if not self.world.grid.is_legal_robot_move(self.robot, move):
            self.ending = Ending(False, f"illegal robot move {self.robot} -> {move} "
                                        f"at move {self.moves + 1}")
            return None
        if self.time_limit is not None and pending.seconds > self.time_limit:
            took = (f"{pending.seconds:.2f} s for one move (limit {self.time_limit:g} s; "
                    f"{RAISE_LIMIT})")
            self.ending = Ending(False, f"too slow: {took}")
            return None
        return self._apply(move, pending.seconds, pending.expansions)

    def play_round(self) -> Round | None:
        """Plan and play one whole move."""
        self.begin()
        return self.commit()

    def run(self, on_round: Callable[[Round], None] | None = None) -> Ending:
        """Play until the episode ends."""
        while not self.finished:
            played = self.play_round()
            if played is not None and on_round is not None:
                on_round(played)
        assert self.ending is not None
        return self.ending

    def _apply(self, move: Cell, seconds: float, expansions: int) -> Round:
        grid = self.world.grid
        if self._before_round is not None:
            self._snapshots.append(self._before_round)
        movetime = self.clock.movetime(seconds)
        target = self.target
        for _ in range(movetime):
            target = self.policy.next_cell(grid, target, self.robot, self._rng)
        played = Round(
            self.moves + 1, self.robot, move, self.target, target, seconds, expansions, movetime
        )
        self.rounds.append(played)
        self.robot, self.target = move, target
        if is_caught(move, target):
            self.ending = Ending(True, f"caught after {self.moves} moves")
        elif self.moves >= self.max_moves:
            self.ending = Ending(False, f"move limit of {self.max_moves} reached")
        return played

    def _snapshot(self) -> _Snapshot:
        snapshot = _Snapshot(copy.deepcopy(self.policy), copy.deepcopy(self._rng))
        if self.moves % CHECKPOINT_EVERY == 0:
            snapshot.planner = self._copy_planner(self.planner)
        return snapshot

    def _copy_planner(self, planner: Planner) -> Planner:
        # The grid is immutable and may be large: share it instead of copying it.
        return copy.deepcopy(planner, memo={id(self.world.grid): self.world.grid})

    def _reset_planner(self) -> None:
        try:
            self.planner.reset(self.world.grid, self.robot, self.target)
        except (Exception, SystemExit) as error:  # plug-in code
            self.ending = Ending(False, *planner_fault(error))

    # -- rewinding ------------------------------------------------------------------------

    def rewind(self, moves: int | None = None) -> None:
        """Go back to the state after ``moves`` moves (default: one move back).

        The target policy and random stream come from snapshots; the planner's state (a path
        it follows, learned h values) is rebuilt by replaying its calls from the last
        checkpoint, so it decides exactly as it did the first time.
        """
        if not self.rewindable:
            raise RuntimeError("this episode keeps no snapshots (rewindable=False)")
        keep = self.moves - 1 if moves is None else moves
        keep = max(0, min(keep, self.moves))
        if keep == self.moves and self._pending is None and self.ending is None:
            return
        searched = self._pending is not None and self._pending.decided
        self._pending = None
        self.ending = None
        if keep == 0 and not self.rounds:  # ended before its first move: start afresh
            self._reset_planner()
        elif keep == self.moves and searched and self._before_round is not None:
            # The dropped move's search ran to its end, and a planner updates itself there (a
            # path to follow, learned h): rebuild it as it was before that search.
            self._restore_planner(keep)
        elif keep < self.moves:
            snapshot = self._snapshots[keep]
            self.policy = copy.deepcopy(snapshot.policy)
            self._rng = copy.deepcopy(snapshot.rng)
            self._restore_planner(keep)
            del self.rounds[keep:]
            del self._snapshots[keep:]
        self.robot = self.rounds[-1].robot_after if self.rounds else self.world.robot
        self.target = self.rounds[-1].target_after if self.rounds else self.world.target

    def _restore_planner(self, keep: int) -> None:
        checkpoint = keep - keep % CHECKPOINT_EVERY
        before = self._snapshots[checkpoint] if checkpoint < len(self._snapshots) else \
            self._before_round  # the checkpoint of the move that was being planned
        assert before is not None
        stored = before.planner
        assert stored is not None
        self.planner = self._copy_planner(stored)
        for played in self.rounds[checkpoint:keep]:
            self.planner.next_move(played.robot_before, played.target_before)

    def planner_before(self, number: int) -> Planner:
        """A copy of the planner as it was just before it planned move ``number`` (1-based,
        a played move), to run that move's search again exactly (a rewind shows it)."""
        if not self.rewindable:
            raise RuntimeError("this episode keeps no snapshots (rewindable=False)")
        keep = number - 1
        checkpoint = keep - keep % CHECKPOINT_EVERY
        stored = self._snapshots[checkpoint].planner
        assert stored is not None
        planner = self._copy_planner(stored)
        for played in self.rounds[checkpoint:keep]:
            planner.next_move(played.robot_before, played.target_before)
        return planner

    def planner_at_start(self) -> Planner:
        """A copy of the planner as it was before the first move, to run the episode's
        searches again exactly (a GIF of them); only a rewindable episode keeps one."""
        if not self.rewindable:
            raise RuntimeError("this episode keeps no snapshots (rewindable=False)")
        first = self._snapshots[0] if self._snapshots else self._before_round
        stored = first.planner if first is not None else None
        return self._copy_planner(stored if stored is not None else self.planner)

    def restart(self) -> None:
        """Back to the start of the same world."""
        self.rewind(0)
