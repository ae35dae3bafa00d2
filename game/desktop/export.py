"""Exports: a PNG of the window, and a GIF of an episode written in the background.

The GIF is the engine's picture of each move (:mod:`game.engine.raster`, the same as the
terminal app's) from a :class:`~game.engine.replay.Replay` taken when the user asks, so the
episode may play on meanwhile; with ``searches`` each frame shows the search that decided its
move (a copy of the planner runs the episode's searches again). It is written by a
:class:`~game.engine.background.BackgroundCall`, so the window keeps drawing and answering keys
and shows how far the writing has got.
"""

from __future__ import annotations

from pathlib import Path
from threading import Event

import pygame

from game.engine.background import BackgroundCall
from game.engine.episode import Episode
from game.engine.palette import Theme
from game.engine.raster import GIF_FRAMES, save_gif, scene_image
from game.engine.replay import Replay, replay_scenes


def save_png(surface: pygame.Surface, path: str | Path) -> None:
    pygame.image.save(surface, str(path))


class GifExport:
    """One GIF being written: its progress for the status bar, then its frame count or the
    error that stopped it. Taking the replay may raise (a planner that cannot be copied);
    writing errors (OSError, a planner failing when its searches run again) end up in
    :attr:`error`."""

    def __init__(self, episode: Episode, path: str | Path, theme: Theme,
                 searches: bool = False) -> None:
        self.path = Path(path)
        self.replay = Replay.of(episode, searches)
        self.theme = theme
        self.moves = len(self.replay.rounds)
        self.reached = 0  # the move whose picture was made last
        self._call = BackgroundCall(self._write)

    def _write(self, _stop: Event) -> int:
        images = []
        for number, scene in replay_scenes(self.replay, GIF_FRAMES):
            images.append(scene_image(scene, self.theme))
            self.reached = number
        save_gif(images, self.path)
        return len(images)

    @property
    def done(self) -> bool:
        return self._call.ended

    @property
    def frames(self) -> int | None:
        return self._call.result

    @property
    def error(self) -> Exception | None:
        return self._call.error

    def wait(self) -> None:
        """Until it is written (tests; the window polls :attr:`done`)."""
        self._call.wait()

    def progress(self) -> str:
        return f"writing {self.path.name}: move {self.reached} of {self.moves}"
