"""The interceptor: real-time play that catches a predictable target in the fewest moves.

The planner models the target with a :class:`planners.targets.TargetPolicy` (the course's
minimax rule unless told otherwise). Under a deterministic model the target's next cell depends
only on the (robot, target) pair before the move, so the robot can simulate the target's answer
to any path and a breadth-first search over joint states (planners.joint_search) finds the
fewest moves to catch it. Such a search can take millions of states, too many for one move, so:

- The course's clock charges one target move for any call under 2 s, as for an instant one. So
  the first call, and later ones while the 95th percentile of the calls can hide them (at most
  ``heavy_calls``; planners.call_budget), may each search up to ``call_states`` states or
  ``call_seconds`` of wall-clock time, whichever comes first; the other calls search
  ``budget`` states. Most scenes are solved in the first call and the robot follows the
  optimal joint trajectory.
- Otherwise the robot walks k moves towards the unfinished search's reached state nearest the
  target (or plays the breadth-first chase, planners.target_field, which it can predict
  exactly under the model), while a joint search rooted at the state those k moves lead to
  runs on over those moves. If the search is done when the robot arrives there, the
  robot follows its optimal trajectory; if not, it looks 2k moves ahead and tries again. As the
  catch comes nearer the searches get smaller, so the end of the chase is played exactly.
- When the first search does not finish, the peers' whole episodes (chase, A* every move) from
  the robot's state are simulated too (planners.rollouts), and from the state the walk along
  the search leads to: the robot walks only if the peers from there still catch as soon as
  from here, else it follows the best peer's episode, rooting searches along it; arriving at a
  root whose search is not done, it follows the best peer from there. So under the model it
  never needs more moves than a peer whose episode was simulated to its end. A finished peer's
  episode also bounds the search from its root (JointSearch.tighten): states that cannot catch
  within its moves are not kept (a quarter to a half of them on 96 x 96 random maps).
- Each call checks that the target is where the model said; if not, it re-roots: the plan and
  the pending search are dropped, and the robot chases until the model has predicted
  ``trust`` moves in a row, so a wrong model costs no more than chasing.

Models the compiled search cannot predict (flee, random) are played with the chase alone; their
predicted trajectory is still shown. The planner never reads the episode's target: it sees only
(grid, robot, target) on each call. Budgets are counts of states and cells; the seconds caps
(of large calls, so that a call stays within the course's 2 s, and of 1 ms on ordinary calls)
bind only on a slow or loaded machine, and calls count as slow only when they take over 2 ms,
so an episode replays exactly when rewound unless the machine's load changed a call.
"""

from __future__ import annotations

import time

import numpy as np

from planners import astar_kernel, distances, joint_search
from planners.call_budget import REFRESH_SECONDS, Allowance, CallBudget
from planners.chase import chase_step
from planners.events import Emit, SearchStarted
from planners.joint_plan import JointPlan, Progress, emit_plan
from planners.joint_search import MODELS, OPTIMAL, SEARCHING, JointSearch
from planners.maps.grid import Cell, Grid, chebyshev, is_caught
from planners.protocol import Planner, SearchSteps
from planners.rollouts import Rollout, Step, advance_all, astar_rule, best, bound_search, chase_rule
from planners.target_field import TargetField, beyond
from planners.targets import POLICIES, TargetPolicy, create_policy

#: Cells of the first distance field built per call: a whole 5000 x 5000 map takes over a
#: second, so on the largest maps the first moves are straight-line steps while it is built.
_FIELD_CELLS_PER_CALL = 4_000_000
_MAX_AHEAD = 1 << 10  # the longest look-ahead of a pending search, in moves
#: Shares of a large call's time: the search from the robot's state, then (when it does not
#: finish) the peers' episodes from here and from where the walk leads, then the pending search;
#: the rest advances the pending root's rollouts.
_ROOT_SHARE, _HERE_SHARE, _THERE_SHARE, _SEARCH_SHARE = 0.5, 0.7, 0.85, 0.95
_PREDICT_SHARE = 0.5  # of ``call_seconds``: the longest a predicted chase is computed
#: The longest rollout of a peer, in moves (the course's move limit); moves per large call; no
#: rollouts on maps with more free cells than this (one chase step searches most of them).
_ROLLOUT_MOVES, _ROLLOUT_STEPS, _ROLLOUT_CELLS = 20_000, 256, 2_000_000
_MODEL_SEED = 0  # the seed of a random model's predictions
#: A walk weighed in a large call: the plan, the search rooted where it leads, the peers'
#: episodes from there, the move at which the robot gets there.
_Walk = tuple[JointPlan, JointSearch | None, list[Rollout], int]


