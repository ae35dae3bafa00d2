"""Dialogs drawn over the whole window: the help, the quit confirmation, the text prompt."""

from __future__ import annotations

from collections.abc import Sequence

import pygame

from game.desktop import palette
from game.desktop.prompt import Prompt
from game.desktop.text import TextPainter

HelpSection = tuple[str, Sequence[tuple[str, str]]]
KEY_COLUMN = 150
SECTION_WIDTH = 420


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
    """The input line just above ``bottom``, suggestions stacked over it."""
    step = painter.line_height
    rows = len(prompt.choices) + 1
    box = pygame.Rect(0, bottom - rows * step - 12, width, rows * step + 12)
    surface.fill(palette.PANEL, box)
    y = box.top + 6
    for index, choice in enumerate(prompt.choices):
        colour = palette.ACCENT if index == prompt.choice else palette.DIM_TEXT
        painter.draw(surface, ("> " if index == prompt.choice else "  ") + choice, colour, 10, y)
        y += step
    text = f"{prompt.label}: {prompt.text}_"
    painter.draw(surface, text, palette.TEXT, 10, y)
