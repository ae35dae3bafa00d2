"""The interceptor: real-time play that catches a predictable target in the fewest moves.

The planner models the target with a :class:`planners.targets.TargetPolicy` (the course's
minimax rule unless told otherwise). Under a deterministic model the target's next cell depends
only on the (robot, target) pair before the move, so the robot can simulate the target's answer
to any path and a breadth-first search over joint states (planners.joint_search) finds the
fewest moves to catch it. Such a search can take millions of states, too many for one move, so:

- The first call searches from the start with a large budget: most scenes are solved there
  and the robot follows the optimal joint trajectory.
- Otherwise the robot plays the breadth-first chase (planners.target_field) for k moves, which
  it can predict exactly under the model, while a joint search rooted at the state those k moves
  lead to runs ``budget`` states per move. If the search is done when the robot arrives there,
  the robot follows its optimal trajectory; if not, it looks 2k moves ahead and tries again. As
  the catch comes nearer the searches get smaller, so the end of the chase is played exactly.
- Each call checks that the target is where the model said. When it is not, the plan and the
  pending search are dropped and planning starts again from the state seen (it re-roots), so a
  wrong model costs searches but the robot still plays at least the chase.

Models the compiled search cannot predict (flee, random) are played with the chase alone; their
predicted trajectory is still shown. The planner never reads the episode's target: it sees only
(grid, robot, target) on each call. Budgets are counts of states and cells, not seconds, so it
decides the same way on every run and replays exactly when an episode is rewound.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planners.events import (
    Emit,
    InterceptionPlanned,
    NodeExpanded,
    PathPlanned,
    SearchStarted,
    TargetPredicted,
)
from planners.joint_search import MODELS, OPTIMAL, SEARCHING, JointSearch, warm_up
from planners.maps.grid import Cell, Grid, is_caught
from planners.protocol import Planner, SearchSteps
from planners.target_field import TargetField
from planners.targets import POLICIES, TargetPolicy, create_policy

#: A cell of a field search costs about this fraction of a joint state's time.
_CELLS_PER_STATE = 6
#: The seed of the random stream a random model predicts with (predictions only).
_MODEL_SEED = 0


@dataclass
class _Plan:
    """A predicted joint trajectory from the current state; ``index`` is where we are on it."""

    robots: list[Cell]
    targets: list[Cell]
    index: int = 0

    @property
    def state(self) -> tuple[Cell, Cell]:
        return self.robots[self.index], self.targets[self.index]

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

    def __init__(self, model: str = "minimax", budget: int = 3000,
                 first_budget: int = 1_500_000, lookahead: int = 8,
                 max_states: int = 8_000_000, near: int = 40,
                 rebuild_cells: int = 16384) -> None:
        """``model``: the target policy predicted. ``budget``: joint states searched per move;
        ``first_budget`` on the first call (less the cost of a distance field when the map
        needs one). ``lookahead``: moves ahead the first pending search is rooted (doubling
        while searches do not finish, up to ``max_states`` states each). ``near``: within this
        many moves of the target chase steps use exact distances; farther, a field rebuilt
        ``rebuild_cells`` cells per move."""
        super().__init__()
        if model not in POLICIES:
            raise ValueError(f"model must be one of {', '.join(POLICIES)}, got {model!r}")
        for label, value in (("budget", budget), ("first_budget", first_budget),
                             ("lookahead", lookahead), ("max_states", max_states),
                             ("near", near), ("rebuild_cells", rebuild_cells)):
            if value <= 0:
                raise ValueError(f"{label} must be positive, got {value}")
        self.model = model
        self.budget = int(budget)
        self.first_budget = int(first_budget)
        self.lookahead = int(lookahead)
        self.max_states = int(max_states)
        self.near = int(near)
        self.rebuild_cells = int(rebuild_cells)
        self._searchable = model in MODELS
        self._policy: TargetPolicy = create_policy(model)
        self._chase: TargetField | None = None
        self._plan: _Plan | None = None
        self._pending: JointSearch | None = None
        self._ahead = self.lookahead
        self._calls = 0
        self.surprises = 0  # times the target was not where the model said

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        if self._searchable:
            warm_up()
        self._chase = TargetField(grid, self.near, self.rebuild_cells)
        self._policy = create_policy(self.model)
        self._policy.reset(grid, target, robot)
        self._plan, self._pending = None, None
        self._ahead = self.lookahead
        self._calls = 0
        self.surprises = 0

    # -- one call ---------------------------------------------------------------------------

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None and self._chase is not None
        if emit is not None:
            emit(SearchStarted(robot, target, self.budget))
        state = (robot, target)
        searched: list[tuple[JointSearch, int]] = []  # (search, states before this call)
        plan = self._follow(state)
        if plan is None:
            plan = self._replan(state, searched, record=emit is not None)
        pending = self._pending
        if pending is not None and pending.status == SEARCHING and pending.root != state:
            searched.append((pending, pending.count))
            pending.advance(self.budget)
        visited = sum(search.count - before for search, before in searched)
        visited += self._chase.refresh(robot, target) // _CELLS_PER_STATE
        self._calls += 1
        if emit is not None:
            self._emit_plan(plan, emit, searched)
        yield max(1, visited)
        plan.index += 1
        return plan.robots[plan.index]

    def _follow(self, state: tuple[Cell, Cell]) -> _Plan | None:
        """The current plan if the target is where it predicted (and the plan goes on); else
        drop what was predicted (re-root)."""
        plan = self._plan
        if plan is None:
            return None
        if plan.state != state:
            self.surprises += 1
            self._plan, self._pending = None, None
            self._ahead = self.lookahead
            return None
        if not plan.at_end:
            return plan
        pending = self._pending
        if pending is not None and pending.root == state and pending.status == OPTIMAL:
            return self._adopt(pending)
        return None

    def _replan(self, state: tuple[Cell, Cell], searched: list[tuple[JointSearch, int]],
                record: bool) -> _Plan:
        """A plan from ``state``: an exact search if it finishes within this call's budget,
        else a predicted chase of the next moves with a search rooted where it leads."""
        assert self.grid is not None
        robot, target = state
        if self._searchable:
            pending = self._pending
            if pending is not None and pending.root == state and pending.status == SEARCHING:
                search = pending  # arrived before it finished: give it this call's budget too
                self._ahead = min(2 * self._ahead, 1 << 20)
            else:
                search = JointSearch(self.grid, robot, target, self.model, self.max_states)
            searched.append((search, search.count))
            search.advance(self._call_budget(robot, target))
            if search.status == OPTIMAL:
                return self._adopt(search)
        # Unsearchable models play the chase whatever is predicted: predict only what is shown.
        ahead = self._ahead if self._searchable or record else 1
        plan = self._predicted_chase(robot, target, ahead)
        self._plan, self._pending = plan, None
        if self._searchable:
            moves = len(plan.robots) - 1
            root = moves // 2 if plan.catches else moves
            if root >= 1:
                del plan.robots[root + 1:], plan.targets[root + 1:]
                self._pending = JointSearch(self.grid, plan.robots[root], plan.targets[root],
                                            self.model, self.max_states)
        return plan

    def _call_budget(self, robot: Cell, target: Cell) -> int:
        """This call's joint states: the per-move budget, or on the first call the large one
        less what the distance field will cost if the map is too large for local searches."""
        if self._calls:
            return self.budget
        free_cells = int(self.grid.width * self.grid.height - self.grid.blocked.sum())
        field_cost = free_cells // _CELLS_PER_STATE if free_cells > (2 * self.near + 3) ** 2 else 0
        return max(self.budget, self.first_budget - field_cost)

    def _adopt(self, search: JointSearch) -> _Plan:
        robots, targets = search.trajectory()
        self._plan = _Plan(robots, targets)
        self._pending = None
        self._ahead = self.lookahead
        return self._plan

    def _predicted_chase(self, robot: Cell, target: Cell, moves: int) -> _Plan:
        """The chase's next ``moves`` moves (fewer if it catches) against the model."""
        assert self.grid is not None and self._chase is not None
        robots, targets = [robot], [target]
        rng = np.random.default_rng(_MODEL_SEED)
        policy = self._policy
        for _ in range(moves):
            if is_caught(robot, target) and len(robots) > 1:
                break
            step = self._chase.step(robot, target)
            target = policy.next_cell(self.grid, target, robot, rng)
            robot = step
            robots.append(robot)
            targets.append(target)
        return _Plan(robots, targets)

    # -- events -----------------------------------------------------------------------------

    def _emit_plan(self, plan: _Plan, emit: Emit,
                   searched: list[tuple[JointSearch, int]]) -> None:
        """The robot cells of the joint states visited this call (each once, in the order
        visited), the predicted target, the path and the planned catch."""
        assert emit is not None
        for search, before in searched:
            for cell in search.new_robot_cells(before):
                emit(NodeExpanded(cell, float(search.depth)))
        emit(TargetPredicted(tuple(plan.targets[plan.index:])))
        emit(PathPlanned(tuple(plan.robots[plan.index:])))
        if plan.catches:
            emit(InterceptionPlanned(plan.robots[-1], len(plan.robots) - 1 - plan.index))
