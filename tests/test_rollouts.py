"""The peers' simulated episodes (planners.rollouts): what the interceptor falls back on."""

from planners import rollouts
from planners.maps.grid import Grid
from planners.rollouts import Rollout, advance_all, best
from planners.targets import create_policy


def test_with_time_for_one_episode_the_quickest_peer_finishes(monkeypatch):
    """Only a finished episode bounds what following that peer costs: with time for one, the
    time goes to the peer whose moves are quicker to simulate (numpy's loops on a small map),
    not half to each."""
    clock = [0.0]
    monkeypatch.setattr(rollouts.time, "perf_counter", lambda: clock[0])

    def walker(cost):
        def step(robot, target):
            clock[0] += cost  # this many seconds a simulated move
            return (robot[0] + 1, robot[1])
        return step

    grid = Grid.empty(40, 3)
    slow, quick = (Rollout(grid, (0, 1), (25, 1), walker(cost), create_policy("stationary"), 100)
                   for cost in (2.0, 0.5))
    advance_all([slow, quick], deadline=15.0, steps=256)
    assert quick.done and quick.caught and len(quick.robots) - 1 == 24
    assert not slow.done
    assert len(slow.robots) - 1 == 1  # its first move; at 14 s a 2 s move would pass the 15 s
    assert best([slow, quick]) is quick
