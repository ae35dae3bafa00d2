"""The first move of every built-in planner in a fresh process: what a student's first call of
``course_planner(NAME)`` costs (imports, loading compiled kernels from numba's cache, reset).

    PYTHONPATH=. python benchmarks/first_call.py [--maps map0,map5,map3] [--planners a,b]

Each (planner, map) runs in a new Python process that has imported nothing of the project:
"import" is importing the registry and creating the planner, "reset" the planner's reset on the
map (a large map's kernels load here), "first" the first call, "second" the next one; the
last column says whether the process loaded numba. The map is read before the clock starts. Run
it twice: the first run after a change fills numba's cache.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENES = {"map0": ((0, 2), (5, 3)), "map5": ((0, 0), (29, 59)), "map3": ((249, 249), (399, 399))}

_CHILD = """
import json, sys, time
from planners.maps.files import read_map
from planners.maps.grid import Grid
grid = Grid(read_map(sys.argv[1]))
robot, target = tuple(json.loads(sys.argv[3])), tuple(json.loads(sys.argv[4]))
marks = [time.perf_counter()]
from planners.registry import create_planner
planner = create_planner(sys.argv[2])
marks.append(time.perf_counter())
planner.reset(grid, robot, target)
marks.append(time.perf_counter())
move = planner.next_move(robot, target)
marks.append(time.perf_counter())
planner.next_move(move, target)
marks.append(time.perf_counter())
print(json.dumps([1000 * (b - a) for a, b in zip(marks, marks[1:])] + ["numba" in sys.modules]))
"""


def measure(planner: str, scene: str) -> list[float]:
    robot, target = SCENES[scene]
    path = ROOT.parent / "shared" / "maps" / "ece276b" / f"{scene}.txt.gz"
    out = subprocess.run([sys.executable, "-c", _CHILD, str(path), planner, json.dumps(robot),
                          json.dumps(target)], capture_output=True, text=True, check=True,
                         cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    from planners.registry import BUILTIN

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", default="map0,map5,map3")
    parser.add_argument("--planners", default=",".join(BUILTIN))
    args = parser.parse_args()
    scenes = args.maps.split(",")
    print("| planner | " + " | ".join(f"{s}: import / reset / first / second ms, numba"
                                        for s in scenes) + " |")
    print("|---|" + "---|" * len(scenes))
    for planner in args.planners.split(","):
        cells = []
        for scene in scenes:
            *ms, numba = measure(planner, scene)
            cells.append(" / ".join(f"{value:.0f}" if value >= 1 else f"{value:.2f}"
                                    for value in ms) + (", yes" if numba else ", no"))
        print(f"| {planner} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
