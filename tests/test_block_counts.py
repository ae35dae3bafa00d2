"""Blocked counts per block (zoomed-out shading) agree with counting the cells directly."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from game.engine.pyramid import BlockCounts, shade_levels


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


def test_shades_go_from_free_to_wall_and_any_wall_gets_at_least_the_least() -> None:
    share = np.array([0.0, 1 / 64, 0.25, 0.5, 0.75, 1.0])
    assert shade_levels(share, 8).tolist() == [0, 1, 2, 4, 6, 7]  # ceil(share * 7)
    assert shade_levels(share, 8, least=3).tolist() == [0, 3, 3, 4, 6, 7]
