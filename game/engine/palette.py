"""The one palette, read from ``assets/palette.toml``: what every layer looks like in the light
and the dark theme, the colour word lessons use for it, and its legend line.

Front ends turn these colours into their own types (pygame RGB tuples, Textual hex strings);
what a colour is and what it means is decided here only.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import cache
from importlib.resources import files

import numpy as np

from game.engine.layers import Layer

RGB = tuple[int, int, int]
THEMES = ("light", "dark")
MARKS = ("void", "cursor", "cross", "heat_low", "heat_high", "highlight", "route")
HEAT_LEVELS = 32
#: Shades from free to a solid wall for a zoomed-out block partly blocked.
SHADE_LEVELS = 8


def _rgb(text: str) -> RGB:
    value = text.lstrip("#")
    return (int(value[0:2], 16), int(value[2:4], 16), int(value[4:6], 16))


@dataclass(frozen=True)
class Theme:
    """The colours of one theme."""

    name: str
    layers: dict[Layer, RGB]
    marks: dict[str, RGB]

    def hex(self, colour: RGB) -> str:
        return "#{:02x}{:02x}{:02x}".format(*colour)

    def heat(self, levels: int = HEAT_LEVELS) -> np.ndarray:
        """``levels`` colours (uint8 RGB rows) from low to high learned h."""
        t = np.linspace(0.0, 1.0, levels)[:, None]
        low, high = np.array(self.marks["heat_low"]), np.array(self.marks["heat_high"])
        return np.rint(low * (1 - t) + high * t).astype(np.uint8)

    def shades(self, levels: int) -> np.ndarray:
        """``levels`` colours from free to obstacle, for zoomed-out blocks partly blocked."""
        t = np.linspace(0.0, 1.0, levels)[:, None]
        free, wall = np.array(self.layers[Layer.FREE]), np.array(self.layers[Layer.OBSTACLE])
        return np.rint(free * (1 - t) + wall * t).astype(np.uint8)


@dataclass(frozen=True)
class LayerLook:
    """What a layer means and how lessons name its colour (``dark_word`` where the dark theme
    shows another hue)."""

    legend: str
    word: str
    dark_word: str | None = None

    def word_in(self, theme: str) -> str:
        return self.dark_word if theme == "dark" and self.dark_word else self.word


@dataclass(frozen=True)
class Palette:
    themes: dict[str, Theme]
    looks: dict[Layer, LayerLook]
    mark_words: dict[str, str]
    dark_mark_words: dict[str, str]

    def mark_word(self, mark: str, theme: str) -> str:
        """How lessons name a mark's colour in ``theme``."""
        return (self.dark_mark_words if theme == "dark" else self.mark_words)[mark]

    def theme(self, dark: bool) -> Theme:
        return self.themes["dark" if dark else "light"]

    def legend(self) -> list[tuple[Layer, str]]:
        """Legend rows, in drawing order: each layer with its line and colour word."""
        return [(layer, f"{look.legend} ({look.word})") for layer, look in self.looks.items()]


def parse_palette(text: str) -> Palette:
    """The palette in ``text`` (TOML), checked: every layer and mark, in both themes."""
    data = tomllib.loads(text)
    table, marks = data["layers"], data["marks"]
    missing = [layer.name for layer in Layer if layer.name not in table]
    missing += [mark for mark in MARKS if mark not in marks]
    if missing:
        raise ValueError(f"palette.toml lacks {', '.join(missing)}")
    themes = {
        theme: Theme(
            theme,
            {layer: _rgb(table[layer.name][theme]) for layer in Layer},
            {mark: _rgb(marks[mark][theme]) for mark in MARKS},
        )
        for theme in THEMES
    }
    looks = {
        layer: LayerLook(table[layer.name]["legend"], table[layer.name]["word"],
                         table[layer.name].get("dark_word"))
        for layer in Layer
    }
    return Palette(themes, looks, {mark: marks[mark]["word"] for mark in MARKS},
                   {mark: marks[mark].get("dark_word", marks[mark]["word"]) for mark in MARKS})


@cache
def palette() -> Palette:
    """The project's palette (read once)."""
    return parse_palette(files("assets").joinpath("palette.toml").read_text(encoding="utf-8"))
