"""Text drawing with a cache: the panel redraws the same strings every frame, and rendering a
glyph run costs far more than blitting it."""

from __future__ import annotations

import pygame

from game.desktop.palette import Colour

CACHE_LIMIT = 1024


class TextPainter:
    def __init__(self, size: int = 18) -> None:
        if not pygame.font.get_init():
            pygame.font.init()
        self.font = pygame.font.Font(None, size)
        self.line_height = self.font.get_linesize()
        self._cache: dict[tuple[str, Colour], pygame.Surface] = {}

    def render(self, text: str, colour: Colour) -> pygame.Surface:
        key = (text, colour)
        surface = self._cache.get(key)
        if surface is None:
            if len(self._cache) >= CACHE_LIMIT:
                self._cache.clear()
            surface = self.font.render(text, True, colour)
            self._cache[key] = surface
        return surface

    def draw(self, target: pygame.Surface, text: str, colour: Colour, x: int, y: int) -> int:
        """Draw one line; returns its width in pixels."""
        surface = self.render(text, colour)
        target.blit(surface, (x, y))
        return surface.get_width()

    def width(self, text: str) -> int:
        return self.font.size(text)[0]
