"""Render the docs' screenshots of one scene, Watch mode mid-search on the course's map3:
docs/screenshot-desktop.png (the desktop game) and docs/screenshot-tui.svg (the terminal app).

    SDL_VIDEODRIVER=dummy PYTHONPATH=. python benchmarks/screenshot.py [desktop|tui|both] [OUT]

Headless: the window and the terminal are drawn off-screen exactly as on a display. Both are
driven through the watch controller's actions, as their keys are (M, then S).
"""

from __future__ import annotations

import asyncio
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

from game.engine.controllers.watch import WatchController  # noqa: E402
from game.engine.scores import ScoreBook  # noqa: E402
from planners.maps.files import read_map  # noqa: E402
from planners.maps.grid import Grid  # noqa: E402
from planners.maps.scenario import Scenario  # noqa: E402
from planners.maps.world import World  # noqa: E402

MAP3 = Path(__file__).resolve().parents[2] / "shared" / "maps" / "ece276b" / "map3.txt.gz"
MOVES_BEFORE = 120  # whole moves first: long trails, and the target near enough to frame both
OUTER_SHOWN = 40  # then into a search until OPEN, EXPANDED and OUTER all show
TERMINAL_SIZE = (150, 54)  # the grid then frames about the cells of the desktop's 8 px view
OUTPUTS = {"desktop": Path("docs/screenshot-desktop.png"), "tui": Path("docs/screenshot-tui.svg")}


def scenario() -> Scenario:
    return Scenario(World(Grid(read_map(MAP3)), (249, 249), (399, 399)), map_path=MAP3,
                    planner_params={"n": 300})


def mid_search(watch: WatchController) -> None:
    """Play the moves, then reveal a search until OPEN, EXPANDED and OUTER all show."""
    for _ in range(MOVES_BEFORE):
        watch.handle("step_move")
        watch.playback.wait()
    overlay = watch.playback.overlay
    while (len(overlay.outer) < OUTER_SHOWN or not overlay.open) and not watch.episode.finished:
        watch.handle("step_event")


def desktop(out: Path) -> None:
    import pygame

    from game.desktop.app import WINDOW_SIZE, App
    from game.desktop.modes.watch import WatchMode
    from game.engine.session import Session

    pygame.display.init()
    screen = pygame.display.set_mode(WINDOW_SIZE)
    app = App(Session(scenario(), ScoreBook(Path(tempfile.mkdtemp()) / "scores.json")), screen)
    watch = app.mode
    assert isinstance(watch, WatchMode)
    mid_search(watch.controller)
    robot, target = watch.episode.robot, watch.episode.target
    app.view.zoom = 8.0
    app.view.centre_on(((robot[0] + target[0]) // 2, (robot[1] + target[1]) // 2))
    app.mouse = app.view.cell_centre(next(iter(watch.playback.overlay.expanded)))
    app.draw()
    pygame.image.save(screen, str(out))


def terminal(out: Path) -> None:
    from game.engine.controllers.actions import WATCH
    from tui.app import InterceptApp
    from tui.grid_view import GridView

    app = InterceptApp(scenario(), scores=ScoreBook(Path(tempfile.mkdtemp()) / "scores.json"))

    async def run() -> None:
        async with app.run_test(size=TERMINAL_SIZE) as pilot:
            await pilot.pause()
            watch = app.controllers[WATCH]
            assert isinstance(watch, WatchController)
            mid_search(watch)
            app.refresh_view()
            robot, target = watch.episode.robot, watch.episode.target
            view = app.query_one(GridView)
            view.viewport.centre_on(((robot[0] + target[0]) // 2, (robot[1] + target[1]) // 2))
            view.action_pan(0, 0)  # stop following the robot, draw again
            await pilot.pause()
            app.save_screenshot(filename=out.name, path=str(out.parent))

    asyncio.run(run())


def main() -> None:
    which = sys.argv[1] if len(sys.argv) > 1 else "both"
    if which not in (*OUTPUTS, "both"):
        sys.exit(f"screenshot.py: say desktop, tui or both, not {which!r}")
    for name in OUTPUTS if which == "both" else (which,):
        out = Path(sys.argv[2]) if len(sys.argv) > 2 and which != "both" else OUTPUTS[name]
        out.parent.mkdir(parents=True, exist_ok=True)
        (desktop if name == "desktop" else terminal)(out)
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
