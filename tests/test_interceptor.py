"""chase and the interceptor: legal, exact where the oracle says, and graceful when the target
does not move as the interceptor's model predicts."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings

from game.engine.episode import Episode
from game.engine.overlay import SearchOverlay
from intercept.suites import random_scenes
from planners.events import InterceptionPlanned, NodeExpanded, TargetPredicted
from planners.maps.grid import Grid, is_caught
from planners.maps.world import World
from planners.oracle import solve
from planners.registry import create_planner
from planners.target_field import TargetField
from planners.targets import Flee, Minimax, RandomWalk, Stationary, TargetPolicy
from tests.strategies import worlds

#: Small budgets, so that the first call cannot solve a 24 x 24 map and the spread search, the
#: predicted chase and the re-rooting all run.
TIGHT = {"call_states": 400, "budget": 200, "lookahead": 4}


def play(world: World, planner: str, policy: TargetPolicy, max_moves: int = 2000,
         seed: int = 0, **params: int) -> Episode:
    episode = Episode(world, create_planner(planner, **params), policy, max_moves=max_moves,
                      seed=seed, rewindable=False)
    episode.run()
    return episode


def test_chase_steps_down_breadth_first_distances_and_breaks_ties_by_straight_line():
    blocked = np.zeros((7, 5), dtype=bool)
    blocked[3, 0:4] = True  # a wall with a gap at the top (y = 4)
    world = World(Grid(blocked), (1, 1), (5, 1))
    move = create_planner("chase")
    move.reset(world.grid, world.robot, world.target)
    # Straight towards the target is blocked: the fewest moves go up towards the gap.
    assert move.next_move((1, 1), (5, 1)) == (2, 2)
    open_grid = Grid.empty(8, 8)
    chase = create_planner("chase")
    chase.reset(open_grid, (0, 0), (6, 3))
    # (1, 0), (1, 1) are both 5 moves from (6, 3); (1, 1) is nearer in straight line.
    assert chase.next_move((0, 0), (6, 3)) == (1, 1)


@pytest.mark.parametrize("planner", ["chase", "interceptor"])
@pytest.mark.parametrize("policy", [Minimax, RandomWalk, Flee, Stationary])
@settings(max_examples=15, deadline=None)
@given(world=worlds(max_side=10))
def test_moves_are_legal_against_every_target(planner, policy, world):
    params = TIGHT if planner == "interceptor" else {}
    episode = play(world, planner, policy(), max_moves=60, seed=3, **params)
    assert "illegal" not in episode.ending.reason and "raised" not in episode.ending.reason
    for played in episode.rounds:
        assert world.grid.is_legal_robot_move(played.robot_before, played.robot_after)


@pytest.mark.parametrize(("scene", "robot", "target", "optimum"), [
    ("map0", (0, 2), (5, 3), 4),
    ("map2", (0, 2), (7, 9), 12),
    ("map4", (0, 0), (5, 6), 8),
    ("map5", (0, 0), (29, 59), 74),
    ("map6", (0, 0), (29, 36), 39),
])
@pytest.mark.parametrize("params", [{}, TIGHT], ids=["default", "tight"])
def test_interceptor_is_optimal_on_the_small_course_scenes(course_grid, scene, robot, target,
                                                            optimum, params):
    """At its defaults the optimum; with budgets too small to finish the first search
    (tight), within the issue's tolerance of it."""
    episode = play(World(course_grid(scene), robot, target), "interceptor", Minimax(), **params)
    assert episode.ending.caught
    assert episode.moves == optimum if not params else _within(episode.moves, optimum)


def _within(moves: int, best: int) -> bool:
    """The issue's tolerance: 2 % or 2 moves, whichever is larger."""
    return moves <= max(best + 2, best * 1.02)


def test_interceptor_matches_the_oracle_on_random_maps():
    scenes = random_scenes(24, 24, 0.25, 30, seed=7) + random_scenes(16, 16, 0.1, 30, seed=8)
    equal, results = 0, []
    for scene in scenes:
        world = scene.world()
        optimum = solve(world.grid, world.robot, world.target).optimal_moves
        episode = play(world, "interceptor", Minimax())
        if optimum is None:
            assert not episode.ending.caught
            continue
        results.append((scene.name, episode.moves, optimum))
        equal += episode.moves == optimum
    assert equal >= 0.9 * len(results), results
    assert all(_within(moves, optimum) for _, moves, optimum in results), results


@pytest.mark.parametrize("policy", [RandomWalk, Flee])
@pytest.mark.parametrize("params", [{}, TIGHT], ids=["default", "tight"])
def test_a_wrong_model_costs_no_more_than_chasing(policy, params):
    """Against targets that are not minimax, it catches whenever chase does, in no more moves
    than chase plus 2 % over the suite. (Per episode the first moves, made while the model is
    still trusted, change the luck of a random chase either way.)"""
    chase_moves = interceptor_moves = 0
    for scene in random_scenes(20, 20, 0.2, 20, seed=11):
        world = scene.world()
        for seed in (0, 1):
            chase = play(world, "chase", policy(), max_moves=400, seed=seed)
            interceptor = play(world, "interceptor", policy(), max_moves=400, seed=seed, **params)
            if chase.ending.caught:
                assert interceptor.ending.caught, (scene.name, seed)
                chase_moves += chase.moves
                interceptor_moves += interceptor.moves
    assert interceptor_moves <= chase_moves * 1.02


