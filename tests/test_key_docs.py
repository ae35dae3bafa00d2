"""docs/desktop.md and docs/tui.md list the keys exactly as the front ends bind them (both are
written from the engine's action table); regenerate with ``python -m game.desktop.help`` and
``python -m tui.keys``."""

import os
import re
from pathlib import Path

import pytest

from game.engine.controllers.actions import ACTIONS

ROOT = Path(__file__).resolve().parent.parent
KEYS = re.compile(r"<!-- keys: generated[^>]*-->\n(.*?)<!-- end of keys -->", re.S)


def _listed(doc: str) -> str:
    found = KEYS.search((ROOT / "docs" / doc).read_text())
    assert found is not None, f"docs/{doc} has no generated key list"
    return found[1]


def test_the_terminal_key_list_is_the_apps() -> None:
    from tui.keys import key_markdown

    assert _listed("tui.md") == key_markdown()


def test_the_desktop_key_list_is_the_games() -> None:
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    from game.desktop.help import key_markdown

    assert _listed("desktop.md") == key_markdown()


@pytest.mark.parametrize("action", ["play", "step_event", "step_move", "back", "help",
                                    "next_planner", "previous_planner", "next_target",
                                    "narration"])
def test_watching_keys_are_the_same_in_both_front_ends(action: str) -> None:
    """Where both media allow, one key does one action in both front ends."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import pygame

    from game.desktop.app import App
    from game.desktop.modes.watch import WatchMode
    from tui.keys import KEYS as TUI_KEYS

    terminal = {key for keys, found, _ in TUI_KEYS if found == action for key in keys.split(",")}
    desktop = {pygame.key.name(code) for binding in (*WatchMode.bindings, *App.bindings)
               if binding.action == action and not binding.ctrl for code in binding.keys}
    names = {"question_mark": "?", "full_stop": ".", "comma": ","}
    assert {names.get(key, key) for key in terminal} & desktop, (action, terminal, desktop)
    assert action in ACTIONS
