"""Exports: a PNG of the window, and a GIF of an episode replayed from its recorded rounds
(so it works the same for a planner's, a player's or a race's episode). With ``searches`` each
frame also shows the search that decided its move: a copy of the planner from before the first
move runs the episode's searches again, recording only those of the frames.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pygame

from game.desktop.render import MapRenderer, WindowScene
from game.desktop.viewport import Rect, Viewport
from game.engine import raster
from game.engine.episode import Episode
from game.engine.replay import Replay, replay_scenes

GIF_SIDE = 640  # pixels of the longer side, at most
GIF_MAX_ZOOM = 16.0
GIF_FRAMES = 200  # at most; long episodes skip moves between frames
GIF_FRAME_MS = 80


def save_png(surface: pygame.Surface, path: str | Path) -> None:
    pygame.image.save(surface, str(path))


def episode_frames(episode: Episode, max_frames: int = GIF_FRAMES,
                   searches: bool = False) -> Iterator[np.ndarray]:
    """RGB frames (height, width, 3) of the episode's moves, first and last always included;
    with ``searches``, each over the search that decided its move."""
    grid = episode.world.grid
    zoom = min(GIF_SIDE / grid.width, GIF_SIDE / grid.height, GIF_MAX_ZOOM)
    size = (math.ceil(grid.width * zoom), math.ceil(grid.height * zoom))
    view = Viewport(grid.shape, Rect(0, 0, *size))
    canvas = pygame.Surface(size)
    renderer = MapRenderer()
    for number, scene in replay_scenes(Replay.of(episode, searches), max_frames):
        renderer.draw(canvas, view, WindowScene(
            scene.grid, scene.robot, scene.target, scene.overlay, scene.robot_trail,
            scene.target_trail, version=number))
        yield pygame.surfarray.array3d(canvas).transpose(1, 0, 2)


def save_gif(episode: Episode, path: str | Path, searches: bool = False) -> int:
    """Write the GIF (with each move's search if ``searches``); returns the number of frames."""
    frames = list(episode_frames(episode, searches=searches))
    raster.save_gif(frames, path, GIF_FRAME_MS)
    return len(frames)
