"""Dialogs drawn over the whole window: the help, the quit confirmation, the text prompt."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import pygame

from game.desktop import palette
from game.desktop.panel import wrap
from game.desktop.prompt import Prompt
from game.desktop.text import TextPainter

HelpSection = tuple[str, Sequence[tuple[str, str]]]
KEY_COLUMN = 150
SECTION_WIDTH = 420
PROMPT_PADDING = 10


def _shade(surface: pygame.Surface) -> None:
    shade = pygame.Surface(surface.get_size(), pygame.SRCALPHA)
    shade.fill(palette.SHADE)
    surface.blit(shade, (0, 0))


def draw_help(surface: pygame.Surface, painter: TextPainter,
              sections: Sequence[HelpSection]) -> None:
    """Every key, by section, in as many columns as fit."""
    _shade(surface)
    step = painter.line_height
    x, y = 30, 30
    painter.draw(surface, "Keys (any key closes this help)", palette.ACCENT, x, y)
    top = y + 2 * step
    y = top
    for title, rows in sections:
        if y + (len(rows) + 2) * step > surface.get_height() - 20:
            x, y = x + SECTION_WIDTH, top
        painter.draw(surface, title, palette.ACCENT, x, y)
        y += step
        for key, text in rows:
            painter.draw(surface, key, palette.TEXT, x + 10, y)
            painter.draw(surface, text, palette.DIM_TEXT, x + 10 + KEY_COLUMN, y)
            y += step
        y += step // 2


def draw_confirm(surface: pygame.Surface, painter: TextPainter, question: str) -> None:
    _shade(surface)
    width, height = surface.get_size()
    lines = (question, "Y: quit      any other key: stay")
    y = height // 2 - painter.line_height
    for text, colour in zip(lines, (palette.ACCENT, palette.TEXT), strict=False):
        painter.draw(surface, text, colour, (width - painter.width(text)) // 2, y)
        y += painter.line_height * 2


def draw_prompt(surface: pygame.Surface, painter: TextPainter, prompt: Prompt,
                bottom: int, width: int) -> None:
    """The prompt in a box over the map, just above ``bottom`` and no wider than ``width``:
    suggestions (each cut to one line), then the label and the text being typed, wrapped, so
    nothing runs over the panel or past the window's edge."""
    step = painter.line_height
    inner = width - 2 * PROMPT_PADDING
    rows: list[tuple[str, palette.Colour]] = []
    for index, choice in enumerate(prompt.choices):
        chosen = index == prompt.choice
        rows.append((cut(("> " if chosen else "  ") + choice, inner, painter.width),
                     palette.ACCENT if chosen else palette.DIM_TEXT))
    rows += [(piece, palette.ACCENT) for piece in fit(prompt.label + ":", inner, painter.width)]
    rows += [(piece, palette.TEXT) for piece in fit(prompt.text + "_", inner, painter.width)]
    rows = rows[-max(1, (bottom - 12) // step):]  # a window too short keeps the input line
    box = pygame.Rect(0, bottom - len(rows) * step - 12, width, len(rows) * step + 12)
    surface.fill(palette.PANEL, box)
    pygame.draw.rect(surface, palette.DIM_TEXT, box, 1)
    y = box.top + 6
    for text, colour in rows:
        painter.draw(surface, text, colour, PROMPT_PADDING, y)
        y += step


def fit(text: str, width: int, measure: Callable[[str], int]) -> list[str]:
    """``text`` in lines no wider than ``width``: broken at spaces, and a word too long for a
    line (a path) broken where the line ends."""
    lines: list[str] = []
    for piece in wrap(text, width, measure):
        while measure(piece) > width and len(piece) > 1:
            cut = len(piece) - 1
            while cut > 1 and measure(piece[:cut]) > width:
                cut -= 1
            lines.append(piece[:cut])
            piece = piece[cut:]
        lines.append(piece)
    return lines


def cut(text: str, width: int, measure: Callable[[str], int]) -> str:
    """``text`` on one line: as much as fits, then an ellipsis."""
    if measure(text) <= width:
        return text
    while text and measure(text + "…") > width:
        text = text[:-1]
    return text + "…"
