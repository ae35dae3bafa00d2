"""Map generators for the editors and the benchmark suites: random obstacles, mazes, rooms.

Every generator takes a seed and returns a boolean obstacle array indexed [x, y]; the same seed
always gives the same map.
"""

from __future__ import annotations

import numpy as np

from planners.errors import InterceptError
from planners.maps.limits import check_size

GENERATORS = ("random", "maze", "rooms")


class GeneratorError(InterceptError):
    """A generator name, size or density that makes no map."""


def random_obstacles(width: int, height: int, density: float, seed: int = 0) -> np.ndarray:
    """Each cell is an obstacle with probability ``density``."""
    if not 0.0 <= density <= 1.0:
        raise GeneratorError(f"density must be between 0 and 1, got {density}")
    return np.random.default_rng(seed).random((width, height)) < density


def maze(width: int, height: int, seed: int = 0) -> np.ndarray:
    """A perfect maze (one route between any two cells) with corridors one cell wide.

    Randomised depth-first carving on the cells with even coordinates; walls between them.
    """
    rng = np.random.default_rng(seed)
    blocked = np.ones((width, height), dtype=bool)
    cols, rows = (width + 1) // 2, (height + 1) // 2
    visited = np.zeros((cols, rows), dtype=bool)
    stack = [(0, 0)]
    visited[0, 0] = True
    blocked[0, 0] = False
    while stack:
        cx, cy = stack[-1]
        options = [
            (cx + dx, cy + dy)
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= cx + dx < cols and 0 <= cy + dy < rows and not visited[cx + dx, cy + dy]
        ]
        if not options:
            stack.pop()
            continue
        nx, ny = options[int(rng.integers(len(options)))]
        visited[nx, ny] = True
        blocked[2 * nx, 2 * ny] = False
        blocked[cx + nx, cy + ny] = False  # the wall between (2cx, 2cy) and (2nx, 2ny)
        stack.append((nx, ny))
    return blocked


def rooms(width: int, height: int, seed: int = 0, room: int = 8) -> np.ndarray:
    """A grid of rooms about ``room`` cells wide; every wall segment has one random door."""
    rng = np.random.default_rng(seed)
    blocked = np.zeros((width, height), dtype=bool)
    blocked[room:width:room, :] = True
    blocked[:, room:height:room] = True
    for wall in range(room, width, room):
        for door in _doors(height, room, rng):
            blocked[wall, door] = False
    for wall in range(room, height, room):
        for door in _doors(width, room, rng):
            blocked[door, wall] = False
    return blocked


def _doors(length: int, room: int, rng: np.random.Generator) -> list[int]:
    """One door per room along a wall, never where a crossing wall stands."""
    doors = []
    for start in range(0, length, room):
        low, high = start + (1 if start else 0), min(start + room, length)
        if low < high:
            doors.append(int(rng.integers(low, high)))
    return doors


def generate(kind: str, width: int, height: int, seed: int = 0, density: float = 0.2) -> np.ndarray:
    """One of :data:`GENERATORS` by name."""
    if width < 2 or height < 2:
        raise GeneratorError(f"a map needs at least 2x2 cells, got {width}x{height}")
    check_size(width, height, f"a {kind} map")
    if kind == "random":
        return random_obstacles(width, height, density, seed)
    if kind == "maze":
        return maze(width, height, seed)
    if kind == "rooms":
        return rooms(width, height, seed)
    raise GeneratorError(f"unknown generator {kind!r}; choose one of {', '.join(GENERATORS)}")
