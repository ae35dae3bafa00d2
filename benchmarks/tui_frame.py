"""How long the terminal app's grid view takes to draw one frame of a huge map.

Not a test: run ``PYTHONPATH=. python benchmarks/tui_frame.py [MAP]``. It times the pure path the
widget uses (scene + viewport -> paint indices -> Strips) for a 200x60 view of map7 (5000x5000)
at zoom 1 following the robot, zoomed out by 8, and zoomed out to the whole map; once with the
paper's planner (n = 300) and once in the middle of a plain A* search with a large EXPANDED set.
The robot starts at (1, 1), as when the README's figures were measured (the scene table's
(0, 0), on map7's border wall, plays too).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from game.engine.episode import Episode
from game.engine.pyramid import BlockCounts
from game.engine.stepper import Stepper
from planners.maps.files import read_map
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import create_planner
from planners.targets import create_policy
from tui.render import TerminalScene, render_scene
from tui.viewport import Viewport

MAP7 = Path(__file__).resolve().parents[2] / "shared" / "maps" / "ece276b" / "map7.txt.gz"


def stepper_on(grid: Grid, planner: str, **params: int) -> Stepper:
    """A stepper as the app builds it."""
    episode = Episode(World(grid, (1, 1), (4998, 4998)), create_planner(planner, **params),
                      create_policy("minimax"))
    return Stepper(episode)


def time_frames(stepper: Stepper, view: Viewport, repeats: int,
                counts: BlockCounts) -> list[float]:
    """Milliseconds per frame, a few search events apart as while playing (the blocked counts
    per block are kept across frames, as the grid widget keeps them)."""
    episode = stepper.episode
    times = []
    for _ in range(repeats):
        stepper.step_events(50)
        scene = TerminalScene(episode.world.grid, episode.robot, episode.target, stepper.overlay,
                      episode.trail("robot"), episode.trail("target"))
        started = time.perf_counter()
        render_scene(scene, view, counts=counts)
        times.append((time.perf_counter() - started) * 1000.0)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("map", nargs="?", type=Path, default=MAP7)
    parser.add_argument("--size", default="200x60", help="view size in characters, COLSxROWS")
    parser.add_argument("--repeats", type=int, default=30)
    args = parser.parse_args()
    cols, rows = (int(v) for v in args.size.split("x"))

    started = time.perf_counter()
    grid = Grid(read_map(args.map))
    print(f"loaded {args.map.name} {grid.width}x{grid.height} in "
          f"{time.perf_counter() - started:.1f} s")
    counts = BlockCounts(grid.blocked)
    paper = stepper_on(grid, "limited-astar", n=300)
    for _ in range(20):
        paper.step_move()
    astar = stepper_on(grid, "astar")
    astar.step_events(200_000)
    for name, stepper in (("limited-astar n=300", paper), ("astar mid-search", astar)):
        sizes = stepper.overlay.sizes()
        print(f"{name}: {sizes['expanded']} expanded, {sizes['open']} open")
        for label, zoom in (("zoom 1, following the robot", 1), ("zoom 8", 8), ("whole map", 0)):
            view = Viewport(cols, rows)
            view.set_zoom(zoom or view.fit_zoom(grid.width, grid.height), stepper.episode.robot)
            if zoom == 0:
                view.origin = (0, 0)
            times = time_frames(stepper, view, args.repeats, counts)
            print(f"  {cols}x{rows} {label:28s} (zoom {view.zoom:2d}): median "
                  f"{statistics.median(times):6.2f} ms, max {max(times):6.2f} ms "
                  f"over {args.repeats} frames")


if __name__ == "__main__":
    main()
