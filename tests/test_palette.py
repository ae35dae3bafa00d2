"""One palette for both front ends and the lessons (assets/palette.toml)."""

import pytest

from game.engine import raster
from game.engine.layers import Layer
from game.engine.palette import HEAT_LEVELS, THEMES, palette, parse_palette


def test_every_layer_has_a_colour_in_both_themes_and_they_differ():
    for name in THEMES:
        colours = list(palette().themes[name].layers.values())
        assert len(colours) == len(Layer) == len(set(colours))


def test_lessons_can_name_each_search_colour_by_one_word():
    looks = palette().looks
    words = [looks[layer].word for layer in (Layer.OPEN, Layer.OUTER, Layer.EXPANDED,
                                             Layer.PATH, Layer.FRONTIER, Layer.ROBOT,
                                             Layer.TARGET)]
    assert len(set(words)) == len(words)
    assert looks[Layer.OPEN].word == "green" and looks[Layer.OUTER].word == "orange"


def test_the_legend_is_generated_from_the_palette():
    rows = palette().legend()
    assert [layer for layer, _ in rows] == list(Layer)
    assert any(line.startswith("OUTER") and "orange" in line for _, line in rows)


def test_both_front_ends_draw_with_the_palette():
    from game.desktop import palette as desktop
    from tui.render import HEAT_PAINT_BASE, ROUTE, paint_colour

    light = palette().themes["light"]
    for layer in Layer:
        assert desktop.LAYER_COLOURS[layer] == light.layers[layer]
        assert paint_colour("light", layer + 1) == light.hex(desktop.LAYER_COLOURS[layer])
        for name in THEMES:
            theme = palette().themes[name]
            assert paint_colour(name, layer + 1) == theme.hex(theme.layers[layer])
    assert paint_colour("light", ROUTE) == light.hex(desktop.RACE_TRAIL)  # a race's route
    for level in (0, HEAT_LEVELS - 1):  # the learned-h scale, both ends
        rgb = tuple(int(v) for v in desktop.LOOKUP[raster.HEAT_CODE_BASE + level])
        assert paint_colour("light", HEAT_PAINT_BASE + level) == light.hex(rgb)


def test_a_races_route_has_its_own_colour_apart_from_open():
    """The planner's route after a race is not OPEN's green: its own hue and word."""
    import colorsys

    from game.desktop import palette as desktop

    def hue(rgb) -> float:
        return colorsys.rgb_to_hsv(*(c / 255 for c in rgb))[0] * 360

    for name in THEMES:
        theme = palette().themes[name]
        route, open_ = theme.marks["route"], theme.layers[Layer.OPEN]
        distance = abs(hue(route) - hue(open_))
        assert min(distance, 360 - distance) > 60, name
        assert route not in theme.layers.values()
        desktop.use_theme(name)
        assert desktop.RACE_TRAIL == route  # the desktop draws the palette's route colour
    desktop.use_theme("light")
    words = {look.word for look in palette().looks.values()}
    assert palette().mark_words["route"] not in words and "green" not in palette().mark_words["route"]


def test_a_palette_missing_a_layer_is_refused():
    with pytest.raises(ValueError, match="lacks"):
        parse_palette('[layers.FREE]\nlegend = "free"\nword = "x"\nlight = "#000000"\n'
                      'dark = "#ffffff"\n[marks]\n')
