"""Hypothesis strategies shared by the property tests: small random worlds."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from planners.maps.grid import Grid
from planners.maps.world import World


@st.composite
def worlds(draw, max_side: int = 9, max_density: float = 0.4) -> World:
    """A random map up to max_side per side with distinct free robot and target cells."""
    width = draw(st.integers(2, max_side))
    height = draw(st.integers(2, max_side))
    density = draw(st.floats(0.0, max_density))
    seed = draw(st.integers(0, 2**32 - 1))
    blocked = np.random.default_rng(seed).random((width, height)) < density
    free = [tuple(int(v) for v in c) for c in np.argwhere(~blocked)]
    if len(free) < 2:
        blocked[0, 0] = blocked[width - 1, height - 1] = False
        free = [(0, 0), (width - 1, height - 1)]
    robot, target = draw(st.lists(st.sampled_from(free), min_size=2, max_size=2, unique=True))
    corner_cutting = draw(st.booleans())
    return World(Grid(blocked, corner_cutting), robot, target)
