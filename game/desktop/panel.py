"""The side panel (modes, the mode's figures, the cell under the mouse, the legend of what the
map shows) and the status bar. They only draw what they are given."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import pygame

from game.desktop import palette
from game.desktop.modes.base import Line
from game.desktop.render import LEAST_SHADE
from game.desktop.text import TextPainter
from game.desktop.viewport import Rect
from game.engine.layers import Layer
from game.engine.legend import CROSS, HEAT, HIGHLIGHT, ROUTE, SHADE, Entry
from game.engine.palette import HEAT_LEVELS, SHADE_LEVELS

PADDING = 10
SWATCH = 12


def style_colour(style: str, contrast: bool = False) -> palette.Colour:
    """The colour of a panel line's style, in the current theme; with ``contrast`` (projector
    mode) text is pure black on white, or white on black in the dark theme."""
    if contrast and style in ("text", "dim"):
        return (255, 255, 255) if palette.THEME.name == "dark" else (0, 0, 0)
    return {"title": palette.ACCENT, "text": palette.TEXT, "dim": palette.DIM_TEXT,
            "warn": palette.WARNING, "good": palette.GOOD, "choice": palette.ACCENT}[style]


def background(contrast: bool = False) -> palette.Colour:
    """The panel's background; the most contrast a projector shows with ``contrast``."""
    if not contrast:
        return palette.PANEL
    return (0, 0, 0) if palette.THEME.name == "dark" else (255, 255, 255)


