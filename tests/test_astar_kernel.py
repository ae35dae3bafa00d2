"""The compiled A* that headless runs use must decide exactly like the Python search."""

from hypothesis import given, settings
from hypothesis import strategies as st

from planners.astar_kernel import compiled_astar
from planners.bounded_astar import bounded_astar, euclidean_to, zero_heuristic
from tests.strategies import worlds


def python_search(world, weight):
    heuristic = zero_heuristic if weight == 0 else euclidean_to(world.grid, world.target)
    steps = bounded_astar(world.grid, world.robot, world.target, heuristic, None, weight=weight)
    expansions = 0
    while True:
        try:
            next(steps)
            expansions += 1
        except StopIteration as done:
            return done.value.path, expansions


@settings(max_examples=150, deadline=None)
@given(world=worlds(max_side=14, max_density=0.45), weight=st.sampled_from([0.0, 1.0, 2.5]))
def test_compiled_astar_equals_the_python_search(world, weight):
    assert compiled_astar(world.grid, world.robot, world.target, weight) == python_search(
        world, weight
    )
