"""The compiled loops of planners.oracle_kernel, for large maps (see planners.kernel_choice):
the joint-state search's level expansion, hash table and replies.

Kept apart so that registering the planners, or searching on a small map, does not load numba
(over a second in a fresh process); the first large search loads them from numba's disk cache.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from planners.oracle_layout import (
    CHILD_ORDER,
    EMPTY,
    GOLDEN,
    KERNEL_ORDER,
    LEVEL_CAUGHT,
    LEVEL_DONE,
    LEVEL_FULL,
    MAX_SUCCESSORS,
    REACH,
    STATIONARY,
)


@njit(cache=True, inline="always")
def _direction(gap_x: int, gap_y: int) -> int:
    """The row of CHILD_ORDER for a gap: scaled into the square when it is larger."""
    far = max(abs(gap_x), abs(gap_y))
    if far > REACH:
        gap_x = int(round(REACH * gap_x / far))
        gap_y = int(round(REACH * gap_y / far))
    return (gap_x + REACH) * (2 * REACH + 1) + gap_y + REACH


@njit(cache=True, inline="always")
def _slot(key: int, shift: np.uint64) -> int:
    # Keys that differ only in their last 3 bits (a robot's neighbours in y, same target cell)
    # share a 64-byte line of the table: one state's successors touch few cache lines.
    line = np.int64((np.uint64(key >> 3) * GOLDEN) >> shift)
    return (line << 3) | (key & 7)


@njit(cache=True)
def insert(table: np.ndarray, shift: np.uint64, key: int) -> bool:
    """Add ``key``; True when it was not in the table yet."""
    mask = np.int64(table.size - 1)
    slot = _slot(key, shift)
    while True:
        found = table[slot]
        if found == EMPTY:
            table[slot] = key
            return True
        if found == key:
            return False
        slot = (slot + np.int64(1)) & mask


@njit(cache=True)
def rehash(old: np.ndarray, table: np.ndarray, shift: np.uint64) -> None:
    """Move every key of ``old`` into the empty ``table`` of twice its size.

    A key's line in the larger table is its old line's index with one more hash bit, so walking
    ``old`` in order writes ``table`` almost in order: a stream, not random accesses.
    """
    for key in old:
        if key != EMPTY:
            insert(table, shift, key)


@njit(cache=True, inline="always")
def free_around(free: np.ndarray, stride: int, cell: int) -> int:
    """Bit 3 * (dx + 1) + (dy + 1) set when cell + (dx, dy) is free (bit 4: the cell itself)."""
    bits = 0
    for k in range(9):
        if free[cell + (k // 3 - 1) * stride + k % 3 - 1]:
            bits |= 1 << k
    return bits


@njit(cache=True, inline="always")
def legal_steps(free_bits: int, corner_cutting: bool) -> int:
    """The robot's legal moves (Grid.can_step, staying included) as bits like free_around's."""
    if corner_cutting:
        return free_bits
    steps = free_bits
    for k in (0, 2, 6, 8):  # diagonals pass between cells (dx, 0) and (0, dy)
        dx, dy = k // 3 - 1, k % 3 - 1
        if not (free_bits >> (3 * (dx + 1) + 1)) & 1 or not (free_bits >> (3 + dy + 1)) & 1:
            steps &= ~(1 << k)
    return steps


@njit(cache=True, inline="always")
def minimax_reply(free: np.ndarray, stride: int, robot: int, target: int, robot_bits: int) -> int:
    """The course target's next cell (planners.targets.minimax_step) on flat indices;
    ``robot_bits`` is free_around(robot): the cells the robot reaches, obstacles ignored."""
    rx, ry = robot // stride, robot % stride
    tx, ty = target // stride, target % stride
    best, best_score = target, -1
    for c in range(4):  # the protocol's tie order: x-1, y-1, y+1, x+1
        cx = tx - 1 if c == 0 else (tx + 1 if c == 3 else tx)
        cy = ty - 1 if c == 1 else (ty + 1 if c == 2 else ty)
        candidate = cx * stride + cy
        if not free[candidate]:
            continue
        score = (cx - rx) ** 2 + (cy - ry) ** 2
        for k in range(9):
            if (robot_bits >> k) & 1:
                d = (cx - rx - k // 3 + 1) ** 2 + (cy - ry - k % 3 + 1) ** 2
                if d < score:
                    score = d
        if score > best_score:
            best, best_score = candidate, score
    return best


@njit(cache=True, inline="always")
def reply(free: np.ndarray, stride: int, model: int, robot: int, target: int,
          robot_bits: int) -> int:
    """The modelled target's next cell: MINIMAX (minimax_reply) or STATIONARY (stays)."""
    if model == STATIONARY:
        return target
    return minimax_reply(free, stride, robot, target, robot_bits)


