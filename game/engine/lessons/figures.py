"""The markers inside a lesson's narration: quoted figures and palette colours.

A teacher writes the number the learner will read *and* what it measures, ``{{moves = 183}}``,
so the text shows "183" and a test recomputes it: no figure in a lesson drifts from the code.
``{{colour OUTER}}`` is replaced by the colour the front end draws OUTER in, so the text cannot
name a colour the screen does not show.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from planners.errors import InterceptError
from planners.maps.grid import Cell

#: Every ``{{...}}`` in a narration.
MARKER = re.compile(r"\{\{(.*?)\}\}", re.DOTALL)
_COLOUR = re.compile(r"\s*colou?r\s+([\w-]+)\s*$")
_FIGURE = re.compile(r"\s*(?P<quantity>[^=]+?(?:\s+[\w-]+=\S+)*)\s+=\s+(?P<quoted>.+?)\s*$")
_ARGUMENT = re.compile(r"([\w-]+)=(\S+)$")

#: A value a quantity can take: a count, a measure, a cell, or a word ("never", "yes").
Value = int | float | Cell | str


class MarkerError(InterceptError):
    """A ``{{...}}`` that is neither a figure nor a colour; the text says what is wrong."""


@dataclass(frozen=True)
class Quantity:
    """Something the project computes at a point of a lesson: a name and its arguments,
    written ``name`` or ``name key=value key=value`` (``catch planner=rtaa n=100``)."""

    name: str
    args: tuple[tuple[str, str], ...] = ()

    @classmethod
    def parse(cls, text: str) -> Quantity:
        words = text.split()
        if not words or "=" in words[0]:
            raise MarkerError(f"expected a quantity name, got {text!r}")
        args = []
        for word in words[1:]:
            match = _ARGUMENT.match(word)
            if match is None:
                raise MarkerError(f"expected key=value after {words[0]!r}, got {word!r}")
            args.append((match[1], match[2]))
        return cls(words[0], tuple(args))

    def __str__(self) -> str:
        return " ".join([self.name, *(f"{k}={v}" for k, v in self.args)])


@dataclass(frozen=True)
class Figure:
    """A quoted figure: what the text says (``quoted``) and what it measures."""

    quantity: Quantity
    quoted: str


@dataclass(frozen=True)
class Colour:
    """A colour named by the palette entry it stands for (``OUTER``, ``path``...)."""

    name: str


Marker = Figure | Colour


def parse_marker(body: str) -> Marker:
    """One marker's text between the braces."""
    colour = _COLOUR.match(body)
    if colour is not None:
        return Colour(colour[1].lower())
    figure = _FIGURE.match(body)
    if figure is None:
        raise MarkerError(
            f"{{{{{body.strip()}}}}} is neither {{{{quantity = value}}}} nor {{{{colour NAME}}}}"
        )
    return Figure(Quantity.parse(figure["quantity"]), figure["quoted"])


def markers(text: str) -> list[Marker]:
    return [parse_marker(match[1]) for match in MARKER.finditer(text)]


def figures(text: str) -> list[Figure]:
    return [m for m in markers(text) if isinstance(m, Figure)]


def colours(text: str) -> list[Colour]:
    return [m for m in markers(text) if isinstance(m, Colour)]


def render(text: str, colour_word: dict[str, str]) -> str:
    """The narration as the learner reads it: figures as quoted, colours as the palette's
    words (an unknown colour name stays visible as itself, so a typo shows on screen)."""

    def replace(match: re.Match[str]) -> str:
        marker = parse_marker(match[1])
        if isinstance(marker, Figure):
            return marker.quoted
        return colour_word.get(marker.name, marker.name)

    return MARKER.sub(replace, text)


def format_value(value: Value) -> str:
    """A computed value as a lesson would quote it."""
    if isinstance(value, tuple):
        return f"({value[0]}, {value[1]})"
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def matches(quoted: str, value: Value) -> bool:
    """Whether the quoted text states the computed value: cells and words exactly, whole
    numbers exactly, decimals to the places quoted (``2.83`` quotes 2.828...)."""
    text = quoted.strip()
    if isinstance(value, tuple):
        return _cell_text(text) == value
    if isinstance(value, str):
        return text == value
    try:
        number = float(text)
    except ValueError:
        return False
    places = len(text.partition(".")[2])
    return round(float(value), places) == number


def _cell_text(text: str) -> Cell | None:
    parts = text.strip("()[] ").split(",")
    try:
        x, y = (int(p) for p in parts)
    except ValueError:
        return None
    return (x, y)