class Panel:
    def __init__(self, painter: TextPainter, legend: bool = True, contrast: bool = False) -> None:
        self.text = painter
        self.show_legend = legend
        self.contrast = contrast
        #: Where each line was drawn last frame (top, bottom, text), so a click can find it.
        self.drawn: list[tuple[int, int, str]] = []

    def draw(self, surface: pygame.Surface, rect: Rect, tabs: Sequence[str], active: int,
             lines: Sequence[Line], legend: Sequence[Entry] = ()) -> None:
        surface.fill(background(self.contrast), rect.as_tuple())
        x, y = rect.left + PADDING, rect.top + PADDING
        for index, tab in enumerate(tabs):
            label = f"F{index + 1} {tab}"
            colour = palette.ACCENT if index == active else palette.DIM_TEXT
            x += self.text.draw(surface, label, colour, x, y) + 12
        y += self.text.line_height + 6
        pygame.draw.line(surface, palette.DIM_TEXT, (rect.left + PADDING, y),
                         (rect.left + rect.width - PADDING, y))
        y += 6
        bottom = rect.top + rect.height - PADDING
        if self.show_legend and legend:
            bottom = self.legend(surface, rect, legend)
        self.drawn = []
        for text, style in lines:
            for part in wrap(text, rect.width - 2 * PADDING, self.text.width):
                if y + self.text.line_height > bottom:
                    return
                self.text.draw(surface, part, style_colour(style, self.contrast),
                               rect.left + PADDING, y)
                self.drawn.append((y, y + self.text.line_height, text))
                y += self.text.line_height

    def line_at(self, y: int) -> str | None:
        """The text of the line drawn at height ``y`` last frame (a wrapped line's whole text)."""
        return next((text for top, bottom, text in self.drawn if top <= y < bottom), None)

    def legend(self, surface: pygame.Surface, rect: Rect, entries: Sequence[Entry]) -> int:
        """A swatch for every colour the map shows now, at the bottom of the panel; returns
        its top."""
        step = self.text.line_height
        x = rect.left + PADDING
        y = top = rect.top + rect.height - PADDING - (len(entries) + 1) * step - step
        self.text.draw(surface, "Legend", palette.ACCENT, x, y)
        y += step
        for key, line in entries:
            self._legend_swatch(surface, x, y, key)
            self.text.draw(surface, line, palette.TEXT, x + SWATCH + 8, y)
            y += step
        return top

    def _legend_swatch(self, surface: pygame.Surface, x: int, y: int, key: Layer | str) -> None:
        if isinstance(key, Layer):
            self._swatch(surface, x, y, palette.LAYER_COLOURS[key])
        elif key == CROSS:
            self._swatch(surface, x, y, palette.LAYER_COLOURS[Layer.EXPANDED])
            low, high = 2, SWATCH - 3
            pygame.draw.line(surface, palette.CROSS, (x + low, y + low), (x + high, y + high), 2)
            pygame.draw.line(surface, palette.CROSS, (x + low, y + high), (x + high, y + low), 2)
        elif key == HEAT:
            heat = palette.THEME.heat(HEAT_LEVELS)
            for i in range(SWATCH):
                colour = tuple(int(c) for c in heat[i * (len(heat) - 1) // (SWATCH - 1)])
                pygame.draw.line(surface, colour, (x + i, y), (x + i, y + SWATCH - 1))
        elif key == ROUTE:
            pygame.draw.line(surface, palette.RACE_TRAIL, (x, y + SWATCH // 2),
                             (x + SWATCH, y + SWATCH // 2), 3)
        elif key == HIGHLIGHT:
            pygame.draw.rect(surface, palette.HIGHLIGHT, (x, y, SWATCH, SWATCH), 3)
        elif key == SHADE:  # the wall shades, faintest to solid
            shades = palette.THEME.shades(SHADE_LEVELS)[LEAST_SHADE:]
            for i in range(SWATCH):
                colour = tuple(int(c) for c in shades[i * (len(shades) - 1) // (SWATCH - 1)])
                pygame.draw.line(surface, colour, (x + i, y), (x + i, y + SWATCH - 1))

    @staticmethod
    def _swatch(surface: pygame.Surface, x: int, y: int, colour: palette.Colour) -> None:
        pygame.draw.rect(surface, colour, (x, y, SWATCH, SWATCH))
        pygame.draw.rect(surface, palette.DIM_TEXT, (x, y, SWATCH, SWATCH), 1)


def wrap(text: str, width: int, measure: Callable[[str], int]) -> list[str]:
    """``text`` broken at spaces into pieces no wider than ``width`` (a longer word stays
    whole); a leading indent is kept on the first piece."""
    words = text.lstrip(" ")
    indent = text[:len(text) - len(words)]
    pieces: list[str] = []
    current = indent
    for word in words.split(" "):
        candidate = f"{current} {word}" if current.strip() else current + word
        if current.strip() and measure(candidate) > width:
            pieces.append(current)
            current = word
        else:
            current = candidate
    pieces.append(current)
    return pieces


def draw_status(surface: pygame.Surface, rect: Rect, painter: TextPainter, left: str,
                error: bool, right: str) -> None:
    """The hint or message on the left, cut with an ellipsis where it would run into the mode
    and zoom on the right (a narrow window)."""
    surface.fill(palette.BACKGROUND, rect.as_tuple())
    y = rect.top + (rect.height - painter.line_height) // 2 + 2
    colour = palette.WARNING if error else palette.TEXT
    width = painter.width(right)
    room = rect.width - 3 * PADDING - width
    painter.draw(surface, cut_to(left, room, painter.width), colour, rect.left + PADDING, y)
    painter.draw(surface, right, palette.DIM_TEXT, rect.left + rect.width - PADDING - width, y)


def cut_to(text: str, width: int, measure: Callable[[str], int]) -> str:
    """``text`` if it is no wider than ``width``, else its longest beginning that fits with
    an ellipsis after it."""
    if measure(text) <= width:
        return text
    low, high = 0, len(text)  # the longest fitting beginning has between low and high chars
    while low < high:
        middle = (low + high + 1) // 2
        if measure(text[:middle].rstrip() + "…") <= width:
            low = middle
        else:
            high = middle - 1
    return text[:low].rstrip() + "…"
