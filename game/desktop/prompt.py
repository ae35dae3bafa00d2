"""The one-line text input used for file paths and sizes (no OS dialog), with a list of
suggestions such as recent files that Up and Down pick from."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import pygame


class Prompt:
    """``alternate``, when given, is what Shift+Enter submits to (Enter: ``on_submit``)."""

    def __init__(self, label: str, text: str, on_submit: Callable[[str], None],
                 choices: Sequence[str] = (),
                 alternate: Callable[[str], None] | None = None) -> None:
        self.label = label
        self.text = text
        self.on_submit = on_submit
        self.alternate = alternate
        self.choices = list(choices)
        self.choice: int | None = None
        self.open = True

    def handle(self, event: pygame.event.Event) -> None:
        """Edit on a KEYDOWN: Enter (or Shift+Enter) submits, Escape cancels, Up/Down pick a
        suggestion."""
        if event.type != pygame.KEYDOWN:
            return
        if event.key in (pygame.K_RETURN, pygame.K_KP_ENTER):
            self.open = False
            shifted = self.alternate is not None and event.mod & pygame.KMOD_SHIFT
            (self.alternate if shifted else self.on_submit)(self.text)
        elif event.key == pygame.K_ESCAPE:
            self.open = False
        elif event.key == pygame.K_BACKSPACE:
            self.text = self.text[:-1]
        elif event.key in (pygame.K_UP, pygame.K_DOWN) and self.choices:
            step = -1 if event.key == pygame.K_UP else 1
            self.choice = 0 if self.choice is None else (self.choice + step) % len(self.choices)
            self.text = self.choices[self.choice]
        elif event.unicode and event.unicode.isprintable():
            self.text += event.unicode
