"""Text drawing with a cache: the panel redraws the same strings every frame, and rendering a
glyph run costs far more than blitting it.

Text is drawn with FreeType (pygame-ce's ``pygame.freetype``) in DejaVu Sans, shipped in
``assets/``: pygame's built-in bitmap-scaled font spaces letters unevenly at panel sizes, and a
hinted outline font drawn by FreeType keeps every letter on the pixel grid.
"""

from __future__ import annotations

from importlib.resources import files
from io import BytesIO

import pygame
import pygame.freetype

from game.desktop.palette import Colour

CACHE_LIMIT = 1024
FONT_FILE = "DejaVuSans.ttf"  # in the assets package, with its licence beside it


class TextPainter:
    """Draws lines of text of one size; ``size`` is the font's size in pixels per em."""

    def __init__(self, size: int = 12) -> None:
        if not pygame.freetype.get_init():
            pygame.freetype.init()
        # From bytes, not a path: package data need not be a file on disk (a zipped install).
        self.font = pygame.freetype.Font(BytesIO(files("assets").joinpath(FONT_FILE).read_bytes()),
                                         size)
        self.font.pad = True  # every line as tall as the font, so lines sit on one baseline
        self.font.antialiased = True
        self.line_height = self.font.get_sized_height()  # the font's own line spacing
        self._cache: dict[tuple[str, Colour], pygame.Surface] = {}

    def render(self, text: str, colour: Colour) -> pygame.Surface:
        key = (text, colour)
        surface = self._cache.get(key)
        if surface is None:
            if len(self._cache) >= CACHE_LIMIT:
                self._cache.clear()
            surface, _rect = self.font.render(text, colour)
            self._cache[key] = surface
        return surface

    def draw(self, target: pygame.Surface, text: str, colour: Colour, x: int, y: int) -> int:
        """Draw one line; returns its width in pixels."""
        surface = self.render(text, colour)
        target.blit(surface, (x, y))
        return surface.get_width()

    def width(self, text: str) -> int:
        return self.font.get_rect(text).width if text else 0
