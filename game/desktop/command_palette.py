"""The command palette (Ctrl+P): every action of the current mode, found by typing words of what
it does, run by Enter the way its key runs it.

Its entries are the window's and the mode's own bindings (each naming an action of the engine's
table), so an entry says what the help says, names the keys that do the same, and there is no
second list of actions to keep in step.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import pygame

from game.desktop import palette
from game.desktop.dialogs import cut
from game.desktop.keys import Binding, perform
from game.desktop.modes.base import Mode
from game.desktop.text import TextPainter
from game.engine.controllers.actions import applies

#: The palette's own action: not offered inside it.
OPEN = "command_palette"
WIDTH = 640
TOP = 40
PADDING = 10


@dataclass(frozen=True)
class Entry:
    title: str  # what it does, then its keys as typed: "undo (Ctrl+Z)"
    run: Callable[[], None]


def keys_typed(binding: Binding) -> str:
    """The keys of one binding; a family's member (pan: one direction each) by its own key."""
    if not binding.args:
        return binding.label
    name = pygame.key.name(binding.keys[0]).title()
    return ("Ctrl+" if binding.ctrl else "") + ("Shift+" if binding.shift else "") + name


def entries(app: object, app_bindings: Sequence[Binding], mode: Mode) -> list[Entry]:
    """One entry per action (and argument) of the mode's keys, then the window's that apply in
    the mode; an action bound to several keys names them all."""
    labels: dict[tuple[str, tuple[object, ...]], list[str]] = {}
    runs: dict[tuple[str, tuple[object, ...]], tuple[Binding, Callable[[], None]]] = {}
    owned = [(binding, mode.perform) for binding in mode.bindings]
    owned += [(binding, lambda b, owner=app: perform(owner, b)) for binding in app_bindings
              if binding.action != OPEN and applies(binding.action, mode.mode_id)]
    for binding, run in owned:
        key = (binding.action, binding.args)
        runs.setdefault(key, (binding, lambda b=binding, run=run: run(b)))
        shown = labels.setdefault(key, [])
        if keys_typed(binding) not in shown:
            shown.append(keys_typed(binding))
    return [Entry(f"{binding.text} ({', '.join(labels[key])})", run)
            for key, (binding, run) in runs.items()]


class CommandPalette:
    """The open palette: what is typed, the entries it matches and the one selected."""

    def __init__(self, choices: Sequence[Entry]) -> None:
        self.choices = list(choices)
        self.query = ""
        self.selected = 0
        self.open = True

    @property
    def matches(self) -> list[Entry]:
        """The entries holding every typed word (any case, anywhere), in the table's order."""
        words = self.query.lower().split()
        return [entry for entry in self.choices
                if all(word in entry.title.lower() for word in words)]

    def handle(self, event: pygame.event.Event) -> None:
        """A KEYDOWN: Enter runs the selected entry (and closes), Esc closes, Up/Down select,
        Backspace and printable keys edit the query."""
        if event.type != pygame.KEYDOWN:
            return
        matches = self.matches
        if event.key in (pygame.K_RETURN, pygame.K_KP_ENTER):
            if matches:
                self.open = False
                matches[self.selected].run()
        elif event.key == pygame.K_ESCAPE:
            self.open = False
        elif event.key in (pygame.K_UP, pygame.K_DOWN):
            if matches:
                step = -1 if event.key == pygame.K_UP else 1
                self.selected = (self.selected + step) % len(matches)
        elif event.key == pygame.K_BACKSPACE:
            self.query = self.query[:-1]
            self.selected = 0
        elif event.unicode and event.unicode.isprintable():
            self.query += event.unicode
            self.selected = 0


def draw_palette(surface: pygame.Surface, painter: TextPainter, commands: CommandPalette,
                 width: int) -> None:
    """A box at the top of the map area (no wider than ``width``): the query, then as many
    matching entries as fit, scrolled so the selected one shows."""
    step = painter.line_height
    box_width = min(WIDTH, width - 2 * PADDING)
    inner = box_width - 2 * PADDING
    matches = commands.matches
    room = max(1, (surface.get_height() - TOP - 2 * PADDING) // step - 1)
    first = max(0, commands.selected - room + 1)
    shown = matches[first:first + room]
    rows = max(1, len(shown)) + 1  # the query, then the entries or "no action matches"
    box = pygame.Rect((width - box_width) // 2, TOP, box_width, rows * step + 12)
    surface.fill(palette.PANEL, box)
    pygame.draw.rect(surface, palette.ACCENT, box, 1)
    x, y = box.left + PADDING, box.top + 6
    prompt = commands.query + "_" if commands.query else "type to find an action_"
    painter.draw(surface, cut("> " + prompt, inner, painter.width), palette.ACCENT, x, y)
    if not matches:
        painter.draw(surface, "  no action matches", palette.DIM_TEXT, x, y + step)
    for index, entry in enumerate(shown, start=first):
        y += step
        chosen = index == commands.selected
        painter.draw(surface, cut(("> " if chosen else "  ") + entry.title, inner, painter.width),
                     palette.TEXT if chosen else palette.DIM_TEXT, x, y)
