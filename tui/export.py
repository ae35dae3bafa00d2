"""Saving pictures from the terminal app: a PNG of the scene on screen, a GIF of the episode.

Files go where the user is (the working directory), named after the map and the time, and
the app says where. Textual's own SVG screenshot would go to ~/Downloads and fail when that
folder does not exist; :func:`screenshot_directory` gives it the same place.
"""

from __future__ import annotations

import time
from pathlib import Path

from game.engine.palette import palette
from game.engine.raster import episode_images, save_gif, save_png, scene_image
from game.engine.replay import Replay
from game.engine.scene import Scene


def screenshot_directory() -> str:
    return str(Path.cwd())


def export_path(map_name: str, suffix: str, directory: Path | None = None) -> Path:
    """A new file ``intercept-<map>-<time><suffix>`` in ``directory`` (the working directory)
    that does not overwrite an earlier export."""
    folder = directory if directory is not None else Path.cwd()
    stem = f"intercept-{map_name.split('.')[0]}-{time.strftime('%Y%m%d-%H%M%S')}"
    path, number = folder / f"{stem}{suffix}", 1
    while path.exists():
        number += 1
        path = folder / f"{stem}-{number}{suffix}"
    return path


def save_scene_png(scene: Scene, dark: bool, path: Path) -> Path:
    """The whole map as on screen (the search, learned h, the trails) in the app's theme."""
    save_png(scene_image(scene, palette().theme(dark)), path)
    return path


def save_episode_gif(replay: Replay, dark: bool, path: Path) -> int:
    """The episode's moves (taken as a :class:`Replay` on the app's thread, so the app may go
    on playing while this runs elsewhere), with each move's search when the replay has a
    planner; returns the number of frames."""
    images = list(episode_images(replay, palette().theme(dark)))
    save_gif(images, path)
    return len(images)
