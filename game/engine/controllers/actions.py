"""The one table of what a user can ask for: an id, what it does, and the modes it applies in.

Both front ends map their keys, mouse and widgets to these ids and hand them to the active
mode's controller (:meth:`Controller.handle`); their help screens, footers, command palette
and key lists (docs/desktop.md, docs/tui.md) are written from this table, so a key never
means something else than its help says.
"""

from __future__ import annotations

from dataclasses import dataclass

WATCH, EDIT, EVADE, RACE, LESSON = "watch", "edit", "evade", "race", "lesson"
MODES = (WATCH, EDIT, EVADE, RACE, LESSON)
#: The modes that play an episode.
PLAYING = frozenset({WATCH, EVADE, RACE, LESSON})
#: The modes that pace a planner's search (the player's modes play move by move).
PACED = frozenset({WATCH, LESSON})
EVERYWHERE = frozenset(MODES)
#: The modes a user switches between (a lesson is a window of its own).
SWITCHED = EVERYWHERE - {LESSON}


@dataclass(frozen=True)
class Action:
    id: str
    help: str
    modes: frozenset[str]
    #: Handled by the front end itself (the window, the view, files and pictures), not by a
    #: mode's controller.
    app: bool = False
    short: str = ""  # a footer's word for it ("": not in a footer)


def _table(*actions: Action) -> dict[str, Action]:
    return {action.id: action for action in actions}


ACTIONS: dict[str, Action] = _table(
    # watching a search (and a lesson's runs)
    Action("play", "play / pause", PACED, short="Play"),
    Action("step_event", "one search event", PACED, short="Event"),
    Action("step_move", "one whole move (the rest of its search shown at once)", PACED,
           short="Move"),
    Action("back", "back one move (its search drawn again)", PLAYING, short="Back"),
    Action("faster", "faster", PACED),
    Action("slower", "slower", PACED),
    Action("restart", "restart the episode (a lesson: replay the step)", PLAYING),
    Action("cancel", "stop the search being planned", PLAYING),
    Action("next_planner", "next planner", frozenset({WATCH})),
    Action("previous_planner", "previous planner", frozenset({WATCH})),
    Action("larger_n", "larger node limit n", frozenset({WATCH})),
    Action("smaller_n", "smaller node limit n", frozenset({WATCH})),
    Action("next_target", "next target policy (minimax, random, stationary, ...)",
           frozenset({WATCH})),
    Action("edit_planner", "choose the planner and edit its parameters", frozenset({WATCH})),
    Action("resume", "after a change of planner: go on from where the chase stood",
           frozenset({WATCH})),
    # the player's modes
    Action("move", "move your side one cell (the target: 4 ways; the robot: 8 ways)",
           frozenset({EVADE, RACE})),
    Action("wait", "stay put for one move", frozenset({EVADE, RACE})),
    # editing the world
    Action("undo", "undo", frozenset({EDIT})),
    Action("redo", "redo", frozenset({EDIT})),
    Action("save", "save the map or scenario", frozenset({EDIT})),
    Action("load", "load a map or scenario", frozenset({EDIT})),
    Action("resize", "resize the grid", frozenset({EDIT})),
    Action("bigger_brush", "bigger brush", frozenset({EDIT})),
    Action("smaller_brush", "smaller brush", frozenset({EDIT})),
    Action("denser", "more random obstacles", frozenset({EDIT})),
    Action("sparser", "fewer random obstacles", frozenset({EDIT})),
    Action("clear", "clear all obstacles", frozenset({EDIT})),
    Action("random", "random obstacles (a new seed each time)", frozenset({EDIT}), short="Random"),
    Action("maze", "generate a maze", frozenset({EDIT}), short="Maze"),
    Action("rooms", "generate rooms and doors", frozenset({EDIT}), short="Rooms"),
    Action("toggle_wall", "toggle the obstacle under the cursor", frozenset({EDIT}), short="Wall"),
    Action("place_robot", "put the robot at the cursor", frozenset({EDIT}), short="Robot"),
    Action("place_target", "put the target at the cursor", frozenset({EDIT}), short="Target"),
    # the lesson
    Action("next_step", "next step of the lesson", frozenset({LESSON})),
    Action("previous_step", "previous step of the lesson", frozenset({LESSON})),
    # the front end's own
    Action("help", "this help", EVERYWHERE, app=True, short="Help"),
    Action("quit", "quit (asks if edits are unsaved)", EVERYWHERE, app=True, short="Quit"),
    Action("mode_watch", "Watch mode", SWITCHED, app=True),
    Action("mode_edit", "Edit mode", SWITCHED, app=True, short="Edit"),
    Action("mode_evade", "Evade mode: you are the target", SWITCHED, app=True, short="Evade"),
    Action("mode_race", "Race mode: you are the robot", SWITCHED, app=True, short="Race"),
    Action("zoom_in", "zoom in", EVERYWHERE, app=True),
    Action("zoom_out", "zoom out", EVERYWHERE, app=True),
    Action("fit", "show the whole map", EVERYWHERE, app=True),
    Action("follow", "centre on the robot", EVERYWHERE, app=True),
    Action("export_png", "save a PNG of the map", EVERYWHERE, app=True),
    Action("export_gif", "save a GIF of the episode (trails)", PLAYING, app=True),
    Action("export_gif_searches", "save a GIF of the episode with each move's search",
           PLAYING, app=True),
    Action("theme", "dark / light theme", EVERYWHERE, app=True),
    Action("narration", "show / hide what the planner does", SWITCHED, app=True),
    Action("pan", "pan the map", EVERYWHERE, app=True),
    Action("next_mode", "next mode", SWITCHED, app=True),
    Action("command_palette", "command palette: find an action of the mode by what it does",
           EVERYWHERE, app=True),
)


def applies(action: str, mode: str) -> bool:
    """Whether ``action`` does something in ``mode``."""
    found = ACTIONS.get(action)
    return found is not None and mode in found.modes


def help_rows(keys: dict[str, str], mode: str | None = None) -> list[tuple[str, str]]:
    """(keys, help) of every action a front end has keys for (``keys``: action id to how
    the front end names its keys), in the table's order; only ``mode``'s when given."""
    return [(keys[action.id], action.help) for action in ACTIONS.values()
            if action.id in keys and (mode is None or mode in action.modes)]
