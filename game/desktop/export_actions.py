"""The desktop's picture actions (mixed into :class:`game.desktop.app.App`): a PNG of the
window taken after the next frame (so without the prompt), and a GIF of the episode written
in the background while the window plays on."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pygame

from game.desktop import export, palette
from game.desktop.modes.base import ControlledMode
from game.engine.controllers.base import EpisodeController
from planners.errors import InterceptError


class ExportActions:
    """The screenshot and GIF actions of the window; ``gif`` is the GIF being written, if any."""

    gif: export.GifExport | None
    _screenshot_to: str | None
    screen: pygame.Surface
    mode: Any
    notify: Callable[..., None]  # the window's own, as are the attributes above
    prompt: Callable[..., None]

    def action_export_png(self) -> None:
        self.prompt("Save screenshot as", "intercept-screenshot.png", self._screenshot_later)

    def _screenshot_later(self, path: str) -> None:
        self._screenshot_to = path.strip()  # taken after the next frame, without the prompt

    def action_export_gif_searches(self) -> None:
        self.action_export_gif(True)

    def action_export_gif(self, searches: bool = False) -> None:
        mode = self.mode
        controller = mode.controller if isinstance(mode, ControlledMode) else None
        if not isinstance(controller, EpisodeController):
            self.notify("GIFs record an episode: switch to Watch, Evade or Race first")
            return
        if self.gif is not None:
            self.notify(f"wait: {self.gif.progress()}")
            return
        label = "with its searches " if searches else ""
        self.prompt(f"Save GIF of this episode {label}as", "intercept-episode.gif",
                    lambda path: self._save_gif(controller, path.strip(), searches))

    def _save_gif(self, controller: EpisodeController, path: str, searches: bool) -> None:
        """Start writing the GIF in the background; the status bar shows how far it got."""
        try:
            self.gif = export.GifExport(controller.episode, path, palette.THEME, searches)
        except (OSError, RuntimeError, InterceptError) as error:  # a planner that cannot be copied
            self.notify(f"cannot save {path}: {error}", error=True)

    def _gif_written(self, gif: export.GifExport) -> None:
        self.gif = None
        if gif.error is not None:
            self.notify(f"cannot save {gif.path}: {gif.error}", error=True)
        elif gif.frames is not None:
            self.notify(f"saved {gif.path} ({gif.frames} frames)")

    def _take_screenshot(self, path: str) -> None:
        self._screenshot_to = None
        try:
            export.save_png(self.screen, path)
        except (pygame.error, OSError) as error:
            self.notify(f"cannot save {path}: {error}", error=True)
            return
        self.notify(f"saved {path}")
