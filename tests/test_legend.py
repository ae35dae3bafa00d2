"""The legend lists the layers the planner's own events draw, in one order, paper's sets first."""

from __future__ import annotations

import pytest

from game.engine.layers import Layer
from game.engine.legend import (
    CROSS,
    HEAT,
    HIGHLIGHT,
    ORDER,
    ROUTE,
    SHADE,
    legend_entries,
    reports_no_search,
)
from game.engine.overlay import SearchOverlay
from game.engine.scene import Scene
from planners.from_course import course_function_planner
from planners.maps.builtin import builtin_scenario
from planners.registry import create_planner

PAPER = [Layer.OPEN, Layer.EXPANDED, CROSS, Layer.OUTER, Layer.FRONTIER, Layer.PATH]
WORLD = [Layer.ROBOT, Layer.TARGET, Layer.ROBOT_TRAIL, Layer.TARGET_TRAIL, Layer.OBSTACLE,
         Layer.FREE]


def _searched(planner) -> Scene:
    world = builtin_scenario().world
    planner.reset(world.grid, world.robot, world.target)
    search = planner.search(world.robot, world.target, record=True)
    search.run()
    overlay = SearchOverlay()
    for event in search.take_events():
        overlay.apply(event)
    return Scene(world.grid, world.robot, world.target, overlay, [world.robot], [world.target])


@pytest.mark.parametrize(("name", "params", "expected"), [
    ("limited-astar", {"n": 10}, PAPER + WORLD),
    ("astar", {}, [Layer.OPEN, Layer.EXPANDED, CROSS, Layer.FRONTIER, Layer.PATH] + WORLD),
    ("rtaa", {"n": 10}, [Layer.OPEN, Layer.EXPANDED, CROSS, Layer.FRONTIER, Layer.PATH, HEAT]
     + WORLD),
    ("desized", {"m": 4}, [Layer.OPEN, Layer.EXPANDED, CROSS, Layer.FRONTIER, Layer.PATH,
                           Layer.COARSE_BLOCKED, Layer.COARSE_PATH] + WORLD),
    ("interceptor", {}, [Layer.OPEN, Layer.EXPANDED, CROSS, Layer.FRONTIER, Layer.PATH,
                         Layer.PREDICTED, Layer.INTERCEPTION] + WORLD),
])
def test_each_planner_lists_what_its_events_draw(name, params, expected):
    keys = [entry.key for entry in legend_entries(_searched(create_planner(name, **params)))]
    assert keys == expected


def test_the_order_is_fixed_with_the_papers_sets_first():
    assert list(ORDER[:5]) == [Layer.OPEN, Layer.EXPANDED, Layer.OUTER, Layer.FRONTIER,
                               Layer.PATH]
    assert sorted(ORDER) == list(Layer)


def test_the_edit_view_lists_the_world_only_and_a_race_or_lesson_adds_its_marks():
    world = builtin_scenario().world
    scene = Scene(world.grid, world.robot, world.target)
    assert [e.key for e in legend_entries(scene)] == [Layer.ROBOT, Layer.TARGET,
                                                      Layer.OBSTACLE, Layer.FREE]
    keys = [e.key for e in legend_entries(scene, route=True, highlights=True)]
    assert keys[-2:] == [ROUTE, HIGHLIGHT]


def test_a_course_function_reports_no_search():
    planner = course_function_planner(lambda envmap, robot, target: robot, "stay")()
    scene = _searched(planner)
    assert reports_no_search(scene.overlay, planned=True)
    assert not reports_no_search(scene.overlay, planned=False)
    assert [e.key for e in legend_entries(scene)] == WORLD
    assert not reports_no_search(_searched(create_planner("astar")).overlay, planned=True)


def test_a_cleared_overlay_forgets_what_was_drawn():
    overlay = _searched(create_planner("astar")).overlay
    overlay.clear_search()  # the next move's search starts: the planner still draws these
    assert overlay.seen
    overlay.clear()  # a restart
    assert not overlay.seen


def test_counts_are_named_for_what_they_count():
    from game.engine.legend import counted, searched

    assert searched(1) == "1 state searched" and searched(840438) == "840438 states searched"
    assert counted(1, "cell") == "1 cell" and counted(0, "cell") == "0 cells"


def test_zoomed_out_the_wall_shades_are_explained_under_the_obstacles():
    world = builtin_scenario().world
    scene = Scene(world.grid, world.robot, world.target, None, [], [])
    plain = [entry.key for entry in legend_entries(scene)]
    shaded = [entry.key for entry in legend_entries(scene, shaded=True)]
    assert SHADE not in plain
    at = shaded.index(Layer.OBSTACLE)
    assert shaded[:at + 1] + shaded[at + 2:] == plain and shaded[at + 1] == SHADE