@njit(cache=True)
def expand_level(free: np.ndarray, stride: int, corner_cutting: bool, model: int,
                 robots: np.ndarray, targets: np.ndarray, start: int, stop: int, count: int,
                 room: int, table: np.ndarray, shift: np.uint64, ordered: bool,
                 reach: int) -> tuple[int, int, int, int]:
    """The compiled ``planners.oracle_kernel.expand_level`` (its docstring says what it does)."""
    cells = free.size
    for i in range(start, stop):
        if count + MAX_SUCCESSORS > room:
            return LEVEL_FULL, i, count, -1
        robot = np.int64(robots[i])
        around = free_around(free, stride, robot)
        steps = legal_steps(around, corner_cutting)
        answer = reply(free, stride, model, robot, np.int64(targets[i]), around)
        rx, ry = robot // stride, robot % stride
        gap_x, gap_y = answer // stride - rx, answer % stride - ry
        if abs(gap_x) <= 2 and abs(gap_y) <= 2:
            for k in range(9):
                near = abs(gap_x - k // 3 + 1) <= 1 and abs(gap_y - k % 3 + 1) <= 1
                if (steps >> k) & 1 and near:
                    return LEVEL_CAUGHT, i, count, robot + (k // 3 - 1) * stride + k % 3 - 1
        base = answer * cells + robot
        order = CHILD_ORDER[_direction(gap_x, gap_y) if ordered else KERNEL_ORDER]
        for j in range(9):
            k = order[j]
            if not (steps >> k) & 1:
                continue
            if max(abs(gap_x - k // 3 + 1), abs(gap_y - k % 3 + 1)) > reach:
                continue
            offset = (k // 3 - 1) * stride + k % 3 - 1
            if insert(table, shift, base + offset):
                robots[count] = robot + offset
                targets[count] = answer
                count += 1
    return LEVEL_DONE, stop, count, -1


@njit(cache=True)
def find_predecessor(free: np.ndarray, stride: int, corner_cutting: bool, model: int,
                     robots: np.ndarray, targets: np.ndarray, start: int, stop: int, robot: int,
                     target: int) -> int:
    """Index in states[start:stop] of a state with (robot, target) as a successor, or -1."""
    rx, ry = robot // stride, robot % stride
    for i in range(start, stop):
        source = np.int64(robots[i])
        dx, dy = rx - source // stride, ry - source % stride
        if abs(dx) > 1 or abs(dy) > 1:
            continue
        around = free_around(free, stride, source)
        if not (legal_steps(around, corner_cutting) >> (3 * (dx + 1) + dy + 1)) & 1:
            continue
        if reply(free, stride, model, source, np.int64(targets[i]), around) == target:
            return i
    return -1


@njit(cache=True)
def reply_of(free: np.ndarray, stride: int, model: int, robot: int, target: int) -> int:
    """The modelled reply for one state, for callers outside the kernels."""
    return reply(free, stride, model, robot, target, free_around(free, stride, robot))
