"""The joint-state search's shared layout (planners.oracle_kernel): status codes, target models,
the hash table's constants and the orders in which a state's children are visited, used alike
by the compiled loops (planners.oracle_loops) and the numpy ones (planners.oracle_numpy)."""

from __future__ import annotations

import numpy as np

EMPTY = -1
#: expand_level's status codes.
LEVEL_DONE, LEVEL_CAUGHT, LEVEL_FULL = 0, 1, 2
#: One state has at most 9 successors (8 moves and staying).
MAX_SUCCESSORS = 9
#: The target models the kernels can predict: the course's minimax rule, a target that stays.
MINIMAX, STATIONARY = 0, 1
#: expand_level's ``reach`` when no successor is too far from its target to be kept.
UNBOUNDED = 1 << 62

GOLDEN = np.uint64(0x9E3779B97F4A7C15)

#: Gaps from robot to target are sorted into directions on a 7 x 7 square around the robot.
REACH = 3


def _child_order() -> np.ndarray:
    """For each direction, the robot's 9 moves (bit numbers as in free_around) nearest first;
    CHILD_ORDER adds a last row in bit order."""
    table = np.empty(((2 * REACH + 1) ** 2, 9), np.int64)
    for cx in range(-REACH, REACH + 1):
        for cy in range(-REACH, REACH + 1):
            row = (cx + REACH) * (2 * REACH + 1) + cy + REACH
            table[row] = sorted(range(9), key=lambda k: (k // 3 - 1 - cx) ** 2
                                + (k % 3 - 1 - cy) ** 2)
    return table


CHILD_ORDER = np.vstack([_child_order(), np.arange(9, dtype=np.int64)])
KERNEL_ORDER = CHILD_ORDER.shape[0] - 1  # the last row: bit order