def test_the_interceptor_re_roots_when_the_target_surprises_it():
    world = World(Grid.empty(30, 30), (0, 0), (20, 20))
    planner = create_planner("interceptor", **TIGHT)
    episode = Episode(world, planner, Stationary(), rewindable=False)
    episode.run()
    assert episode.ending.caught and planner.surprises > 0
    assert episode.moves == play(world, "chase", Stationary()).moves


def test_a_stationary_model_plans_a_shortest_path():
    world = World(Grid.empty(30, 30), (0, 0), (20, 25))
    episode = play(world, "interceptor", Stationary(), model="stationary")
    assert episode.ending.caught and episode.moves == 24  # Chebyshev distance minus one


def test_the_interceptor_shows_its_search_prediction_and_planned_catch():
    world = World(Grid.empty(12, 12), (0, 0), (8, 9))
    planner = create_planner("interceptor")
    planner.reset(world.grid, world.robot, world.target)
    search = planner.search(world.robot, world.target, record=True)
    move = search.run()
    events = search.take_events()
    predicted = [e for e in events if isinstance(e, TargetPredicted)]
    planned = [e for e in events if isinstance(e, InterceptionPlanned)]
    assert predicted and predicted[-1].cells[0] == world.target
    assert planned and is_caught(planned[-1].cell, predicted[-1].cells[-1])
    assert any(isinstance(e, NodeExpanded) for e in events)
    overlay = SearchOverlay()
    for event in events:
        overlay.apply(event)
    assert overlay.predicted == predicted[-1].cells
    assert overlay.interception == planned[-1].cell
    assert overlay.interception_moves == planned[-1].moves == len(predicted[-1].cells) - 1
    assert move != world.robot


def test_the_interceptor_replays_the_same_moves_after_a_rewind():
    world = World(Grid.empty(20, 20), (0, 0), (15, 12))
    episode = Episode(world, create_planner("interceptor", **TIGHT), RandomWalk(), seed=5)
    episode.run()
    first = episode.trail("robot")
    episode.rewind(3)
    episode.run()
    assert episode.trail("robot") == first


def test_the_interceptor_starts_on_a_wall_as_the_course_allows():
    blocked = np.zeros((10, 10), dtype=bool)
    blocked[0, :] = blocked[:, 0] = True
    grid = Grid(blocked)
    planner = create_planner("interceptor")
    planner.reset(grid, (0, 0), (8, 8))
    move = planner.next_move((0, 0), (8, 8))
    assert grid.is_legal_robot_move((0, 0), move)


def test_parameters_are_read_back():
    planner = create_planner("interceptor", budget="500", model="flee")
    assert planner.parameters()["budget"] == 500 and planner.parameters()["model"] == "flee"
    with pytest.raises(Exception, match="model"):
        create_planner("interceptor", model="psychic")


def test_far_from_the_target_the_reused_field_steps_as_the_chase_does():
    [scene] = random_scenes(90, 90, 0.2, 1, seed=21)
    grid, target = scene.world().grid, scene.world().target
    field = TargetField(grid, near=4, rebuild_pops=500)
    chase = create_planner("chase")
    chase.reset(grid, scene.robot, target)
    robot = scene.robot
    for _ in range(60):
        if is_caught(robot, target):
            break
        assert field.prepare(robot, target, 1000) or field.prepare(robot, target, 10**9)
        move = field.step(robot, target)
        assert move == chase.next_move(robot, target)
        field.refresh(robot, target)
        robot = move


def test_a_field_rebuild_cut_by_its_deadline_goes_on_and_ends_the_same():
    """An ordinary call stops rebuilding its chase's field at a deadline (numpy's loops on a
    small map take over a millisecond for it); the rebuild goes on in the next calls and gives
    the field a rebuild in one go gives, so the chase steps are the same."""
    [scene] = random_scenes(90, 90, 0.2, 1, seed=21)
    grid, robot, target = scene.world().grid, scene.robot, scene.world().target
    fields = [TargetField(grid, near=4, rebuild_pops=10**6) for _ in range(2)]
    moved = (target[0] + 1, target[1]) if grid.is_free((target[0] + 1, target[1])) else (
        target[0], target[1] + 1)
    calls = []
    for field, deadline in zip(fields, (None, 0.0), strict=True):  # 0.0: long passed
        assert field.prepare(robot, target, 10**9)
        old, made = field.field(robot, target), 0
        while field.field(robot, moved) is old and made < 1000:
            field.refresh(robot, moved, deadline)
            made += 1
        calls.append(made)
        assert field.field(robot, moved).source == moved
    assert calls[0] == 1 and calls[1] > 1
    first, second = (f.field(robot, moved) for f in fields)
    assert np.array_equal(first.dist, second.dist)
    assert np.array_equal(first.queue[:first.tail], second.queue[:second.tail])
