"""The compiled loops of planners.astar_kernel: a binary heap and the A* itself.

Defined at module level with ``cache=True`` so that numba loads them from its disk cache in a
fresh process (functions defined inside another function are compiled again in every process
and leave one more cache file each time). Where the package's folder is not writable (an
installed copy), numba keeps the cache in the user's cache folder instead. Kept apart so that
importing the planners does not load numba.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def push(keys, ties, nodes, size, key, tie, node):
    """Add ``node`` with priority (key, tie) to the heap of ``size`` entries, grown when full."""
    if size == keys.size:
        keys = np.concatenate((keys, np.empty_like(keys)))
        ties = np.concatenate((ties, np.empty_like(ties)))
        nodes = np.concatenate((nodes, np.empty_like(nodes)))
    i = size
    while i > 0:
        up = (i - 1) // 2
        if keys[up] < key or (keys[up] == key and ties[up] < tie):
            break
        keys[i], ties[i], nodes[i] = keys[up], ties[up], nodes[up]
        i = up
    keys[i], ties[i], nodes[i] = key, tie, node
    return keys, ties, nodes

@njit(cache=True)
def pop(keys, ties, nodes, size):
    """Remove the least entry; returns its node and the new size."""
    top = nodes[0]
    size -= 1
    key, tie, node = keys[size], ties[size], nodes[size]
    i = 0
    while True:
        child = 2 * i + 1
        if child >= size:
            break
        right = child + 1
        if right < size and (
            keys[right] < keys[child]
            or (keys[right] == keys[child] and ties[right] < ties[child])
        ):
            child = right
        if key < keys[child] or (key == keys[child] and tie < ties[child]):
            break
        keys[i], ties[i], nodes[i] = keys[child], ties[child], nodes[child]
        i = child
    keys[i], ties[i], nodes[i] = key, tie, node
    return top, size

@njit(cache=True)
def search(free, stride, start, goal, weight, offsets, costs, side_a, side_b, corners):
    """A* from ``start`` to ``goal`` on flat padded indices; returns (path, expansions)."""
    g = np.full(free.size, np.inf)
    parent = np.full(free.size, -1, np.int32)
    closed = np.zeros(free.size, np.uint8)
    keys = np.empty(1024)
    ties = np.empty(1024, np.int64)
    nodes = np.empty(1024, np.int64)
    goal_x, goal_y = goal // stride, goal % stride
    g[start] = 0.0
    h0 = math.hypot(start // stride - goal_x, start % stride - goal_y)
    keys, ties, nodes = push(keys, ties, nodes, 0, weight * h0, 0, start)
    size, tie, expansions = 1, 1, 0
    best, best_h = start, h0
    reached = False
    while size > 0:
        node, size = pop(keys, ties, nodes, size)
        if closed[node]:
            continue
        if node == goal:
            reached = True
            break
        closed[node] = 1
        expansions += 1
        h_node = math.hypot(node // stride - goal_x, node % stride - goal_y)
        if h_node < best_h or (h_node == best_h and node < best):
            best, best_h = node, h_node
        for k in range(offsets.size):
            child = node + offsets[k]
            if free[child] == 0 or closed[child]:
                continue
            if corners and side_a[k] != 0 and (
                free[node + side_a[k]] == 0 or free[node + side_b[k]] == 0
            ):
                continue
            g_child = g[node] + costs[k]
            if g_child >= g[child]:
                continue
            g[child] = g_child
            parent[child] = node
            h = math.hypot(child // stride - goal_x, child % stride - goal_y)
            keys, ties, nodes = push(
                keys, ties, nodes, size, g_child + weight * h, tie, child
            )
            size += 1
            tie += 1
    node = goal if reached else best
    length = 1
    walk = node
    while walk != start:
        walk = parent[walk]
        length += 1
    path = np.empty(length, np.int64)
    for i in range(length - 1, -1, -1):
        path[i] = node
        if i:
            node = parent[node]
    return path, expansions
