"""The first move of every built-in planner in a fresh process: what a student's first call of
``course_planner(NAME)`` costs (imports, loading compiled kernels from numba's cache, reset).

    PYTHONPATH=. python benchmarks/first_call.py [--maps map0,map5,map3] [--planners a,b]
        [--installed VENV/bin/python]

Each (planner, map) runs in a new Python process that has imported nothing of the project:
"import" is importing the registry and creating the planner, "reset" the planner's reset on the
map (a large map's kernels load here), "first" the first call, "second" the next one; the
last column says whether the process loaded numba. The map is read before the clock starts. Run
it twice: the first run after a change fills numba's cache. With --installed the processes run
that interpreter, outside the clone, with no PYTHONPATH: a copy installed with ``pip install .``
(numba keeps its cache beside the installed package, or in the user's cache folder where that
is not writable).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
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


def measure(planner: str, scene: str, installed: str | None) -> list:
    robot, target = SCENES[scene]
    path = ROOT.parent / "shared" / "maps" / "ece276b" / f"{scene}.txt.gz"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    python, where = (installed, Path(tempfile.gettempdir())) if installed else (
        sys.executable, ROOT)
    if not installed:
        env["PYTHONPATH"] = str(ROOT)
    out = subprocess.run([python, "-c", _CHILD, str(path), planner, json.dumps(robot),
                          json.dumps(target)], capture_output=True, text=True, check=True,
                         cwd=where, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    from planners.registry import BUILTIN

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", default="map0,map5,map3")
    parser.add_argument("--planners", default=",".join(BUILTIN))
    parser.add_argument("--installed", metavar="PYTHON",
                        help="the interpreter of a venv where the project is installed")
    args = parser.parse_args()
    scenes = args.maps.split(",")
    print("| planner | " + " | ".join(f"{s}: import / reset / first / second ms, numba"
                                        for s in scenes) + " |")
    print("|---|" + "---|" * len(scenes))
    for planner in args.planners.split(","):
        cells = []
        for scene in scenes:
            *ms, numba = measure(planner, scene, args.installed)
            cells.append(" / ".join(f"{value:.0f}" if value >= 1 else f"{value:.2f}"
                                    for value in ms) + (", yes" if numba else ", no"))
        print(f"| {planner} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
