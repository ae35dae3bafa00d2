"""The paper's map de-sizing: the small map's rules and the planner that walks it."""

import numpy as np
import pytest

from game.engine.episode import Episode
from game.engine.stepper import Stepper
from planners.maps.coarse import coarse_blocked
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import PlannerError, create_planner
from planners.targets import Minimax, Stationary


def test_the_three_rules_for_a_blocked_block():
    blocked = np.zeros((4, 6), dtype=bool)  # blocks of 2 x 2: two columns, three rows
    blocked[0, 0] = True  # block (0, 0): one cell of four
    blocked[2:4, 2] = True  # block (1, 1): a wall across, its other row still crosses
    blocked[2:4, 4] = True
    blocked[2, 5] = True  # block (1, 2): three cells of four; the free one is in a corner
    assert coarse_blocked(blocked, 2, "any").tolist() == [
        [True, False, False], [False, True, True]]
    assert coarse_blocked(blocked, 2, "majority").tolist() == [
        [False, False, False], [False, False, True]]
    assert coarse_blocked(blocked, 2, "passable").tolist() == [
        [False, False, False], [False, False, False]]


def test_a_walled_off_block_is_not_passable_and_edge_blocks_count_their_inside_cells():
    blocked = np.zeros((5, 3), dtype=bool)
    blocked[:3, :] = True  # block (0, 0) of 3 x 3: one free cell, on its side x = 0 only
    blocked[0, 1] = False
    blocked[4, 0:2] = True  # block (1, 0) is 2 x 3 inside the map: two of its six blocked
    assert coarse_blocked(blocked, 3, "passable").tolist() == [[True], [False]]
    assert coarse_blocked(blocked, 3, "majority").tolist() == [[True], [False]]


@pytest.mark.parametrize("rule", ["any", "majority", "passable"])
@pytest.mark.parametrize("inner", ["astar", "limited-astar", "rtaa", "lrta"])
def test_the_desized_planner_catches_on_the_real_cells(rule, inner):
    blocked = np.zeros((40, 30), dtype=bool)
    blocked[10:30, 15] = True  # a wall to go around
    blocked[20, 3:15] = True
    world = World(Grid(blocked), (2, 2), (35, 25))
    planner = create_planner("desized", m=4, inner=inner, blocked=rule)
    episode = Episode(world, planner, Stationary(), max_moves=300)
    assert episode.run().caught
    assert all(world.grid.is_free(r.robot_after) for r in episode.rounds)


def test_the_overlay_shows_the_small_map_and_its_path():
    world = World(Grid.empty(60, 40), (1, 1), (55, 35))
    stepper = Stepper(Episode(world, create_planner("desized", m=5), Minimax()))
    stepper.step_move()
    overlay = stepper.overlay
    assert overlay.coarse_block == 5 and overlay.coarse_blocked.shape == (12, 8)
    assert overlay.coarse_path[0] == (0, 0) and len(overlay.coarse_path) > 2
    assert overlay.path and overlay.path[0] == (1, 1)


def test_its_parameters_are_checked():
    with pytest.raises(PlannerError, match="blocked must be one of"):
        create_planner("desized", blocked="some")
    with pytest.raises(PlannerError, match="must be a built-in one"):
        create_planner("desized", inner="nope")
    with pytest.raises(PlannerError, match="must be a built-in one"):
        create_planner("desized", inner="plugin.py:Planner")  # plug-ins run guarded, not inside
    with pytest.raises(PlannerError, match="cannot be desized"):
        create_planner("desized", inner="desized")
    assert create_planner("desized", m="4").parameters() == {
        "m": 4, "inner": "astar", "blocked": "passable"}


def test_both_front_ends_get_the_small_map_and_its_path_as_layer_codes():
    from game.engine.layers import Layer, layer_codes

    blocked = np.zeros((20, 12), dtype=bool)
    blocked[9, 0:9] = True  # blocks (2, 0), (2, 1) of 4 x 4 are blocked on the small map
    world = World(Grid(blocked), (1, 1), (18, 2))
    stepper = Stepper(Episode(world, create_planner("desized", m=4, blocked="any"), Stationary()))
    stepper.step_move()
    episode = stepper.episode
    codes = layer_codes(world.grid, episode.robot, episode.target, stepper.overlay)
    assert codes[8, 1] == Layer.COARSE_BLOCKED and codes[9, 1] == Layer.OBSTACLE
    assert (codes == Layer.COARSE_PATH).any()


@pytest.mark.parametrize("rule", ["any", "majority", "passable"])
@pytest.mark.parametrize("policy", [Stationary, Minimax])
def test_the_desized_robot_never_stands_still_where_the_small_map_misleads(rule, policy):
    """A one-cell wall along a block's edge: `passable` calls its blocks free, so the small
    path runs through a wall the local search cannot cross; the robot used to stand still
    there for good. It walks round on the whole map instead and catches."""
    blocked = np.zeros((100, 120), dtype=bool)
    blocked[50, :110] = True
    world = World(Grid(blocked), (30, 20), (70, 20))
    episode = Episode(world, create_planner("desized", blocked=rule), policy(), max_moves=600,
                      rewindable=False)
    assert episode.run().caught
    assert all(r.robot_after != r.robot_before for r in episode.rounds)