class Interceptor(Planner):
    """Fewest moves against a modelled target, in real time: an exact joint-state search spread
    over the moves while a predictable chase plays, re-rooted when the target surprises it."""

    name = "interceptor"
    summary = "exact joint-state search against a model of the target, spread over the moves"

    def __init__(self, model: str = "minimax", budget: int = 1000,
                 call_states: int = 3_750_000, call_seconds: float = 1.25,
                 heavy_calls: int = 13, lookahead: int = 16,
                 max_states: int = 24_000_000, near: int = 16,
                 rebuild_cells: int = 8192, trust: int = 16) -> None:
        """``model``: the target policy predicted. ``budget``: joint states searched per move
        (within a millisecond); ``call_states`` (and at most ``call_seconds`` of wall-clock
        time, 0.075 s on maps under 10,000 cells) in the first call and in at most
        ``heavy_calls`` later ones. ``lookahead``: moves ahead the first pending search is
        rooted (doubling while searches do not finish, up to ``max_states`` states each: 24
        million states take about 1 GB). ``near``: within this many cells of the target chase
        steps use exact distances; farther, a field rebuilt ``rebuild_cells`` cells per move.
        ``trust``: after the target surprised it, the planner only chases until the model has
        predicted this many moves in a row."""
        super().__init__()
        if model not in POLICIES:
            raise ValueError(f"model must be one of {', '.join(POLICIES)}, got {model!r}")
        for label, value in (("budget", budget), ("call_states", call_states),
                             ("lookahead", lookahead), ("max_states", max_states),
                             ("near", near), ("rebuild_cells", rebuild_cells),
                             ("trust", trust)):
            if value <= 0:
                raise ValueError(f"{label} must be positive, got {value}")
        if call_seconds <= 0:
            raise ValueError(f"call_seconds must be positive, got {call_seconds}")
        if heavy_calls < 0:
            raise ValueError(f"heavy_calls must not be negative, got {heavy_calls}")
        self.model = model
        self.budget, self.call_states = int(budget), int(call_states)
        self.call_seconds, self.heavy_calls = float(call_seconds), int(heavy_calls)
        self._budget = CallBudget(self.budget, self.call_states, self.call_seconds,
                                  self.heavy_calls)
        self.lookahead = int(lookahead)
        self.max_states = int(max_states)
        self.near = int(near)
        self.rebuild_cells = int(rebuild_cells)
        self.trust = int(trust)
        self._searchable = model in MODELS
        self._policy: TargetPolicy = create_policy(model)
        self._chase: TargetField | None = None
        self._plan: JointPlan | None = None
        self._pending: JointSearch | None = None
        self._rollouts: list[Rollout] = []  # the peers' episodes from the pending root
        self._pending_move = 0  # the move at which the robot reaches the pending root
        self._rules: list[Step] = []  # their move rules on this grid, made on first use
        self._ahead = self.lookahead
        self.surprises = 0  # times the target was not where the model said
        self._streak = 0  # moves the model has predicted in a row

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        began = time.perf_counter()
        super().reset(grid, robot, target)
        distances.warm_up(grid)
        if self._searchable:
            joint_search.warm_up(grid)
            astar_kernel.warm_up(grid)  # the astar peer's rollouts load it in no timed call
        self._chase = TargetField(grid, self.near, self.rebuild_cells)
        self._free_cells = int(grid.blocked.size - grid.blocked.sum())
        self._policy = create_policy(self.model)
        self._policy.reset(grid, target, robot)
        self._plan, self._pending, self._rollouts, self._rules = None, None, [], []
        self._ahead = self.lookahead
        self.surprises = self._streak = 0
        self._budget.reset(grid.width, grid.height, time.perf_counter() - began)

    # -- one call ---------------------------------------------------------------------------

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None and self._chase is not None
        started = time.perf_counter()
        if emit is not None:
            emit(SearchStarted(robot, target, self.budget))
        state = (robot, target)
        searched: list[Progress] = []
        heavy = self._budget.heavy_allowed()
        allowance = self._budget.allowance()
        self._observe(state)
        if not self._chase.prepare(robot, target, _FIELD_CELLS_PER_CALL):
            plan = self._plan = self._greedy(robot, target)
        elif self.surprises and self._streak < self.trust:
            plan = self._plan = self._predicted_chase(robot, target, 1)
        else:
            plan = self._follow(state) or self._replan(state, searched, allowance, heavy,
                                                       record=emit is not None)
        pending = self._pending
        if pending is not None and pending.status == SEARCHING and pending.root != state:
            searched.append(Progress(pending))
            bound_search(pending, self._rollouts)
            allowance.spend(pending, _SEARCH_SHARE)
            self._budget.prove(self._pending_move + pending.lower_bound)
            if pending.status == OPTIMAL and heavy:
                pending.trajectory()  # rebuilt now, not in the ordinary call that arrives
            elif pending.status == SEARCHING and heavy:
                advance_all(self._rollouts, allowance.deadline, _ROLLOUT_STEPS)  # the fallback
                bound_search(pending, self._rollouts)
        if not heavy and any(p.search.status == SEARCHING for p in searched):
            self._budget.reached(self.budget - allowance.states)
        if not plan.catches:  # an exact plan to the catch needs no chase steps
            self._chase.refresh(robot, target, None if heavy else started + REFRESH_SECONDS)
        self._budget.end_call(heavy and bool(searched), time.perf_counter() - started)
        if emit is not None:
            emit_plan(plan, emit, searched)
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

    def _follow(self, state: tuple[Cell, Cell]) -> JointPlan | None:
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

    def _replan(self, state: tuple[Cell, Cell], searched: list[Progress],
                allowance: Allowance, heavy: bool, record: bool) -> JointPlan:
        """A plan from ``state``: an exact search if it finishes within this call's budget,
        else the best peer's simulated episode from here or a walk along the search, with a
        search rooted ahead; a predicted chase of the next moves when neither is known."""
        assert self.grid is not None
        robot, target = state
        pending = self._plan_end_search(state)
        self._pending = None
        if self._searchable:
            if pending is not None:  # arrived before it finished: look further ahead next
                self._ahead = min(2 * self._ahead, _MAX_AHEAD)
            search = pending or self._search_from(robot, target)
            searched.append(Progress(search))
            bound_search(search, self._rollouts)
            allowance.spend(search, _ROOT_SHARE if heavy else 1.0)
            self._budget.prove(self._budget.calls + search.lower_bound)
            if search.status == OPTIMAL:
                return self._adopt(search)
            fallback = best(self._rollouts)
            if fallback is not None and (fallback.robots[0], fallback.targets[0]) == state:
                return self._follow_rollout(fallback)
            if search.status == SEARCHING and search.depth and heavy:
                return self._walk_or_peer(state, search, allowance)
        # Unsearchable models play the chase whatever is predicted: predict only what is shown.
        ahead = self._ahead if self._searchable or record else 1
        # With large calls left the pending search's size is not guessed: ``ahead`` moves on.
        until = allowance.started + _PREDICT_SHARE * self.call_seconds
        plan = self._predicted_chase(robot, target, ahead,
                                     to_root=self._searchable and not heavy, deadline=until,
                                     unfinished=search if self._searchable else None)
        self._plan = plan
        if self._searchable:
            root = len(plan.robots) - (2 if plan.catches else 1)
            if root >= 1:
                plan.cut(root)
                self._root_ahead(plan, self._ahead)
        return plan

    def _walk_or_peer(self, state: tuple[Cell, Cell], search: JointSearch,
                      allowance: Allowance) -> JointPlan:
        """With the search from ``state`` unfinished: walk towards one of its reached states
        nearest the target (two readings of nearest: the one whose peers' episodes from there
        catch sooner, the first when neither is known), searching from ``ahead`` moves on, if
        those episodes catch no later than the best peer's from here; else follow that peer,
        searching along it."""
        assert self._chase is not None
        here = self._peers(*state)
        advance_all(here, allowance.until(_HERE_SHARE), _ROLLOUT_STEPS)
        if bound_search(search, here):  # fewer states to the optimum: search on a while
            allowance.spend(search, _HERE_SHARE)
            if search.status == OPTIMAL:
                return self._adopt(search)
        peer = best(here)
        if search.status != SEARCHING and peer is not None:  # it gave up: at its state limit
            return self._follow_rollout(peer)
        reach = self._chase.field(*state)  # moves to the target: walls count
        ends = dict.fromkeys((search.nearest_in_level(reach.dist, beyond(reach)),
                              search.nearest_along(reach.dist)))
        options: list[_Walk] = []
        chosen: tuple[int, _Walk] | None = None  # the moves its peers bound it by, the walk
        share = (_THERE_SHARE - _HERE_SHARE) / len(ends)
        for number, end in enumerate(ends):
            walk = JointPlan(*search.path_to(end, search.depth))
            walk.cut(self._ahead)
            moves = self._root_ahead(walk, self._ahead)
            advance_all(self._rollouts, allowance.until(_HERE_SHARE + (number + 1) * share),
                        _ROLLOUT_STEPS)
            there = best(self._rollouts)
            options.append((walk, self._pending, self._rollouts, self._pending_move))
            if there is None:
                continue
            total = moves + len(there.robots) - 1
            if (peer is None or total <= len(peer.robots) - 1) and (
                    chosen is None or total < chosen[0]):
                chosen = (total, options[-1])
        if chosen is None and peer is not None:
            return self._follow_rollout(peer)
        self._plan, self._pending, self._rollouts, self._pending_move = (
            options[0] if chosen is None else chosen[1])
        return self._plan

    def _follow_rollout(self, rollout: Rollout) -> JointPlan:
        """Follow a peer's simulated episode, with a search rooted ahead along it."""
        plan = self._plan = JointPlan(list(rollout.robots), list(rollout.targets))
        self._root_ahead(plan, self._ahead)
        return plan

    def _peers(self, robot: Cell, target: Cell) -> list[Rollout]:
        """The peers' episodes from (robot, target), to be simulated; none on large maps."""
        assert self.grid is not None
        if self._free_cells > _ROLLOUT_CELLS:
            return []
        if not self._rules:
            self._rules = [chase_rule(self.grid), astar_rule(self.grid)]
        return [Rollout(self.grid, robot, target, rule, self._policy, _ROLLOUT_MOVES)
                for rule in self._rules]

    def _root_ahead(self, plan: JointPlan, moves: int) -> int:
        """Root the pending search ``moves`` on along ``plan`` (before its catch), with the
        peers' rollouts from there while large calls are left; the moves to that root."""
        root = min(plan.index + moves, len(plan.robots) - (2 if plan.catches else 1))
        self._pending, self._rollouts = None, []
        if root <= plan.index:
            return 0
        robot, target = plan.robots[root], plan.targets[root]
        self._pending = self._search_from(robot, target)
        self._pending_move = self._budget.calls + root - plan.index
        if self._budget.heavy_allowed():
            self._rollouts = self._peers(robot, target)
        return root - plan.index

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

    def _adopt(self, search: JointSearch) -> JointPlan:
        robots, targets = search.trajectory()
        self._plan = JointPlan(robots, targets)
        self._pending, self._rollouts = None, []
        self._ahead = self.lookahead
        return self._plan

    def _greedy(self, robot: Cell, target: Cell) -> JointPlan:
        """The straight-line step (the course baseline's), while the first field is built."""
        assert self.grid is not None
        step = chase_step(self.grid, robot, target, lambda cell: 0)
        rng = np.random.default_rng(_MODEL_SEED)
        return JointPlan([robot, step],
                         [target, self._policy.next_cell(self.grid, target, robot, rng)])

    def _predicted_chase(self, robot: Cell, target: Cell, moves: int, to_root: bool = False,
                         deadline: float | None = None,
                         unfinished: JointSearch | None = None) -> JointPlan:
        """The chase's next ``moves`` moves against the model, fewer if it catches, at the
        ``deadline`` (perf_counter: a thousand moves on map7 take a tenth of a second) or, with
        ``to_root``, once it reaches a state a search could finish from in time.

        A search of d levels visits about (2d + 1)^2 states (the robot's cells within d moves
        of a cornered target), with d at least the Chebyshev distance between robot and target
        and at least what ``unfinished`` (the search from here, cut by this call) proved less
        the k moves; a search rooted k moves ahead gets k ordinary calls' reach."""
        assert self.grid is not None and self._chase is not None
        robots, targets = [robot], [target]
        rng = np.random.default_rng(_MODEL_SEED)
        policy = self._policy
        floor = 0 if unfinished is None else unfinished.lower_bound
        # Ordinary calls that reach under half their budget (numpy's loops on a small map) give
        # a search rooted next to the robot too few states to finish it: root it where those
        # calls can reach at least the states the unfinished search had.
        starved = unfinished is not None and 2 * self._budget.light_reach < self.budget
        least = unfinished.count if starved else 0
        for k in range(1, moves + 1):
            step = self._chase.step(robot, target)
            target = policy.next_cell(self.grid, target, robot, rng)
            robot = step
            robots.append(robot)
            targets.append(target)
            if is_caught(robot, target):
                break
            depth = max(chebyshev(robot, target), floor - k)
            if to_root and max((2 * depth + 1) ** 2, least) <= k * self._budget.light_reach:
                break
            if deadline is not None and time.perf_counter() >= deadline:
                break
        return JointPlan(robots, targets)
