"""Panel text: drawn by FreeType in the font shipped with the game, indents kept."""

from pathlib import Path

import pygame
import pygame.freetype

from game.desktop.panel import cut_to, wrap
from game.desktop.text import FONT_FILE, TextPainter

ROOT = Path(__file__).parents[2]


def test_text_is_drawn_by_freetype_in_the_shipped_font():
    painter = TextPainter(12)
    assert isinstance(painter.font, pygame.freetype.Font)
    assert painter.font.name == "DejaVu Sans"
    assert (ROOT / "assets" / FONT_FILE).is_file()
    assert "Bitstream Vera" in (ROOT / "assets" / "DejaVuSans-LICENSE.txt").read_text()
    surface = painter.render("OPEN 64   EXPANDED 322", (0, 0, 0))
    assert surface.get_width() == painter.width("OPEN 64   EXPANDED 322") > 0


def test_equal_letters_advance_equally():
    """A hinted font puts each letter of a run the same number of pixels after the last."""
    painter = TextPainter(12)
    widths = [painter.width("n" * count) for count in range(1, 8)]
    steps = {b - a for a, b in zip(widths, widths[1:], strict=False)}
    assert len(steps) == 1


def test_wrapping_keeps_a_lines_indent():
    assert wrap("  n = 300", 1000, len) == ["  n = 300"]
    assert wrap("  alpha beta", 8, len) == ["  alpha", "beta"]


def test_a_line_too_wide_is_cut_at_its_longest_fitting_beginning_with_an_ellipsis():
    assert cut_to("short", 10, len) == "short"
    assert cut_to("Space play/pause  S event", 12, len) == "Space play/…"
    assert cut_to("abc", 0, len) == "…"
