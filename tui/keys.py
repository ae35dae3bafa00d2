"""The terminal app's keys: each names an action of the engine's action table
(:mod:`game.engine.controllers.actions`). The bindings, the footer, the help screen, the
command palette and docs/tui.md are all written from this one list."""

from __future__ import annotations

from textual.binding import Binding
from textual.keys import KEY_DISPLAY_ALIASES, format_key

from game.engine.controllers.actions import ACTIONS, MODES
from planners.maps.grid import Cell

#: (Textual's keys, action id, shown in the footer), in the order the help lists them.
KEYS: tuple[tuple[str, str, bool], ...] = (
    ("space", "play", True),
    ("s", "step_event", True),
    ("m", "step_move", True),
    ("b,backspace", "back", True),
    ("left_square_bracket", "slower", False),
    ("right_square_bracket", "faster", False),
    ("r", "restart", False),
    ("k", "resume", False),
    ("full_stop", "next_planner", False),
    ("comma", "previous_planner", False),
    ("right_curly_bracket", "larger_n", False),
    ("left_curly_bracket", "smaller_n", False),
    ("o", "next_target", False),
    ("escape", "cancel", False),
    ("5", "wait", False),
    ("space", "toggle_wall", True),
    ("r", "place_robot", True),
    ("t", "place_target", True),
    ("g", "random", True),
    ("z", "maze", True),
    ("o", "rooms", True),
    ("left_square_bracket", "smaller_brush", False),
    ("right_square_bracket", "bigger_brush", False),
    ("comma", "sparser", False),
    ("full_stop", "denser", False),
    ("x", "clear", False),
    ("u", "undo", False),
    ("y", "redo", False),
    ("ctrl+r", "resize", False),
    ("ctrl+s", "save", False),
    ("ctrl+o", "load", False),
    ("e", "mode_edit", True),
    ("v", "mode_evade", True),
    ("c", "mode_race", True),
    ("f5,p", "export_png", False),
    ("f6,P", "export_gif", False),
    ("shift+f6,G", "export_gif_searches", False),
    ("n,i", "narration", False),
    ("ctrl+t", "theme", False),
    ("question_mark", "help", True),
    ("q", "quit", True),
)

#: Arrows: pan (watch), steer the target (evade), move the robot (race), the cursor (edit).
ARROWS: dict[str, Cell] = {"up": (0, 1), "down": (0, -1), "left": (-1, 0), "right": (1, 0)}
#: Keys that move the player's robot in a race: the numpad's layout (digits with Num Lock,
#: Home/PgUp/End/PgDn without it). 5 stays (the "wait" action).
NUMPAD: dict[str, Cell] = {
    "7": (-1, 1), "8": (0, 1), "9": (1, 1), "4": (-1, 0), "6": (1, 0),
    "1": (-1, -1), "2": (0, -1), "3": (1, -1),
    "home": (-1, 1), "pageup": (1, 1), "end": (-1, -1), "pagedown": (1, -1),
}


def binding_action(action: str) -> str:
    """The Textual action a key runs: the app's own method, or a mode's action by id."""
    return action if ACTIONS[action].app else f"act('{action}')"


def bindings() -> list[Binding]:
    found = [Binding(keys, binding_action(action), ACTIONS[action].short or ACTIONS[action].help,
                     show=show, tooltip=ACTIONS[action].help)
             for keys, action, show in KEYS]
    found += [Binding(key, f"arrow({dx}, {dy})", "", show=False)
              for key, (dx, dy) in ARROWS.items()]
    found += [Binding(key, f"act('move', ({dx}, {dy}))", "", show=False)
              for key, (dx, dy) in NUMPAD.items()]
    return found


def key_display(key: str) -> str:
    """A key as a person types it ("[", "?", "ctrl+s", "shift+left"), not Textual's name for
    it (``left_square_bracket``) nor its footer shorthand (``^s``)."""
    *modifiers, name = key.split("+")
    shown = name if name in KEY_DISPLAY_ALIASES else format_key(name)  # "backspace", not "⌫"
    return "+".join([*modifiers, shown.lower() if len(shown) > 1 else shown])


def key_rows() -> list[tuple[str, str, str]]:
    """(keys, what they do, the modes they work in) of every key, as the help shows them."""
    rows = []
    for keys, action, _show in KEYS:
        found = ACTIONS[action]
        modes = "always" if set(found.modes) >= set(MODES) - {"lesson"} else ", ".join(
            mode for mode in MODES if mode in found.modes and mode != "lesson")
        shown = ", ".join(f"`{key_display(key)}`" for key in keys.split(","))
        rows.append((shown, found.help, modes))
    return rows


def key_markdown() -> str:
    """docs/tui.md's key list (``python -m tui.keys`` prints it; a test checks the file)."""
    lines = ["| key | action | when |", "|---|---|---|"]
    lines += [f"| {keys} | {text} | {modes} |" for keys, text, modes in key_rows()]
    return "\n".join(lines) + "\n"


def help_markdown() -> str:
    """The key reference, from the key table so it cannot drift from it."""
    lines = ["# Intercept", "",
             "A robot replans its search before every move to catch a moving target.",
             "Shift+arrows or the mouse wheel pan, right-drag pans, `+`/`-` zoom, "
             "`0` fits the map, `f` follows the robot. Ctrl+P opens the command palette.", "",
             "| key | action | when |", "|---|---|---|"]
    lines += [f"| {keys} | {text} | {modes} |" for keys, text, modes in key_rows()]
    lines += ["", "Arrows: pan (watch), steer the target (evade), move the robot (race), "
              "move the cursor (edit). In a race 1-9 move like the numpad (5 stays); in evade "
              "5 waits.",
              "In edit mode a click toggles a wall and a drag paints (or erases) a line; "
              "dragging the robot or the target moves it."]
    return "\n".join(lines)


if __name__ == "__main__":
    print(key_markdown(), end="")
