"""The dependency rules of ARCHITECTURE.md, checked."""

import ast
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_core_and_the_engine_load_no_ui_library():
    code = (
        "import sys, planners.registry, planners.maps.files, planners.maps.scenario, planners.to_course, planners.from_course\n"
        "import game.engine.episode, game.engine.overlay, game.engine.layers, game.engine.editor\n"
        "planners.registry.planner_names()\n"
        "loaded = sorted(m for m in ('pygame', 'textual', 'rich') if m in sys.modules)\n"
        "print(','.join(loaded))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            cwd=ROOT, check=True)
    assert result.stdout.strip() == ""


def imports_of(package: str) -> set[tuple[str, str]]:
    found = set()
    for path in (ROOT / package).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {(str(path.relative_to(ROOT)), a.name) for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module:
                found.add((str(path.relative_to(ROOT)), node.module))
    return found


def test_planners_import_no_front_end():
    bad = {(f, m) for f, m in imports_of("planners")
           if m.split(".")[0] in ("game", "tui", "intercept", "pygame", "textual", "rich")}
    assert not bad


def test_game_and_tui_never_import_each_other():
    assert not {(f, m) for f, m in imports_of("game") if m.split(".")[0] == "tui"}
    assert not {(f, m) for f, m in imports_of("tui")
                if m.startswith("game.desktop") or m.split(".")[0] == "pygame"}


def test_engine_modules_import_no_pygame():
    engine = {(f, m) for f, m in imports_of("game") if f.startswith("game/engine")}
    assert not {(f, m) for f, m in engine if m.split(".")[0] == "pygame"}
