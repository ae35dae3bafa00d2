"""The paper's map de-sizing: each m x m block of a grid becomes one cell of a smaller grid.

How a block counts as blocked is the choice the paper leaves open; three rules:

* ``"any"``: blocked if any of its cells is (a free block is free through and through, so a
  path on the small map can always be walked on the big one);
* ``"majority"``: blocked if more than half of its cells are;
* ``"passable"``: free if one connected region of its free cells touches two of its sides, so
  that a path can enter the block on one side and leave it on another.

Blocks on the right and top edges may be smaller than m x m: only their cells inside the map
count.
"""

from __future__ import annotations

import numpy as np

from planners.kernel_choice import is_small
from planners.maps.grid import Cell

BLOCK_RULES = ("any", "majority", "passable")


def coarse_blocked(blocked: np.ndarray, m: int, rule: str, corner_cutting: bool = True
                   ) -> np.ndarray:
    """The small map, [x, y] indexed, of ceil(width / m) x ceil(height / m) blocks."""
    if m < 1:
        raise ValueError(f"the block size m must be at least 1, got {m}")
    if rule not in BLOCK_RULES:
        raise ValueError(f"blocked must be one of {', '.join(BLOCK_RULES)}; got {rule!r}")
    blocked = np.ascontiguousarray(blocked, dtype=np.bool_)
    if rule == "passable":
        return ~_passable_blocks(blocked, m, corner_cutting)
    width, height = blocked.shape
    starts_x, starts_y = np.arange(0, width, m), np.arange(0, height, m)
    per_column = np.add.reduceat(blocked.view(np.uint8), starts_x, axis=0, dtype=np.int64)
    per_block = np.add.reduceat(per_column, starts_y, axis=1)
    if rule == "any":
        return per_block > 0
    sizes_x = np.diff(np.append(starts_x, width))
    sizes_y = np.diff(np.append(starts_y, height))
    return 2 * per_block > np.outer(sizes_x, sizes_y)


def block_of(cell: Cell, m: int) -> Cell:
    """The small map's cell that holds ``cell`` of the big one."""
    return (cell[0] // m, cell[1] // m)


def _passable_python(blocked: np.ndarray, m: int, corner_cutting: bool) -> np.ndarray:
    """For each block: does one 8-connected region of its free cells touch two of its sides?
    (Compiled with numba below; a depth-first fill per block.)"""
    width, height = blocked.shape
    wide, high = (width + m - 1) // m, (height + m - 1) // m
    passable = np.zeros((wide, high), dtype=np.bool_)
    seen = np.zeros((m, m), dtype=np.bool_)
    stack_x = np.empty(m * m, dtype=np.int64)
    stack_y = np.empty(m * m, dtype=np.int64)
    for bx in range(wide):
        for by in range(high):
            x0, y0 = bx * m, by * m
            x1, y1 = min(x0 + m, width), min(y0 + m, height)
            seen[:, :] = False
            found = False
            for sx in range(x0, x1):
                for sy in range(y0, y1):
                    if found or blocked[sx, sy] or seen[sx - x0, sy - y0]:
                        continue
                    seen[sx - x0, sy - y0] = True
                    stack_x[0], stack_y[0] = sx, sy
                    top, sides = 1, 0
                    while top > 0:
                        top -= 1
                        x, y = stack_x[top], stack_y[top]
                        sides |= ((x == x0) * 1) | ((x == x1 - 1) * 2)
                        sides |= ((y == y0) * 4) | ((y == y1 - 1) * 8)
                        for dx in range(-1, 2):
                            for dy in range(-1, 2):
                                nx, ny = x + dx, y + dy
                                if nx < x0 or nx >= x1 or ny < y0 or ny >= y1:
                                    continue
                                if blocked[nx, ny] or seen[nx - x0, ny - y0]:
                                    continue
                                if (dx != 0 and dy != 0 and not corner_cutting
                                        and (blocked[x + dx, y] or blocked[x, y + dy])):
                                    continue
                                seen[nx - x0, ny - y0] = True
                                stack_x[top], stack_y[top] = nx, ny
                                top += 1
                    found = ((sides & 1) + (sides >> 1 & 1) + (sides >> 2 & 1)
                             + (sides >> 3 & 1)) >= 2
            passable[bx, by] = found
    return passable


def _compiled():
    from numba import njit

    return njit(cache=True)(_passable_python)


_PASSABLE = None


def _passable_blocks(blocked: np.ndarray, m: int, corner_cutting: bool) -> np.ndarray:
    """Compiled on a large map, or once loaded; else with numpy (planners.kernel_choice), where
    loading numba would cost more than the work."""
    global _PASSABLE
    if _PASSABLE is None and is_small(*blocked.shape):
        return _passable_numpy(blocked, m, corner_cutting)
    if _PASSABLE is None:
        _PASSABLE = _compiled()
    return _PASSABLE(blocked, m, corner_cutting)


def _passable_numpy(blocked: np.ndarray, m: int, corner_cutting: bool) -> np.ndarray:
    """_passable_python's answer by labelling: each free cell takes the least cell number among
    its neighbours in the same block until nothing changes, so a region's cells share one label.
    Without corner cutting a diagonal step needs both orthogonal cells free, and they are in the
    block too, so the regions are the 4-connected ones."""
    width, height = blocked.shape
    free = ~blocked
    none = width * height
    label = np.where(free, np.arange(none).reshape(width, height), none)
    block_x, block_y = np.arange(width) // m, np.arange(height) // m
    steps = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)
             if (dx or dy) and (corner_cutting or not (dx and dy))]
    links = []
    for dx, dy in steps:
        to = (slice(max(dx, 0), width + min(dx, 0)), slice(max(dy, 0), height + min(dy, 0)))
        at = (slice(max(-dx, 0), width + min(-dx, 0)), slice(max(-dy, 0), height + min(-dy, 0)))
        same = ((block_x[to[0]] == block_x[at[0]])[:, None]
                & (block_y[to[1]] == block_y[at[1]])[None, :])
        links.append((to, at, same & free[to] & free[at]))
    while True:
        before = label.copy()
        for to, at, linked in links:
            np.minimum(label[at], np.where(linked, label[to], none), out=label[at])
        if (label == before).all():
            break
    x, y = np.arange(width), np.arange(height)
    last_x = np.minimum(block_x * m + m, width) - 1
    last_y = np.minimum(block_y * m + m, height) - 1
    sides = (((x == block_x * m) * 1) | ((x == last_x) * 2))[:, None] | (
        ((y == block_y * m) * 4) | ((y == last_y) * 8))[None, :]
    touched = np.zeros(none + 1, np.int64)
    np.bitwise_or.at(touched, label[free], sides[free])
    count = sum((touched >> bit) & 1 for bit in range(4))
    crossing = free & (count[label] >= 2)
    wide, high = (width + m - 1) // m, (height + m - 1) // m
    passable = np.zeros((wide, high), dtype=np.bool_)
    np.logical_or.at(passable, (np.repeat(block_x, height), np.tile(block_y, width)),
                     crossing.ravel())
    return passable
