"""The everyday word for a colour, so a lesson can say "OUTER, in orange" and be right in every
front end: the word is computed from the colour actually drawn, never written by hand."""

from __future__ import annotations

import colorsys

#: Hue ranges (degrees, upper bound exclusive) and their names.
HUES = ((15, "red"), (40, "orange"), (66, "yellow"), (160, "green"), (195, "teal"),
        (255, "blue"), (285, "purple"), (335, "magenta"), (360, "red"))


def colour_word(rgb: tuple[int, int, int]) -> str:
    """A name such as "green", "light blue" or "dark grey" for an RGB colour (0-255)."""
    r, g, b = (channel / 255 for channel in rgb)
    hue, lightness, saturation = colorsys.rgb_to_hls(r, g, b)
    if saturation < 0.2 or max(r, g, b) - min(r, g, b) < 0.12:
        if lightness > 0.9:
            return "white"
        if lightness < 0.12:
            return "black"
        return "light grey" if lightness > 0.65 else "dark grey" if lightness < 0.35 else "grey"
    degrees = hue * 360
    name = next(name for limit, name in HUES if degrees < limit)
    if lightness > 0.75:
        return "pink" if name == "red" else f"light {name}"
    if lightness < 0.3:
        return f"dark {name}"
    return name
