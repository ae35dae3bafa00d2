"""The desktop's key reference, written from its bindings (each names an action of the
engine's table): the help overlay's sections and docs/desktop.md's key list
(``python -m game.desktop.help`` prints the latter; a test checks the file matches)."""

from __future__ import annotations

from collections.abc import Sequence

from game.desktop.dialogs import HelpSection
from game.desktop.keys import Binding


def rows(bindings: Sequence[Binding]) -> list[tuple[str, str]]:
    """(keys, what they do), one row per label."""
    seen: dict[str, str] = {}
    for binding in bindings:
        seen.setdefault(binding.label, binding.text)
    return list(seen.items())


def help_sections() -> list[HelpSection]:
    """Everywhere, then each mode of the game (the lesson window's own keys last)."""
    from game.desktop.app import App
    from game.desktop.modes.edit import EditMode
    from game.desktop.modes.evade import EvadeMode
    from game.desktop.modes.lesson import LessonMode
    from game.desktop.modes.race import RaceMode
    from game.desktop.modes.watch import WatchMode

    sections: list[HelpSection] = [("Everywhere", rows(App.bindings) + list(App.mouse_help))]
    for mode, name in ((EditMode, "Edit"), (WatchMode, "Watch"), (EvadeMode, "Evade"),
                       (RaceMode, "Race"), (LessonMode, "Lesson")):
        sections.append((name, rows(mode.bindings) + list(mode.extra_help)))
    return sections


def key_markdown() -> str:
    """docs/desktop.md's key list."""
    lines: list[str] = []
    for title, section in help_sections():
        lines += [f"### {title}", "", "| keys | what they do |", "|---|---|"]
        lines += [f"| {keys} | {text} |" for keys, text in section]
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


if __name__ == "__main__":
    print(key_markdown(), end="")
