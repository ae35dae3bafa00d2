"""What both legends list and what the search figures are called, the same in both front ends.

A legend lists only what is drawn: the world always, the trails in an episode, and a search's
layers once the planner's events have drawn them (``SearchOverlay.seen``), in one fixed order
with the paper's sets first: OPEN, EXPANDED, OUTER, the chosen node, the path. A front end
draws each entry's swatch from its key (a :class:`Layer`, or one of the marks below) and its
text as given.
"""

from __future__ import annotations

from typing import NamedTuple

from game.engine.layers import Layer
from game.engine.overlay import SearchOverlay
from game.engine.palette import palette
from game.engine.scene import Scene
from planners.events import (
    CoarseMap,
    CoarsePath,
    FrontierChosen,
    HeuristicUpdated,
    InterceptionPlanned,
    NodeExpanded,
    NodeOpened,
    OuterAdded,
    PathPlanned,
    TargetPredicted,
)

#: Legend keys that are not layers: the x over EXPANDED cells, the heat scale of learned h,
#: the planner's route after a race, the cells a lesson points at, and the shades of walls
#: zoomed out (a block drawn fainter the fewer of its cells are walls).
CROSS, HEAT, ROUTE, HIGHLIGHT, SHADE = "cross", "heat", "route", "highlight", "shade"

#: What the set sizes beside a planner's count of its work are: cells on the map, each drawn
#: once however often it was searched.
DRAWN = "cells drawn"
#: Said where OPEN/EXPANDED stay empty because the planner emits no search events (a
#: course-style ``robotplanner`` function), so empty sets are not read as "nothing searched".
NO_SEARCH = "this planner reports no search"

#: The layer each kind of event draws.
DRAWS: dict[type, Layer] = {
    NodeOpened: Layer.OPEN, NodeExpanded: Layer.EXPANDED, OuterAdded: Layer.OUTER,
    FrontierChosen: Layer.FRONTIER, PathPlanned: Layer.PATH,
    CoarseMap: Layer.COARSE_BLOCKED, CoarsePath: Layer.COARSE_PATH,
    TargetPredicted: Layer.PREDICTED, InterceptionPlanned: Layer.INTERCEPTION,
}
#: The legend's order: the paper's sets, other planners' layers, then the world.
ORDER = (
    Layer.OPEN, Layer.EXPANDED, Layer.OUTER, Layer.FRONTIER, Layer.PATH,
    Layer.COARSE_BLOCKED, Layer.COARSE_PATH, Layer.PREDICTED, Layer.INTERCEPTION,
    Layer.ROBOT, Layer.TARGET, Layer.ROBOT_TRAIL, Layer.TARGET_TRAIL, Layer.OBSTACLE, Layer.FREE,
)
_WORLD = {Layer.ROBOT, Layer.TARGET, Layer.OBSTACLE, Layer.FREE}
_TRAILS = {Layer.ROBOT_TRAIL, Layer.TARGET_TRAIL}
_SEARCH_SETS = (NodeOpened, NodeExpanded, OuterAdded)


class Entry(NamedTuple):
    """One legend row: what its swatch shows (a layer or a mark key) and its text."""

    key: Layer | str
    text: str


def drawn_layers(scene: Scene) -> set[Layer]:
    """The layers this scene's planner and mode draw."""
    seen = scene.overlay.seen if scene.overlay is not None else set()
    layers = _WORLD | {layer for kind, layer in DRAWS.items() if kind in seen}
    if scene.robot_trail or scene.target_trail:
        layers |= _TRAILS
    return layers


def legend_entries(scene: Scene, route: bool = False, highlights: bool = False,
                   shaded: bool = False) -> list[Entry]:
    """The legend of ``scene``: its drawn layers in :data:`ORDER` (the x under EXPANDED, the
    heat scale after the search's layers, the wall shades under the obstacles when the view is
    ``shaded``, zoomed out), then the race's route and a lesson's highlights when they are
    drawn."""
    look, words = palette().looks, palette().mark_words
    drawn = drawn_layers(scene)
    seen = scene.overlay.seen if scene.overlay is not None else set()
    entries: list[Entry] = []
    for layer in ORDER:
        if layer is Layer.ROBOT and HeuristicUpdated in seen:
            entries.append(Entry(HEAT, f"learned h, low to high ({words['heat_low']} to "
                                       f"{words['heat_high']})"))
        if layer in drawn:
            entries.append(Entry(layer, f"{look[layer].legend} ({look[layer].word})"))
        if layer is Layer.EXPANDED and layer in drawn:
            entries.append(Entry(CROSS, f"x: expanded, when zoomed in ({words['cross']})"))
        if layer is Layer.OBSTACLE and shaded:
            entries.append(Entry(SHADE, "zoomed out: shade = share of walls"))
    if route:
        entries.append(Entry(ROUTE, f"the planner's route after the race ({words['route']})"))
    if highlights:
        entries.append(Entry(HIGHLIGHT, f"a cell a lesson points at ({words['highlight']})"))
    return entries


def reports_no_search(overlay: SearchOverlay, planned: bool) -> bool:
    """True once a move was ``planned`` without a single OPEN, EXPANDED or OUTER event."""
    return planned and not any(kind in overlay.seen for kind in _SEARCH_SETS)


def counted(count: int, noun: str) -> str:
    """``count`` and ``noun``, plural unless one: "1 state", "840438 states"."""
    return f"{count} {noun}" if count == 1 else f"{count} {noun}s"


def searched(count: int) -> str:
    """A planner's count of one move's work (A*'s expansions, the interceptor's joint states),
    named for what it counts: "840438 states searched"."""
    return f"{counted(count, 'state')} searched"
