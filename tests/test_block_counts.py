"""Blocked counts per block (zoomed-out shading) agree with counting the cells directly."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from game.engine.pyramid import BlockCounts


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 40), st.integers(1, 40), st.sampled_from([1, 2, 4, 8]), st.integers(0, 99))
def test_counts_and_fractions_match_the_cells(width, height, step, seed) -> None:
    blocked = np.random.default_rng(seed).random((width, height)) < 0.4
    counts = BlockCounts(blocked)
    share = counts.fraction(0, 0, width, height, step)
    for bx in range(share.shape[0]):
        for by in range(share.shape[1]):
            block = blocked[bx * step:(bx + 1) * step, by * step:(by + 1) * step]
            assert counts.level(step)[bx, by] == block.sum()
            assert share[bx, by] == block.mean()
