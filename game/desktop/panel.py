"""The side panel (modes, the mode's figures, the cell under the mouse, the legend) and the
status bar. They only draw what they are given."""

from __future__ import annotations

from collections.abc import Sequence

import pygame

from game.desktop import palette
from game.desktop.modes.base import Line
from game.desktop.text import TextPainter
from game.desktop.viewport import Rect
from game.engine.layers import Layer
from game.engine.palette import palette as project_palette

PADDING = 10
SWATCH = 12


def style_colour(style: str) -> palette.Colour:
    """The colour of a panel line's style, in the current theme."""
    return {"title": palette.ACCENT, "text": palette.TEXT, "dim": palette.DIM_TEXT,
            "warn": palette.WARNING, "good": palette.GOOD}[style]


class Panel:
    def __init__(self, painter: TextPainter) -> None:
        self.text = painter

    def draw(self, surface: pygame.Surface, rect: Rect, tabs: Sequence[str], active: int,
             lines: Sequence[Line]) -> None:
        surface.fill(palette.PANEL, rect.as_tuple())
        x, y = rect.left + PADDING, rect.top + PADDING
        for index, tab in enumerate(tabs):
            label = f"F{index + 1} {tab}"
            colour = palette.ACCENT if index == active else palette.DIM_TEXT
            x += self.text.draw(surface, label, colour, x, y) + 12
        y += self.text.line_height + 6
        pygame.draw.line(surface, palette.DIM_TEXT, (rect.left + PADDING, y),
                         (rect.left + rect.width - PADDING, y))
        y += 6
        for text, style in lines:
            self.text.draw(surface, text, style_colour(style), rect.left + PADDING, y)
            y += self.text.line_height
        self.legend(surface, rect)

    def legend(self, surface: pygame.Surface, rect: Rect) -> None:
        """A swatch for every colour the map uses, at the bottom of the panel."""
        step = self.text.line_height
        legend = project_palette().legend()
        rows = len(legend) + 3
        x = rect.left + PADDING
        y = rect.top + rect.height - PADDING - rows * step - step
        self.text.draw(surface, "Legend", palette.ACCENT, x, y)
        y += step
        for layer, line in legend:
            self._swatch(surface, x, y, palette.LAYER_COLOURS[layer])
            self.text.draw(surface, line, palette.TEXT, x + SWATCH + 8, y)
            y += step
        self._swatch(surface, x, y, palette.LAYER_COLOURS[Layer.EXPANDED])
        low, high = 2, SWATCH - 3
        pygame.draw.line(surface, palette.CROSS, (x + low, y + low), (x + high, y + high), 2)
        pygame.draw.line(surface, palette.CROSS, (x + low, y + high), (x + high, y + low), 2)
        self.text.draw(surface, "x: expanded (when zoomed in)", palette.TEXT, x + SWATCH + 8, y)
        y += step
        heat = palette.THEME.heat(palette.HEAT_LEVELS)
        for i in range(SWATCH):
            colour = tuple(int(c) for c in heat[i * (len(heat) - 1) // (SWATCH - 1)])
            pygame.draw.line(surface, colour, (x + i, y), (x + i, y + SWATCH - 1))
        self.text.draw(surface, "learned h, low to high (rtaa, lrta; purple)", palette.TEXT,
                       x + SWATCH + 8, y)
        y += step
        pygame.draw.line(surface, palette.RACE_TRAIL, (x, y + SWATCH // 2),
                         (x + SWATCH, y + SWATCH // 2), 3)
        self.text.draw(surface, "planner's route (race)", palette.TEXT, x + SWATCH + 8, y)

    @staticmethod
    def _swatch(surface: pygame.Surface, x: int, y: int, colour: palette.Colour) -> None:
        pygame.draw.rect(surface, colour, (x, y, SWATCH, SWATCH))
        pygame.draw.rect(surface, palette.DIM_TEXT, (x, y, SWATCH, SWATCH), 1)


def draw_status(surface: pygame.Surface, rect: Rect, painter: TextPainter, left: str,
                error: bool, right: str) -> None:
    surface.fill(palette.BACKGROUND, rect.as_tuple())
    y = rect.top + (rect.height - painter.line_height) // 2 + 2
    colour = palette.WARNING if error else palette.TEXT
    painter.draw(surface, left, colour, rect.left + PADDING, y)
    width = painter.width(right)
    painter.draw(surface, right, palette.DIM_TEXT, rect.left + rect.width - PADDING - width, y)
