"""On a 256-colour terminal every layer keeps its own colour (the target trail and the
predicted target path once both became colour 131 in the dark theme)."""

import tomllib
from pathlib import Path

import pytest
from rich.color import Color, ColorSystem

PALETTE = Path(__file__).resolve().parent.parent / "assets" / "palette.toml"


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_no_two_layers_share_a_256_colour(theme: str) -> None:
    layers = tomllib.loads(PALETTE.read_text())["layers"]
    seen: dict[int, str] = {}
    for name, look in layers.items():
        number = Color.parse(look[theme]).downgrade(ColorSystem.EIGHT_BIT).number
        assert number not in seen, f"{name} and {seen.get(number)} are both colour {number}"
        seen[number] = name
