"""Render docs/screenshot-desktop.png: Watch mode mid-search on the course's map3.

    SDL_VIDEODRIVER=dummy PYTHONPATH=. python benchmarks/screenshot.py [OUT.png]

Headless: the window is drawn off-screen exactly as on a display.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import pygame  # noqa: E402

from game.desktop.app import WINDOW_SIZE, App  # noqa: E402
from game.desktop.modes.watch import WatchMode  # noqa: E402
from game.engine.scores import ScoreBook  # noqa: E402
from game.engine.session import Session  # noqa: E402
from planners.maps.files import read_map  # noqa: E402
from planners.maps.grid import Grid  # noqa: E402
from planners.maps.scenario import Scenario  # noqa: E402
from planners.maps.world import World  # noqa: E402

MAP3 = Path(__file__).resolve().parents[2] / "shared" / "maps" / "ece276b" / "map3.txt.gz"
MOVES_BEFORE = 120  # whole moves first: long trails, and the target near enough to frame both
OUTER_SHOWN = 40  # then into a search until OPEN, EXPANDED and OUTER all show


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("docs/screenshot-desktop.png")
    grid = Grid(read_map(MAP3))
    scenario = Scenario(World(grid, (249, 249), (399, 399)), map_path=MAP3,
                        planner_params={"n": 300})
    pygame.display.init()
    screen = pygame.display.set_mode(WINDOW_SIZE)
    app = App(Session(scenario, ScoreBook(Path(tempfile.mkdtemp()) / "scores.json")), screen)
    watch = app.mode
    assert isinstance(watch, WatchMode)
    for _ in range(MOVES_BEFORE):
        watch.action_step_move()
    overlay = watch.playback.overlay
    while (len(overlay.outer) < OUTER_SHOWN or not overlay.open) and not watch.episode.finished:
        watch.action_step_event()
    robot, target = watch.episode.robot, watch.episode.target
    app.view.zoom = 8.0
    app.view.centre_on(((robot[0] + target[0]) // 2, (robot[1] + target[1]) // 2))
    app.mouse = app.view.cell_centre(next(iter(overlay.expanded)))
    app.draw()
    out.parent.mkdir(parents=True, exist_ok=True)
    pygame.image.save(screen, str(out))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
