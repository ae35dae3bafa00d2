"""The interceptor: real-time play that catches a predictable target in the fewest moves.

The planner models the target with a :class:`planners.targets.TargetPolicy` (the course's
minimax rule unless told otherwise). Under a deterministic model the target's next cell depends
only on the (robot, target) pair before the move, so the robot can simulate the target's answer
to any path and a breadth-first search over joint states (planners.joint_search) finds the
fewest moves to catch it. Such a search can take millions of states, too many for one move, so:

- The course's clock charges one target move for any call under 2 s, as for an instant one. So
  the first ``heavy_calls`` calls that have a search to run may each search up to
  ``call_states`` states or ``call_seconds`` of wall-clock time, whichever comes first; later
  calls search ``budget`` states. Most scenes are solved in the first call and the robot
  follows the optimal joint trajectory.
- Otherwise the robot plays the breadth-first chase (planners.target_field) for k moves, which
  it can predict exactly under the model, while a joint search rooted at the state those k moves
  lead to runs on over those moves. If the search is done when the robot arrives there, the
  robot follows its optimal trajectory; if not, it looks 2k moves ahead and tries again. As the
  catch comes nearer the searches get smaller, so the end of the chase is played exactly.
- Meanwhile the peers' whole episodes (chase, A* every move) from the pending root are
  simulated (planners.rollouts); if the search is not done there, the robot follows the one
  that catches sooner.
- Each call checks that the target is where the model said; if not, it re-roots: the plan and
  the pending search are dropped, and the robot chases until the model has predicted
  ``trust`` moves in a row, so a wrong model costs no more than chasing.

Models the compiled search cannot predict (flee, random) are played with the chase alone; their
predicted trajectory is still shown. The planner never reads the episode's target: it sees only
(grid, robot, target) on each call. Budgets are counts of states and cells; the seconds cap only
binds on a slow or loaded machine (so that a call stays within the course's 2 s), so an episode
replays exactly when rewound unless that cap cut a call short.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planners import distances, joint_search
from planners.chase import chase_step
from planners.events import (
    Emit,
    FrontierChosen,
    InterceptionPlanned,
    NodeExpanded,
    NodeOpened,
    PathPlanned,
    SearchStarted,
    TargetPredicted,
)
from planners.joint_search import (
    CHUNK_STATES,
    MODELS,
    OPTIMAL,
    SEARCHING,
    Allowance,
    JointSearch,
)
from planners.maps.grid import Cell, Grid, chebyshev, is_caught
from planners.protocol import Planner, SearchSteps
from planners.rollouts import Rollout, Step, advance_all, astar_rule, best, chase_rule
from planners.target_field import TargetField
from planners.targets import POLICIES, TargetPolicy, create_policy

#: Cells of the first distance field built per call: a whole 5000 x 5000 map takes over a
#: second, so on the largest maps the first moves are straight-line steps while it is built.
_FIELD_CELLS_PER_CALL = 4_000_000
_MAX_AHEAD = 1 << 10  # the longest look-ahead of a pending search, in moves
#: On maps of fewer cells than this a call never searches longer than _SMALL_MAP_SECONDS, so
#: that small maps stay interactive (their searches are small: a few calls finish them).
_SMALL_MAP_CELLS = 10_000
_SMALL_MAP_SECONDS = 0.06
_SEARCH_SHARE = 0.75  # of a large call's time, for the pending search; the rest for rollouts
_HEAVY_SHARE = 0.04  # large calls: at most this share of the moves the episode must last
#: The longest rollout of a peer, in moves (the course's move limit); moves per large call; no
#: rollouts on maps with more free cells than this (one chase step searches most of them).
_ROLLOUT_MOVES, _ROLLOUT_STEPS, _ROLLOUT_CELLS = 20_000, 256, 2_000_000
_MODEL_SEED = 0  # the seed of a random model's predictions


class _Progress:
    """What one call did to a joint search: the states it reached and expanded."""

    def __init__(self, search: JointSearch) -> None:
        self.search = search
        self.count, self.index = search.count, search.index

    def expanded(self) -> int:
        return self.search.index - self.index

    def reached_cells(self) -> list[Cell]:
        return self.search.robot_cells(self.count, self.search.count)

    def expanded_cells(self) -> list[Cell]:
        return self.search.robot_cells(self.index, self.search.index)


@dataclass
class _Plan:
    """A predicted joint trajectory from the current state; ``index`` is where we are on it."""

    robots: list[Cell]
    targets: list[Cell]
    index: int = 0

    state = property(lambda self: (self.robots[self.index], self.targets[self.index]))

    @property
    def catches(self) -> bool:
        return is_caught(self.robots[-1], self.targets[-1])

    @property
    def at_end(self) -> bool:
        return self.index == len(self.robots) - 1


class Interceptor(Planner):
    """Fewest moves against a modelled target, in real time: an exact joint-state search spread
    over the moves while a predictable chase plays, re-rooted when the target surprises it."""

    name = "interceptor"
    summary = "exact joint-state search against a model of the target, spread over the moves"

    def __init__(self, model: str = "minimax", budget: int = 1000,
                 call_states: int = 1_500_000, call_seconds: float = 0.8,
                 heavy_calls: int = 16, lookahead: int = 16,
                 max_states: int = 24_000_000, near: int = 16,
                 rebuild_cells: int = 8192, trust: int = 16) -> None:
        """``model``: the target policy predicted. ``budget``: joint states searched per move;
        ``call_states`` (and at most ``call_seconds`` of wall-clock time, 0.06 s on maps under
        10,000 cells) in each of the first ``heavy_calls`` calls that search. ``lookahead``:
        moves ahead the first pending search is rooted (doubling while searches do not finish,
        up to ``max_states`` states each: 24 million states take about 1 GB). ``near``: within
        this many cells of the target chase steps use exact distances; farther, a field
        rebuilt ``rebuild_cells`` cells per move. ``trust``: after the target surprised it,
        the planner only chases until the model has predicted this many moves in a row."""
        super().__init__()
        if model not in POLICIES:
            raise ValueError(f"model must be one of {', '.join(POLICIES)}, got {model!r}")
        for label, value in (("budget", budget), ("call_states", call_states),
                             ("lookahead", lookahead), ("max_states", max_states),
                             ("near", near), ("rebuild_cells", rebuild_cells),
                             ("trust", trust)):
            if value <= 0:
                raise ValueError(f"{label} must be positive, got {value}")
        self.model = model
        self.budget = int(budget)
        self.call_states = int(call_states)
        if call_seconds <= 0:
            raise ValueError(f"call_seconds must be positive, got {call_seconds}")
        self.call_seconds = float(call_seconds)
        if heavy_calls < 0:
            raise ValueError(f"heavy_calls must not be negative, got {heavy_calls}")
        self.heavy_calls = int(heavy_calls)
        self._heavy_used = 0  # large calls made
        self._horizon = 0  # moves the episode is proven to last at least, under the model
        self.lookahead = int(lookahead)
        self.max_states = int(max_states)
        self.near = int(near)
        self.rebuild_cells = int(rebuild_cells)
        self.trust = int(trust)
        self._searchable = model in MODELS
        self._policy: TargetPolicy = create_policy(model)
        self._chase: TargetField | None = None
        self._plan: _Plan | None = None
        self._pending: JointSearch | None = None
        self._rollouts: list[Rollout] = []  # the peers' episodes from the pending root
        self._pending_move = 0  # the move at which the robot reaches the pending root
        self._rules: list[Step] = []  # their move rules on this grid, made on first use
        self._ahead = self.lookahead
        self._calls = 0
        self.surprises = 0  # times the target was not where the model said
        self._streak = 0  # moves the model has predicted in a row

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        distances.warm_up(grid)
        if self._searchable:
            joint_search.warm_up(grid)
        self._heavy_used = 0  # large calls made
        self._horizon = 0  # moves the episode is proven to last at least, under the model
        self._chase = TargetField(grid, self.near, self.rebuild_cells)
        self._free_cells = int(grid.blocked.size - grid.blocked.sum())
        self._policy = create_policy(self.model)
        self._policy.reset(grid, target, robot)
        self._plan, self._pending, self._rollouts, self._rules = None, None, [], []
        self._ahead = self.lookahead
        self._calls = 0
        self.surprises = self._streak = 0

    # -- one call ---------------------------------------------------------------------------

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None and self._chase is not None
        if emit is not None:
            emit(SearchStarted(robot, target, self.budget))
        state = (robot, target)
        searched: list[_Progress] = []
        allowance = self._allowance()
        self._observe(state)
        if not self._chase.prepare(robot, target, _FIELD_CELLS_PER_CALL):
            plan = self._plan = self._greedy(robot, target)
        elif self.surprises and self._streak < self.trust:
            plan = self._plan = self._predicted_chase(robot, target, 1)
        else:
            plan = self._follow(state) or self._replan(state, searched, allowance,
                                                       record=emit is not None)
        pending = self._pending
        if pending is not None and pending.status == SEARCHING and pending.root != state:
            searched.append(_Progress(pending))
            allowance.spend(pending, _SEARCH_SHARE)
            self._horizon = max(self._horizon, self._pending_move + pending.lower_bound)
            if pending.status == SEARCHING and allowance.deadline is not None:
                advance_all(self._rollouts, allowance.deadline, _ROLLOUT_STEPS)  # the fallback
        if allowance.deadline is not None and searched:
            self._heavy_used += 1
        if not plan.catches:  # an exact plan to the catch needs no chase steps
            self._chase.refresh(robot, target)
        self._calls += 1
        if emit is not None:
            self._emit_plan(plan, emit, searched)
        yield sum(progress.expanded() for progress in searched)
        plan.index += 1
        return plan.robots[plan.index]

    def _observe(self, state: tuple[Cell, Cell]) -> None:
        """Check the model's prediction of this state; on a surprise drop what was predicted
        (the plan, the search rooted ahead) so that planning starts again from here."""
        plan = self._plan
        if plan is None:
            return
        if plan.state == state:
            self._streak += 1
            return
        self.surprises += 1
        self._streak = 0
        self._plan, self._pending, self._rollouts = None, None, []
        self._ahead = self.lookahead

    def _follow(self, state: tuple[Cell, Cell]) -> _Plan | None:
        """The current plan if it goes on from here, or the pending search's if it is done."""
        plan = self._plan
        if plan is None:
            return None
        pending = self._pending
        if pending is not None and pending.root == state:
            if pending.status == OPTIMAL:
                return self._adopt(pending)
            if not plan.at_end:  # a followed rollout passes a root unfinished: look further
                self._ahead = min(2 * self._ahead, _MAX_AHEAD)
                self._root_ahead(plan, self._ahead)
        return None if plan.at_end else plan

    def _heavy_allowed(self) -> bool:
        """Whether this call may be large: at most ``heavy_calls`` of them, and at most
        HEAVY_SHARE of the moves the episode is proven to last (so that the 95th
        percentile of calls stays small), the first call always."""
        return self._heavy_used < min(self.heavy_calls,
                                      max(1, int(_HEAVY_SHARE * self._horizon)))

    def _allowance(self) -> Allowance:
        """This call's search: large while heavy calls are left, else ``budget`` states."""
        assert self.grid is not None
        if not self._heavy_allowed():
            return Allowance(self.budget)
        seconds, chunk = self.call_seconds, CHUNK_STATES
        if self.grid.width * self.grid.height < _SMALL_MAP_CELLS:
            seconds, chunk = min(seconds, _SMALL_MAP_SECONDS), CHUNK_STATES // 25
        return Allowance(max(self.call_states, self.budget), seconds, chunk)

    def _replan(self, state: tuple[Cell, Cell], searched: list[_Progress],
                allowance: Allowance, record: bool) -> _Plan:
        """A plan from ``state``: an exact search if it finishes within this call's budget,
        else a predicted chase of the next moves with a search rooted where it leads."""
        assert self.grid is not None
        robot, target = state
        pending = self._plan_end_search(state)
        self._pending = None
        if self._searchable:
            if pending is not None:  # arrived before it finished: look further ahead next
                self._ahead = min(2 * self._ahead, _MAX_AHEAD)
            search = pending or self._search_from(robot, target)
            searched.append(_Progress(search))
            allowance.spend(search)
            self._horizon = max(self._horizon, self._calls + search.lower_bound)
            if search.status == OPTIMAL:
                return self._adopt(search)
            fallback = best(self._rollouts)
            if fallback is not None and (fallback.robots[0], fallback.targets[0]) == state:
                plan = self._plan = _Plan(list(fallback.robots), list(fallback.targets))
                self._root_ahead(plan, self._ahead)
                return plan
            if search.status == SEARCHING and search.depth and self._heavy_allowed():
                # Walk towards the reached state nearest the target, searching from ahead.
                plan = self._plan = _Plan(*search.path_to(search.nearest_in_level(),
                                                          search.depth))
                del plan.robots[self._ahead + 1:], plan.targets[self._ahead + 1:]
                self._root_ahead(plan, self._ahead)
                return plan
        # Unsearchable models play the chase whatever is predicted: predict only what is shown.
        ahead = self._ahead if self._searchable or record else 1
        # With large calls left the pending search's size is not guessed: ``ahead`` moves on.
        plan = self._predicted_chase(robot, target, ahead,
                                     to_root=self._searchable and not self._heavy_allowed())
        self._plan = plan
        if self._searchable:
            root = len(plan.robots) - (2 if plan.catches else 1)
            if root >= 1:
                del plan.robots[root + 1:], plan.targets[root + 1:]
                self._root_ahead(plan, self._ahead)
        return plan

    def _root_ahead(self, plan: _Plan, moves: int) -> None:
        """Root the pending search ``moves`` on along ``plan`` (before its catch), with the
        peers' rollouts from there while large calls are left."""
        assert self.grid is not None
        root = min(plan.index + moves, len(plan.robots) - (2 if plan.catches else 1))
        self._pending, self._rollouts = None, []
        if root <= plan.index:
            return
        robot, target = plan.robots[root], plan.targets[root]
        self._pending = self._search_from(robot, target)
        self._pending_move = self._calls + root - plan.index
        if self._heavy_allowed() and self._free_cells <= _ROLLOUT_CELLS:
            if not self._rules:
                self._rules = [chase_rule(self.grid), astar_rule(self.grid)]
            self._rollouts = [Rollout(self.grid, robot, target, rule, self._policy,
                                      _ROLLOUT_MOVES) for rule in self._rules]

    def _search_from(self, robot: Cell, target: Cell) -> JointSearch:
        """A joint search that prefers the chase's move among equally fast ones: when the
        model is wrong, the chase's move is the one that holds up (a random target does not
        run from the robot)."""
        assert self.grid is not None and self._chase is not None
        preferred = self._chase.step(robot, target)
        return JointSearch(self.grid, robot, target, self.model, self.max_states, preferred)

    def _plan_end_search(self, state: tuple[Cell, Cell]) -> JointSearch | None:
        """The search rooted where the robot now is, if one was started there and can go on."""
        pending = self._pending
        if pending is not None and pending.root == state and pending.status == SEARCHING:
            return pending
        return None

    def _adopt(self, search: JointSearch) -> _Plan:
        robots, targets = search.trajectory()
        self._plan = _Plan(robots, targets)
        self._pending, self._rollouts = None, []
        self._ahead = self.lookahead
        return self._plan

    def _greedy(self, robot: Cell, target: Cell) -> _Plan:
        """The straight-line step (the course baseline's), while the first field is built."""
        assert self.grid is not None
        step = chase_step(self.grid, robot, target, lambda cell: 0)
        rng = np.random.default_rng(_MODEL_SEED)
        return _Plan([robot, step], [target, self._policy.next_cell(self.grid, target, robot, rng)])

    def _predicted_chase(self, robot: Cell, target: Cell, moves: int,
                         to_root: bool = False) -> _Plan:
        """The chase's next ``moves`` moves against the model, fewer if it catches or, with
        ``to_root``, once it reaches a state a search could finish from in time.

        A search of d levels visits about (2d + 1)^2 states (the robot's cells within d moves
        of a cornered target), with d at least the Chebyshev distance between robot and target;
        a search rooted k moves ahead gets k budgets."""
        assert self.grid is not None and self._chase is not None
        robots, targets = [robot], [target]
        rng = np.random.default_rng(_MODEL_SEED)
        policy = self._policy
        for k in range(1, moves + 1):
            step = self._chase.step(robot, target)
            target = policy.next_cell(self.grid, target, robot, rng)
            robot = step
            robots.append(robot)
            targets.append(target)
            if is_caught(robot, target):
                break
            if to_root and (2 * chebyshev(robot, target) + 1) ** 2 <= k * self.budget:
                break
        return _Plan(robots, targets)

    # -- events -----------------------------------------------------------------------------

    def _emit_plan(self, plan: _Plan, emit: Emit, searched: list[_Progress]) -> None:
        """The robot cells of the joint states reached and expanded this call (each once, in
        search order), the predicted target, the path, and the planned catch."""
        assert emit is not None
        for progress in searched:
            depth = float(progress.search.depth)
            for cell in progress.reached_cells():
                emit(NodeOpened(cell, depth, 0.0, None))
            for cell in progress.expanded_cells():
                emit(NodeExpanded(cell, depth))
        emit(TargetPredicted(tuple(plan.targets[plan.index:])))
        emit(PathPlanned(tuple(plan.robots[plan.index:])))
        end = len(plan.robots) - 1 - plan.index
        emit(FrontierChosen(plan.robots[-1], float(end)))
        if plan.catches:
            emit(InterceptionPlanned(plan.robots[-1], end))
