"""The contract every registered planner keeps, checked on random small worlds."""

import numpy as np
import pytest
from hypothesis import given, settings

from game.engine.episode import Episode
from planners.events import (
    FrontierChosen,
    NodeExpanded,
    NodeOpened,
    OpenFull,
    OuterAdded,
    PathPlanned,
    SearchStarted,
)
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import create_planner, planner_names
from planners.targets import RandomWalk, Stationary
from tests.strategies import worlds

BUILTIN = ["greedy", "astar", "dijkstra", "limited-astar", "rtaa", "lrta", "desized", "chase",
           "interceptor"]
BUDGETED = {"limited-astar": 20, "rtaa": 20, "lrta": 20}
SMALL_BLOCKS = {"desized": {"m": 3, "inner": "limited-astar"}}  # several blocks on small worlds


def make(name: str):
    if name in BUDGETED:
        return create_planner(name, n=BUDGETED[name])
    return create_planner(name, **SMALL_BLOCKS.get(name, {}))


def test_every_builtin_is_registered():
    assert set(BUILTIN) <= set(planner_names())


@pytest.mark.parametrize("name", BUILTIN)
@settings(max_examples=25, deadline=None)
@given(world=worlds())
def test_every_move_is_legal(name, world):
    episode = Episode(world, make(name), RandomWalk(), max_moves=40, seed=1)
    episode.run()
    assert "illegal" not in episode.ending.reason
    for played in episode.rounds:
        assert world.grid.is_legal_robot_move(played.robot_before, played.robot_after)


@pytest.mark.parametrize("name", BUILTIN)
@settings(max_examples=15, deadline=None)
@given(world=worlds())
def test_stepping_gives_the_same_move_and_events_as_running(name, world):
    whole, stepped = make(name), make(name)
    for planner in (whole, stepped):
        planner.reset(world.grid, world.robot, world.target)
    search = whole.search(world.robot, world.target, record=True)
    move = search.run()
    events = search.take_events()
    paced = stepped.search(world.robot, world.target, record=True)
    paced_events = []
    while not paced.finished:
        paced_events += paced.step(1)
    assert paced.move == move and paced_events == events
    shown = sum(isinstance(e, NodeExpanded) for e in events)
    if name in ("desized", "interceptor"):
        # desized shows its expansions on the small map as a path, not cells; the interceptor
        # counts joint states and shows their robot cells, each once
        assert paced.expansions >= shown
    else:
        assert paced.expansions == shown


@pytest.mark.parametrize("name", ["rtaa", "lrta"])
@settings(max_examples=25, deadline=None)
@given(world=worlds(max_side=12, max_density=0.2))
def test_the_expansion_budget_is_respected(name, world):
    planner = make(name)
    planner.reset(world.grid, world.robot, world.target)
    search = planner.search(world.robot, world.target, record=True)
    search.run()
    assert search.expansions <= BUDGETED[name]


@settings(max_examples=25, deadline=None)
@given(world=worlds(max_side=12, max_density=0.2))
def test_open_stops_growing_once_full(world):
    planner = make("limited-astar")
    planner.reset(world.grid, world.robot, world.target)
    search = planner.search(world.robot, world.target, record=True)
    search.run()
    events = search.take_events()
    full = [i for i, e in enumerate(events) if isinstance(e, OpenFull)]
    assert len(full) <= 1
    if full:
        assert events[full[0]].length >= BUDGETED["limited-astar"]
        assert not any(isinstance(e, NodeOpened) for e in events[full[0]:])
    else:
        assert not any(isinstance(e, OuterAdded) for e in events)


@pytest.mark.parametrize("name", BUILTIN)
def test_events_tell_a_consistent_story(name):
    grid = Grid.empty(12, 9)
    planner = make(name)
    planner.reset(grid, (0, 0), (11, 8))
    search = planner.search((0, 0), (11, 8), record=True)
    move = search.run()
    events = search.take_events()
    assert isinstance(events[0], SearchStarted)
    opened = {e.cell for e in events if isinstance(e, (NodeOpened, OuterAdded))}
    for event in events:
        if isinstance(event, NodeExpanded):
            assert event.cell in opened or event.cell == (0, 0)
    paths = [e.cells for e in events if isinstance(e, PathPlanned)]
    if paths:
        assert paths[-1][0] == (0, 0) and paths[-1][1] == move
    chosen = [e.cell for e in events if isinstance(e, FrontierChosen)]
    assert chosen


def test_limited_astar_drains_open_once_full_and_heads_for_the_best_outer_node():
    grid = Grid.empty(30, 30)
    planner = create_planner("limited-astar", n=10)
    planner.reset(grid, (0, 0), (29, 29))
    search = planner.search((0, 0), (29, 29), record=True)
    search.run()
    events = search.take_events()
    full = next(i for i, e in enumerate(events) if isinstance(e, OpenFull))
    opened = {e.cell for e in events if isinstance(e, NodeOpened)}
    expanded = {e.cell for e in events if isinstance(e, NodeExpanded)}
    outer = [e for e in events[full:] if isinstance(e, OuterAdded) and e.cell not in expanded]
    assert expanded == opened  # OPEN was drained: every node that entered it was expanded
    assert len(expanded) > 10 and outer
    chosen = next(e for e in events if isinstance(e, FrontierChosen))
    assert chosen.f == pytest.approx(min(e.f for e in outer))


def test_limited_astar_follows_its_path_before_replanning():
    grid = Grid.empty(40, 3)
    planner = create_planner("limited-astar", n=5)
    planner.reset(grid, (0, 1), (39, 1))
    first = planner.search((0, 1), (39, 1))
    first.run()
    assert first.expansions > 0
    following = planner.search(first.move, (39, 1))
    following.run()
    assert following.expansions == 0


def test_learning_planners_raise_h_in_a_dead_end():
    # A U-shaped trap opening away from the target: RTAA* must learn h values above Euclidean.
    blocked = np.zeros((12, 12), dtype=bool)
    blocked[8, 2:10] = True
    blocked[3:9, 9] = True
    blocked[3:9, 2] = True
    grid = Grid(blocked)
    for name in ("rtaa", "lrta"):
        planner = create_planner(name, n=15)
        episode = Episode(World(grid, (5, 5), (11, 5)), planner, Stationary(), max_moves=200)
        episode.run()
        assert episode.ending.caught
        learned = planner.learned_heuristic()
        assert any(h > np.hypot(c[0] - 11, c[1] - 5) + 1 for c, h in learned.items())


def test_parameters_are_checked():
    from planners.registry import PlannerError

    with pytest.raises(PlannerError, match="must be int"):
        create_planner("limited-astar", n="many")
    with pytest.raises(PlannerError, match="no parameter 'm'"):
        create_planner("limited-astar", m=3)
    with pytest.raises(PlannerError, match="n must be positive"):
        create_planner("rtaa", n=0)
