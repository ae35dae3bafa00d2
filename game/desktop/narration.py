"""A lesson page's Markdown as panel lines, with a style per kind of line (the panel wraps
them to its width). Only what lesson pages use is understood (headings, paragraphs, lists,
quotes, tables, emphasis); anything else shows as plain text rather than disappearing."""

from __future__ import annotations

import re

from game.desktop.modes.base import Line

_EMPHASIS = re.compile(r"\*\*|(?<![\w*])\*(?!\s)|(?<!\s)\*(?![\w*])|`")
_ESCAPED = re.compile(r"\\([*_`\\])")
_PLACEHOLDER = "\0"
CHOICE = re.compile(r"^(\d+)\. ")


def plain(text: str) -> str:
    """Inline Markdown without its marks (``A\\*`` keeps its star)."""
    escaped: list[str] = []

    def hide(match: re.Match[str]) -> str:
        escaped.append(match[1])
        return _PLACEHOLDER

    text = _EMPHASIS.sub("", _ESCAPED.sub(hide, text))
    for character in escaped:
        text = text.replace(_PLACEHOLDER, character, 1)
    return text


def markdown_lines(markdown: str) -> list[Line]:
    """One panel line per paragraph, heading, list item or table row, blank lines between
    blocks. Choices ("1. ...") get the style "choice", so a click on one can answer."""
    lines: list[Line] = []
    for block in re.split(r"\n\s*\n", markdown.strip()):
        rows = block.splitlines()
        first = rows[0]
        if first.startswith("#"):
            lines.append((plain(first.lstrip("# ")), "title"))
        elif first.startswith("|"):
            for row in rows:
                cells = [plain(c.strip()) for c in row.strip().strip("|").split("|")]
                if not all(set(c) <= set("-: ") for c in cells):
                    lines.append(("   ".join(c for c in cells if c), "text"))
        elif CHOICE.match(first) or first.startswith(("- ", "* ")):
            for row in rows:
                if CHOICE.match(row):
                    lines.append((plain(row), "choice"))
                else:
                    lines.append(("• " + plain(row[2:]), "text"))
        elif first.startswith(">"):
            text = plain(" ".join(row.lstrip("> ") for row in rows))
            lines.append((text, "good" if text.startswith("Right") else "warn"))
        else:
            text = " ".join(row.strip() for row in rows)
            italic = text.startswith("*") and text.endswith("*") and not text.startswith("**")
            lines.append((plain(text), "dim" if italic else "text"))
        lines.append(("", "text"))
    return lines[:-1]
