"""Frame time of the desktop view on the 5000 x 5000 course map while a planner runs.

Not a test (timings depend on the machine). Runs headless:

    SDL_VIDEODRIVER=dummy PYTHONPATH=. python benchmarks/frame_time.py [--frames 120]

For each view (whole map, zoomed in on the robot) it plays the Watch mode with the overlay on
and reports the time of whole frames (planner stepping + drawing) and of drawing alone.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import pygame  # noqa: E402

from game.desktop.app import WINDOW_SIZE, App  # noqa: E402
from game.desktop.modes.watch import WatchMode  # noqa: E402
from game.engine.scores import ScoreBook  # noqa: E402
from game.engine.session import Session  # noqa: E402
from game.engine.speeds import SPEEDS, Speed  # noqa: E402
from planners.maps.files import read_map  # noqa: E402
from planners.maps.grid import Grid  # noqa: E402
from planners.maps.scenario import Scenario  # noqa: E402
from planners.maps.world import World  # noqa: E402

MAP7 = Path(__file__).resolve().parents[2] / "shared" / "maps" / "ece276b" / "map7.txt.gz"
FRAME_MS = 16


def figures(samples: list[float]) -> str:
    ordered = sorted(samples)
    p95 = ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))]
    return (f"mean {statistics.fmean(samples):6.2f} ms   p95 {p95:6.2f} ms   "
            f"max {max(samples):6.2f} ms")


def measure(app: App, frames: int) -> dict[str, list[float]]:
    """Per frame: wall time of the whole frame and of drawing, and the CPU time of drawing on
    the window's thread alone (on a shared machine the wall time also counts waiting for a
    core, and the process's CPU time would count the search's worker thread too)."""
    figures: dict[str, list[float]] = {"whole frame": [], "drawing": [], "drawing, CPU": []}
    for _ in range(frames):
        started = time.perf_counter()
        app.mode.update(FRAME_MS)
        stepped, cpu = time.perf_counter(), time.thread_time()
        app.draw()
        pygame.display.flip()
        done = time.perf_counter()
        figures["whole frame"].append((done - started) * 1000)
        figures["drawing"].append((done - stepped) * 1000)
        figures["drawing, CPU"].append((time.thread_time() - cpu) * 1000)
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", type=Path, default=MAP7)
    parser.add_argument("--robot", default="1,1")  # the scene table says 0,0: on the border wall
    parser.add_argument("--target", default="4998,4998")
    parser.add_argument("--planner", default="limited-astar")
    parser.add_argument("--speed", type=float, default=5000, help="search events per second")
    parser.add_argument("--frames", type=int, default=120)
    args = parser.parse_args()

    started = time.perf_counter()
    grid = Grid(read_map(args.map))
    print(f"read {args.map.name} ({grid.width}x{grid.height}) in "
          f"{time.perf_counter() - started:.2f} s")
    robot = tuple(int(v) for v in args.robot.split(","))
    target = tuple(int(v) for v in args.target.split(","))
    scenario = Scenario(World(grid, robot, target), planner=args.planner)
    pygame.display.init()
    screen = pygame.display.set_mode(WINDOW_SIZE)
    scores = ScoreBook(Path(tempfile.mkdtemp()) / "scores.json")  # not the user's records
    session = Session(scenario, scores, time_limit=None)
    app = App(session, screen)
    watch = app.mode
    assert isinstance(watch, WatchMode)
    watch.playback.speed = SPEEDS.index(Speed(args.speed, "event"))
    watch.playback.toggle_play()
    print(f"{pygame.version.ver} (SDL {'.'.join(map(str, pygame.get_sdl_version()))})")
    print(f"window {WINDOW_SIZE[0]}x{WINDOW_SIZE[1]}, planner {args.planner}, "
          f"{args.speed:g} search events/s, {args.frames} frames per view")
    views = {
        "whole map (zoomed out)": lambda: app.view.fit(),
        "zoomed in, 16 px per cell": lambda: (setattr(app.view, "zoom", 16.0),
                                              app.view.centre_on(watch.episode.robot)),
    }
    for name, arrange in views.items():
        arrange()
        started = time.perf_counter()
        app.draw()  # twice: the renderer counts the blocks once a grid settles
        app.draw()
        print(f"{name}: first frames {(time.perf_counter() - started) * 1000:.0f} ms")
        measured = measure(app, args.frames)
        sizes = watch.playback.overlay.sizes()
        print(f"  block step {app.view.window()[4]}, after {watch.episode.moves} moves, "
              f"OPEN {sizes['open']} EXPANDED {sizes['expanded']} OUTER {sizes['outer']}")
        for label, samples in measured.items():
            print(f"  {label + ':':18} {figures(samples)}")
    pygame.quit()


if __name__ == "__main__":
    main()
