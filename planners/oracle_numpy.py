"""The joint-state search's loops (planners.oracle_kernel) in numpy, for small maps.

The same states in the same order as the compiled loops of planners.oracle_loops, a block of
states at a time: every state's reply, legal moves and children come from array operations, the
children are laid out in the order the compiled loop would insert them (state by state, each
one's moves in its order), and a child is new when it is the first of its key in the block and
not yet in the table. The block is then cut where the compiled loop would stop: at the first
state whose successors might not fit the room left, or at the first state that catches."""

from __future__ import annotations

import mmap

import numpy as np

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
    UNBOUNDED,
)

#: The robot's 9 moves in bit order (bit 3 * (dx + 1) + (dy + 1), as in free_around).
_DX = np.arange(9) // 3 - 1
_DY = np.arange(9) % 3 - 1
_DIAGONALS = (0, 2, 6, 8)
#: The target's candidates in the protocol's tie order: x-1, y-1, y+1, x+1.
_TARGET_DX = np.array([-1, 0, 0, 1])
_TARGET_DY = np.array([0, -1, 1, 0])
_TARGET_DX_COLUMN, _TARGET_DY_COLUMN = _TARGET_DX[:, None], _TARGET_DY[:, None]
_DX_COLUMN, _DY_COLUMN = _DX[:, None], _DY[:, None]
_FAR = np.iinfo(np.int64).max  # farther than any cell
#: States per block: bounds the temporary arrays (36 int64 per state at most).
_BLOCK = 1 << 15
#: The fewest states in a block: a block is no larger than the room left allows (each state
#: adds at least one child, mostly), so that a search advanced a few hundred states at a time
#: does not expand a whole level to keep a few of its states.
_LEAST_BLOCK = 64
#: Keys still probing the table when array rounds give way to a loop.
_FEW = 16
#: The largest visited bitset of a numpy search, in bytes: one bit per key (target * cells +
#: robot) on maps of up to about 11,500 padded cells (every small map of a square-ish shape),
#: so that a block's keys are tested and marked in one array operation each instead of
#: probing a hash table in rounds and then one by one (a third of an ordinary call's search).
DENSE_BYTES = 1 << 24


