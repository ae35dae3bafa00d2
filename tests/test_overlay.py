"""What the search overlay folds from a search's events."""

from game.engine.episode import Episode
from game.engine.stepper import Stepper
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import create_planner
from planners.targets import Stationary


def test_the_overlay_shows_when_open_became_full():
    world = World(Grid.empty(30, 30), (0, 0), (29, 29))
    stepper = Stepper(Episode(world, create_planner("limited-astar", n=10), Stationary()))
    stepper.step_events(3)
    assert stepper.overlay.full_after is None
    stepper.step_move()
    assert stepper.overlay.full_after is not None and stepper.overlay.full_after > 0
    assert stepper.overlay.outer


def test_a_search_without_a_cap_never_fills_open():
    world = World(Grid.empty(12, 12), (0, 0), (11, 11))
    stepper = Stepper(Episode(world, create_planner("rtaa", n=10), Stationary()))
    stepper.step_move()
    assert stepper.overlay.full_after is None
