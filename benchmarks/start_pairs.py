"""Time to draw seeded random start pairs (intercept.suites.pair_scenes, what `bench --suite
pairs` and `grade --suite pairs` do) on each course map, map loading excluded; map7 included
although the pairs suite leaves it out, as the largest map.
Usage: python benchmarks/start_pairs.py [--per-map 2] [--seed 1]"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
COURSE = ROOT.parent / "shared" / "maps" / "ece276b"

from intercept.suites import _grid, pair_scenes  # noqa: E402
from planners.distances import warm_up  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-map", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    warm_up()  # the compiled search's load is not the draw's
    print("| map | size | pairs | s |")
    print("|---|---|---|---|")
    for path in sorted(COURSE.glob("map*.txt.gz")):
        grid = _grid(path)
        started = time.perf_counter()
        scenes = pair_scenes([path], args.per_map, args.seed, 0, (0, 0), 0.0)
        took = time.perf_counter() - started
        print(f"| {path.name} | {grid.width}x{grid.height} | {len(scenes)} | {took:.2f} |",
              flush=True)


if __name__ == "__main__":
    main()