def dense_table(cells: int, keys: np.ndarray | None = None) -> np.ndarray | None:
    """A visited bitset for a map of ``cells`` padded cells holding ``keys`` (distinct; None:
    empty), None if it would be too large (the hash table then serves). Its memory is fresh
    zero pages, faulted in as they are touched: np.zeros may clear a reused heap block of this
    size, a millisecond or more, and ordinary calls start searches."""
    if cells * cells > 8 * DENSE_BYTES:
        return None
    table = np.frombuffer(mmap.mmap(-1, (cells * cells + 7) // 8), np.uint8)
    if keys is not None:
        _add(table, np.uint64(0), keys)
    return table


def is_dense(table: np.ndarray) -> bool:
    """Is ``table`` a bitset (only these loops read it), not the shared hash table?"""
    return table.dtype == np.uint8


def _slots(keys: np.ndarray, shift: np.uint64) -> np.ndarray:
    """The hash slots of ``keys`` (planners.oracle_loops._slot)."""
    line = ((keys >> 3).astype(np.uint64) * GOLDEN) >> shift
    return (line.astype(np.int64) << 3) | (keys & 7)


def _contains(table: np.ndarray, shift: np.uint64, keys: np.ndarray) -> np.ndarray:
    """For each key, is it in the table? (The few keys still probing after some rounds,
    in long runs of taken slots, finish one by one.)"""
    if is_dense(table):
        return ((table[keys >> 3] >> (keys & 7)) & 1).astype(bool)
    found = np.zeros(keys.size, bool)
    mask = table.size - 1
    which, slots = np.arange(keys.size), _slots(keys, shift)
    while which.size > _FEW:
        held = table[slots]
        hit = held == keys[which]
        found[which[hit]] = True
        going = ~hit & (held != EMPTY)
        which, slots = which[going], (slots[going] + 1) & mask
    for i, slot in zip(which.tolist(), slots.tolist(), strict=True):
        key = keys[i]
        while table[slot] != EMPTY and table[slot] != key:
            slot = (slot + 1) & mask
        found[i] = table[slot] == key
    return found


def _add(table: np.ndarray, shift: np.uint64, keys: np.ndarray) -> None:
    """Insert distinct keys none of which is in the table: each probes on from its slot until
    an empty one; of several keys writing one slot in a round one stays, the others probe on
    (the last few one by one)."""
    if is_dense(table):
        np.bitwise_or.at(table, keys >> 3, np.left_shift(1, keys & 7).astype(np.uint8))
        return
    mask = table.size - 1
    slots = _slots(keys, shift)
    while keys.size > _FEW:
        empty = table[slots] == EMPTY
        table[slots[empty]] = keys[empty]
        waiting = table[slots] != keys
        keys, slots = keys[waiting], (slots[waiting] + 1) & mask
    for key, slot in zip(keys.tolist(), slots.tolist(), strict=True):
        while table[slot] != EMPTY:
            slot = (slot + 1) & mask
        table[slot] = key


def insert(table: np.ndarray, shift: np.uint64, key: int) -> bool:
    """Add ``key``; True when it was not in the table yet."""
    keys = np.array([key], np.int64)
    if _contains(table, shift, keys)[0]:
        return False
    _add(table, shift, keys)
    return True


def rehash(old: np.ndarray, table: np.ndarray, shift: np.uint64) -> None:
    """Move every key of ``old`` into the empty ``table``."""
    _add(table, shift, old[old != EMPTY])


def _first_of_each(keys: np.ndarray) -> np.ndarray:
    """The index of each key's first appearance, in order. Each key is packed with its index
    into one integer and the packed values sorted (a vectorised sort: a third of argsort's
    time), so a run of one key starts with its first index. The packing fits: these loops run
    on maps of under 10,000 cells (at most 30,003 padded: keys below 2^30) and a block has at
    most 2^15 states of 9 children (indices below 2^19)."""
    size = keys.size
    if not size:
        return np.zeros(0, np.int64)
    shift = size.bit_length()
    packed = np.sort((keys << shift) | np.arange(size))
    runs = packed >> shift
    starts = np.empty(size, bool)
    starts[0] = True
    np.not_equal(runs[1:], runs[:-1], out=starts[1:])
    first = np.zeros(size, bool)
    first[packed[starts] & ((1 << shift) - 1)] = True
    return np.flatnonzero(first)


def _around(free: np.ndarray, stride: int, robots: np.ndarray) -> np.ndarray:
    """free_around as a (states, 9) boolean array."""
    return free[robots[:, None] + (_DX * stride + _DY)[None, :]] != 0


def _legal(around: np.ndarray, corner_cutting: bool) -> np.ndarray:
    """legal_steps as a (states, 9) boolean array."""
    steps = around.copy()
    if not corner_cutting:
        for k in _DIAGONALS:
            dx, dy = _DX[k], _DY[k]
            steps[:, k] &= around[:, 3 * (dx + 1) + 1] & around[:, 3 + dy + 1]
    return steps


def _replies(free: np.ndarray, stride: int, model: int, robots: np.ndarray,
             targets: np.ndarray, around: np.ndarray) -> np.ndarray:
    """The modelled target's next cells (minimax_reply, or staying). The candidates' arrays
    are (4, states) and the robot's square's (9, cases): numpy's loops run along the states,
    several times faster than along rows of 4 or 9."""
    if model == STATIONARY:
        return targets
    size = robots.size
    candidates = targets + (_TARGET_DX_COLUMN * stride + _TARGET_DY_COLUMN)  # (4, states)
    gap_x = (targets // stride - robots // stride) + _TARGET_DX_COLUMN
    gap_y = (targets % stride - robots % stride) + _TARGET_DY_COLUMN
    # A candidate's nearest cell of the robot's 3 x 3 square (x and y apart); where that one is
    # blocked, the nearest of the square's free cells and the robot's own.
    # np.clip costs several times these two ufuncs on the small arrays of ordinary calls.
    near_x = np.maximum(np.minimum(gap_x, 1), -1)
    near_y = np.maximum(np.minimum(gap_y, 1), -1)
    off_x, off_y = gap_x - near_x, gap_y - near_y
    score = off_x * off_x + off_y * off_y
    square = 3 * near_x + near_y + 4
    usable = around.ravel()[square + np.arange(0, 9 * size, 9)]
    usable |= square == 4
    unusable = np.flatnonzero(~usable)
    if unusable.size:
        left_x = gap_x.ravel()[unusable] - _DX_COLUMN  # (9, cases)
        left_y = gap_y.ravel()[unusable] - _DY_COLUMN
        squared = left_x * left_x + left_y * left_y
        reached = around[unusable % size].T
        reached[4] = True
        score.ravel()[unusable] = np.where(reached, squared, _FAR).min(axis=0)
    score[free[candidates] == 0] = -1
    best = np.argmax(score, axis=0) * size + np.arange(size)  # the first candidate on ties
    return np.where(score.ravel()[best] >= 0, candidates.ravel()[best], targets)


def _directions(gap_x: np.ndarray, gap_y: np.ndarray) -> np.ndarray:
    """The rows of CHILD_ORDER for gaps, scaled into the square when larger."""
    far = np.maximum(np.abs(gap_x), np.abs(gap_y))
    scale = far > REACH
    safe = np.maximum(far, 1)
    gap_x = np.where(scale, np.rint(REACH * gap_x / safe), gap_x).astype(np.int64)
    gap_y = np.where(scale, np.rint(REACH * gap_y / safe), gap_y).astype(np.int64)
    return (gap_x + REACH) * (2 * REACH + 1) + gap_y + REACH


def expand_level(free: np.ndarray, stride: int, corner_cutting: bool, model: int,
                 robots: np.ndarray, targets: np.ndarray, start: int, stop: int, count: int,
                 room: int, table: np.ndarray, shift: np.uint64, ordered: bool, reach: int,
                 parents: np.ndarray | None = None) -> tuple[int, int, int, int]:
    """planners.oracle_kernel.expand_level, a block of states at a time (and each new
    state's parent index into ``parents``, when given)."""
    cells = free.size
    index = start
    while index < stop:
        if count + MAX_SUCCESSORS > room:
            return LEVEL_FULL, index, count, -1
        size = min(stop - index, _BLOCK, max(room - count, _LEAST_BLOCK))
        robot = robots[index:index + size].astype(np.int64)
        around = _around(free, stride, robot)
        steps = _legal(around, corner_cutting)
        answer = _replies(free, stride, model, robot, targets[index:index + size].astype(np.int64),
                          around)
        gap_x, gap_y = answer // stride - robot // stride, answer % stride - robot % stride
        close = (np.abs(gap_x) <= 2) & (np.abs(gap_y) <= 2)
        catching = (steps & close[:, None] & (np.abs(gap_x[:, None] - _DX) <= 1)
                    & (np.abs(gap_y[:, None] - _DY) <= 1))
        caught = np.nonzero(catching.any(axis=1))[0]
        expanded = int(caught[0]) if caught.size else size
        order = CHILD_ORDER[_directions(gap_x[:expanded], gap_y[:expanded]) if ordered
                            else np.full(expanded, KERNEL_ORDER)]
        legal = steps[np.arange(expanded)[:, None], order]
        if reach < UNBOUNDED:
            legal &= np.maximum(np.abs(gap_x[:expanded, None] - _DX[order]),
                                np.abs(gap_y[:expanded, None] - _DY[order])) <= reach
        owner = np.nonzero(legal)[0]
        children = (robot[:expanded, None] + (_DX * stride + _DY)[order])[legal]
        replies = answer[owner]
        keys = replies * cells + children
        new = _first_of_each(keys)
        new = new[~_contains(table, shift, keys[new])]
        # State i is expanded only if the count before it leaves room for all its successors.
        added = np.bincount(owner[new], minlength=expanded)
        before = count + np.cumsum(added) - added
        full = np.nonzero(before + MAX_SUCCESSORS > room)[0]
        if full.size:
            expanded = int(full[0])
            new = new[owner[new] < expanded]
        _add(table, shift, keys[new])
        robots[count:count + new.size] = children[new]
        targets[count:count + new.size] = replies[new]
        if parents is not None:
            parents[count:count + new.size] = index + owner[new]
        count += new.size
        if full.size or (caught.size and count + MAX_SUCCESSORS > room):
            return LEVEL_FULL, index + expanded, count, -1
        if caught.size:
            k = int(np.argmax(catching[expanded]))
            return LEVEL_CAUGHT, index + expanded, count, int(robot[expanded] + _DX[k] * stride
                                                              + _DY[k])
        index += size
    return LEVEL_DONE, stop, count, -1


def find_predecessor(free: np.ndarray, stride: int, corner_cutting: bool, model: int,
                     robots: np.ndarray, targets: np.ndarray, start: int, stop: int, robot: int,
                     target: int) -> int:
    """Index in states[start:stop] of a state with (robot, target) as a successor, or -1."""
    sources = robots[start:stop].astype(np.int64)
    dx, dy = robot // stride - sources // stride, robot % stride - sources % stride
    near = np.nonzero((np.abs(dx) <= 1) & (np.abs(dy) <= 1))[0]
    if not near.size:
        return -1
    sources, dx, dy = sources[near], dx[near], dy[near]
    around = _around(free, stride, sources)
    rows = np.arange(near.size)
    legal = _legal(around, corner_cutting)[rows, 3 * (dx + 1) + dy + 1]
    replies = _replies(free, stride, model, sources,
                       targets[start:stop][near].astype(np.int64), around)
    match = np.nonzero(legal & (replies == target))[0]
    return int(start + near[match[0]]) if match.size else -1


def reply_of(free: np.ndarray, stride: int, model: int, robot: int, target: int) -> int:
    """The modelled reply for one state, for callers outside the kernels."""
    robots = np.array([robot], np.int64)
    return int(_replies(free, stride, model, robots, np.array([target], np.int64),
                        _around(free, stride, robots))[0])
