"""Breadth-first distances over the robot's moves, for chase, flee and the interceptor.

Cells are flat indices of the grid's padded layout (``Grid.padded_free``: a blocked border, so no
bounds checks). ``dist`` holds one more than the robot moves from the source (0: not reached
yet, so a new array is all zeros: the system maps its pages only as they are touched, which
keeps a search over a small part of a 5000 x 5000 map cheap) and ``queue``
the cells in the order they were reached, so a search can stop early, resume later, and be
undone cheaply by resetting only the cells it reached. The robot's moves are symmetric (only
the destination is checked, the same two orthogonal cells for a diagonal either way), so the
distance from the target's cell to a robot cell is the robot's distance to the target's cell.

Large maps run the compiled loops of planners.distance_loops; small ones (planners.kernel_choice)
the numpy loop here, which pops the whole queue at once: the cells already queued are expanded
in queue order, each one's moves in order, and only a child's first appearance is kept, which
is the order a cell-by-cell search appends them in.
"""

from __future__ import annotations

import numpy as np

from planners.kernel_choice import compiled, padded_runs_compiled

_UNSEEN = np.iinfo(np.int32).max  # a scratch slot of a cell not seen yet
#: A queue of at most this many cells is popped one cell at a time in plain Python: numpy's
#: fixed cost per batch (tens of microseconds) is more than a few cells cost in a loop, and a
#: corridor or a maze has thousands of such thin frontiers (a 99 x 99 maze: 20 ms a search).
_THIN = 16


def bfs(free: np.ndarray, offsets: np.ndarray, side_a: np.ndarray, side_b: np.ndarray,
        corner_cutting: bool, dist: np.ndarray, queue: np.ndarray, head: int, tail: int,
        max_pops: int, wanted: np.ndarray, remaining: int) -> tuple[int, int, int]:
    """Continue the search: pop at most ``max_pops`` cells from queue[head:tail].

    ``offsets`` are the robot's 8 moves as flat offsets, ``side_a``/``side_b`` the two
    orthogonal cells a diagonal passes between (checked only without corner cutting).
    ``wanted`` marks cells (nonzero) whose distance the caller needs: with ``remaining`` > 0
    the search stops as soon as that many of them have been reached (remaining < 0: no such
    stop). Returns (head, tail, remaining); the search is complete when head == tail.
    """
    stride = int(offsets.max()) - 1  # the move (1, 1)
    compiled_loops = padded_runs_compiled("distance_loops", free.size, stride)
    loops = compiled("distance_loops").bfs if compiled_loops else _numpy_bfs
    return loops(free, offsets, side_a, side_b, corner_cutting, dist, queue, head, tail,
                 max_pops, wanted, remaining)


def forget(dist: np.ndarray, queue: np.ndarray, tail: int) -> None:
    """Mark the cells queue[:tail] unreached again."""
    dist[queue[:tail]] = 0


def _first_appearances(cells: np.ndarray, slot: np.ndarray) -> np.ndarray:
    """The positions in ``cells`` of each cell's first appearance, in order: one pass, not a
    sort (``slot``: a scratch array over the map's cells, all _UNSEEN, left so)."""
    order = np.arange(cells.size, dtype=np.int32)
    np.minimum.at(slot, cells, order)
    first = np.flatnonzero(slot[cells] == order)
    slot[cells] = _UNSEEN
    return first


def _numpy_bfs(free: np.ndarray, offsets: np.ndarray, side_a: np.ndarray, side_b: np.ndarray,
               corner_cutting: bool, dist: np.ndarray, queue: np.ndarray, head: int, tail: int,
               max_pops: int, wanted: np.ndarray, remaining: int) -> tuple[int, int, int]:
    """:func:`bfs` a queue's worth of cells at a time."""
    pops = 0
    track = remaining > 0
    diagonal = side_a != 0
    slot: np.ndarray | None = None  # made at the first batch: a thin search pops none
    moves = list(zip(offsets.tolist(), side_a.tolist(), side_b.tolist(), strict=True))
    while head < tail and pops < max_pops and remaining != 0:
        if tail - head <= _THIN:
            tail, remaining = _pop_one(free, moves, corner_cutting, dist, queue, head, tail,
                                       wanted, remaining if track else -1)
            head += 1
            pops += 1
            continue
        cells = queue[head:min(tail, head + max_pops - pops)].astype(np.int64)
        children = cells[:, None] + offsets[None, :]
        legal = (free[children] != 0) & (dist[children] == 0)
        if not corner_cutting:
            sides = cells[:, None]
            legal[:, diagonal] &= ((free[sides + side_a[diagonal]] != 0)
                                   & (free[sides + side_b[diagonal]] != 0))
        owner = np.nonzero(legal)[0]
        reached = children[legal]
        if slot is None:
            slot = np.full(free.size, _UNSEEN, np.int32)
        first = _first_appearances(reached, slot)
        reached, owner = reached[first], owner[first]
        popped = cells.size
        if track:
            hits = np.cumsum(np.bincount(owner[wanted[reached] != 0], minlength=popped))
            done = np.nonzero(hits == remaining)[0]
            if done.size:  # the cell whose children reach the last wanted one ends the search
                popped = int(done[0]) + 1
                keep = owner < popped
                reached, owner = reached[keep], owner[keep]
            remaining -= int(hits[popped - 1])
        dist[reached] = dist[cells[owner]] + 1
        queue[tail:tail + reached.size] = reached
        tail += reached.size
        head += popped
        pops += popped
    return head, tail, remaining


def _pop_one(free: np.ndarray, moves: list[tuple[int, int, int]], corner_cutting: bool,
             dist: np.ndarray, queue: np.ndarray, head: int, tail: int, wanted: np.ndarray,
             remaining: int) -> tuple[int, int]:
    """Expand the cell at queue[head], its moves in order (the compiled loop's step); returns
    (tail, remaining)."""
    cell = int(queue[head])
    reached = int(dist[cell]) + 1
    for offset, side_a, side_b in moves:
        child = cell + offset
        if not free[child] or dist[child]:
            continue
        if side_a and not corner_cutting and not (free[cell + side_a] and free[cell + side_b]):
            continue
        dist[child] = reached
        queue[tail] = child
        tail += 1
        if remaining > 0 and wanted[child]:
            remaining -= 1
    return tail, remaining
