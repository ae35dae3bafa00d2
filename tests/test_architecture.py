"""The dependency rules of ARCHITECTURE.md, checked."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize(
    ("modules", "forbidden"),
    [
        # The core and the engine load no UI library.
        ("planners.registry, planners.maps.files, planners.maps.scenario, planners.to_course, "
         "planners.from_course, game.engine.episode, game.engine.overlay, game.engine.layers, "
         "game.engine.editor, game.engine.session, game.engine.playback, game.engine.scores",
         ("pygame", "textual", "rich")),
        # The terminal app never loads pygame or the desktop game.
        ("tui.app", ("pygame", "game.desktop")),
        # The pure parts of the desktop front end load without pygame, so they test alone.
        ("game.desktop.viewport", ("pygame",)),
    ],
)
def test_importing_loads_nothing_forbidden(modules: str, forbidden: tuple[str, ...]) -> None:
    code = (
        f"import sys, {modules}\n"
        "import planners.registry; planners.registry.planner_names()\n"
        f"bad = sorted(m for m in sys.modules if m.startswith({forbidden!r}))\n"
        "print(','.join(bad))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            cwd=ROOT, check=True)
    assert result.stdout.strip() == ""


def imports_of(package: str) -> set[tuple[str, str]]:
    """(file, imported module) for every import statement under ``package``."""
    found = set()
    for path in (ROOT / package).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {(str(path.relative_to(ROOT)), a.name) for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module:
                found.add((str(path.relative_to(ROOT)), node.module))
    return found


def top(module: str) -> str:
    return module.split(".")[0]


def test_planners_import_no_front_end():
    bad = {(f, m) for f, m in imports_of("planners")
           if top(m) in ("game", "tui", "intercept", "pygame", "textual", "rich")}
    assert not bad


def test_imports_go_one_way_in_planners():
    """The registry finds the planners by name; planners never import the registry (only the
    two built on top of it do: the course-function adapter, and the de-sized planner, which
    finds its inner planner by name)."""
    on_top = {"planners/to_course.py", "planners/desized.py"}
    assert not {(f, m) for f, m in imports_of("planners")
                if m == "planners.registry" and f not in on_top}
    registry = {m for f, m in imports_of("planners") if f == "planners/registry.py"}
    assert registry <= {"__future__", "contextlib", "importlib", "importlib.util", "inspect",
                        "dataclasses", "sys",
                        "importlib.metadata", "math", "pathlib", "typing", "planners.errors",
                        "planners.code_spec", "planners.plugin_files",
                        "planners.protocol", "planners.from_course", "planners.maps.grid",
                        "planners.kernel_warm_up"}


def test_game_and_tui_never_import_each_other():
    assert not {(f, m) for f, m in imports_of("game") if top(m) == "tui"}
    assert not {(f, m) for f, m in imports_of("tui")
                if m.startswith("game.desktop") or top(m) == "pygame"}


def test_the_command_line_is_the_only_top_layer():
    """game/ and tui/ never import intercept/ and parse no command line."""
    for package in ("game", "tui"):
        assert not {(f, m) for f, m in imports_of(package) if top(m) in ("intercept", "argparse")}


def test_engine_modules_import_no_pygame():
    engine = {(f, m) for f, m in imports_of("game") if f.startswith("game/engine")}
    assert not {(f, m) for f, m in engine if top(m) == "pygame"}


def test_planning_on_a_small_map_never_loads_numba():
    """Loading numba costs over a second in a fresh process: on maps of under 10,000 cells every
    planner that has compiled kernels, and the flee target, plan in Python instead."""
    code = (
        "import sys\n"
        "import numpy as np\n"
        "from planners.maps.grid import Grid\n"
        "from planners.targets import Flee\n"
        "from planners.to_course import course_planner\n"
        "envmap = (np.random.default_rng(4).random((96, 96)) < 0.25).astype(float)\n"
        "envmap[0, 0] = envmap[95, 95] = 0\n"
        "for name in ('chase', 'desized', 'interceptor', 'astar', 'dijkstra', 'oracle'):\n"
        "    planner = course_planner(name)\n"
        "    robot, target = np.array([0, 0]), np.array([95, 95])\n"
        "    for _ in range(3):\n"
        "        robot = planner(envmap, robot, target)\n"
        "rng = np.random.default_rng(0)\n"
        "Flee().next_cell(Grid(envmap != 0), (95, 95), (0, 0), rng)\n"
        "print(','.join(sorted(m for m in sys.modules if m.split('.')[0] in "
        "('numba', 'llvmlite'))))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            cwd=ROOT, check=True)
    assert result.stdout.strip() == ""
