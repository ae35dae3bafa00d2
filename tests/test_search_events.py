"""A recorded search hands out every event exactly once, however it is stepped."""

from planners.maps.builtin import builtin_scenario
from planners.registry import create_planner


def _events(step_sizes):
    world = builtin_scenario().world
    planner = create_planner("limited-astar", n=50)
    planner.reset(world.grid, world.robot, world.target)
    search = planner.search(world.robot, world.target, record=True)
    events = []
    for size in step_sizes:
        events += search.step(size)
    return events


def test_stepping_one_expansion_at_a_time_loses_no_events():
    assert _events([1] * 200 + [None]) == _events([None])
