"""Shared fixtures: where the course maps live, and headless SDL for every test."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from game.engine import playback
from planners.maps.files import read_map
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

#: ../shared beside the repository: read-only reference data, never part of a clone.
SHARED = Path(__file__).resolve().parents[1].parent / "shared"
COURSE_MAPS = SHARED / "maps" / "ece276b"
MOVINGAI_MAPS = SHARED / "maps" / "movingai"


def _require(path: Path) -> Path:
    if path.is_dir():
        return path
    message = f"{path} is absent: the course and Moving AI maps live in ../shared beside the repo"
    if os.environ.get("CI") == "true":
        pytest.fail(message + " (required under CI=true)")
    pytest.skip(message)


@pytest.fixture(scope="session", autouse=True)
def compiled_kernels() -> None:
    """Load numba's kernels once, as a benchmark's warm-up does, so that they run on small maps
    too: the interceptor's searches are cut by the clock, and the tests that play it assume
    compiled speed; and a first load or compile in a timed move (over 10 s on a loaded machine)
    would end a lesson played under the front ends' time limit as "too slow", no planner's
    fault. (test_kernel_paths.py checks that the Python loops small maps run in a fresh process
    give the same results; test_architecture.py that they load no numba.)"""
    from planners.kernel_warm_up import warm_up

    warm_up()


@pytest.fixture(scope="session")
def course_maps() -> Path:
    return _require(COURSE_MAPS)


@pytest.fixture(scope="session")
def movingai_maps() -> Path:
    return _require(MOVINGAI_MAPS)


@pytest.fixture(scope="session")
def course_grid(course_maps: Path):
    """Load a course map by name (cached for the session)."""
    cache: dict[str, Grid] = {}

    def load(name: str) -> Grid:
        if name not in cache:
            cache[name] = Grid(read_map(course_maps / f"{name}.txt.gz"))
        return cache[name]

    return load


#: How long the front ends let a key wait for a quick search (tests of the background use it).
FRONT_END_SETTLE = playback.SETTLE_SECONDS


def long_search(monkeypatch: pytest.MonkeyPatch) -> Scenario:
    """A first move whose search takes seconds (Dijkstra across an empty 1500 x 1500 map),
    with the front ends' real wait for a quick search: for tests of a search in the background."""
    monkeypatch.setattr(playback, "SETTLE_SECONDS", FRONT_END_SETTLE)
    grid = Grid(np.zeros((1500, 1500), dtype=bool))
    return Scenario(world=World(grid, (0, 0), (1499, 1499)), planner="dijkstra")


@pytest.fixture(autouse=True)
def patient_keys(monkeypatch):
    """A key that plays a move (N) or shows an event waits for the search in every test: on a
    loaded machine a small search can outlast the front ends' fraction of a second, and a test
    looks at the state after its key presses. Tests of a long search in the background put
    ``FRONT_END_SETTLE`` back."""
    monkeypatch.setattr(playback, "SETTLE_SECONDS", 600.0)
    monkeypatch.setattr(playback, "EVENT_WAIT_SECONDS", 600.0)


