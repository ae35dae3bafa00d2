"""What grading a class costs: a generated class on random scenes with the course clock.

    PYTHONPATH=. python benchmarks/grade_class.py [--students 100] [--scenes 20] [--workers 2]

Writes a class of generated submissions into a temporary folder (half good, a few slow ones
that take over 2 s on their first move, faulty ones that raise, answer non-cells, cannot be
loaded, and hostile ones that hang, eat memory, exit, fork or write files), grades it with
``intercept grade --suite random`` on a local Dask cluster, and prints the wall time, the
episodes per second, the peak memory of the whole process tree (grader, cluster, episodes,
planners; sampled every 0.2 s) and the mean episode time inside the child process.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.data.grade_class import GOOD, HOSTILE, lingering_fork  # noqa: E402

CHASE = '''
from collections import deque
import numpy as np

def robotplanner(envmap, robotpos, targetpos):
    """A breadth-first chase: one step along a shortest path to the target's cell."""
    width, height = envmap.shape
    start, goal = tuple(int(v) for v in robotpos), tuple(int(v) for v in targetpos)
    parent = {start: None}
    queue = deque([start])
    while queue:
        cell = queue.popleft()
        if max(abs(cell[0] - goal[0]), abs(cell[1] - goal[1])) <= 1:
            break
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                nxt = (cell[0] + dx, cell[1] + dy)
                if (0 <= nxt[0] < width and 0 <= nxt[1] < height and nxt not in parent
                        and envmap[nxt] == 0):
                    parent[nxt] = cell
                    queue.append(nxt)
    while parent.get(cell) not in (None, start):
        cell = parent[cell]
    return np.array(cell if cell != start else start)
'''

SLOW_FIRST_MOVE = "import time\n_first = [True]\n" + CHASE.replace(
    '    """A breadth-first chase', '    if _first[0]:\n        _first[0] = False\n'
    '        time.sleep(2.05)\n    """A breadth-first chase', 1)

FAULTY = {
    "raises": GOOD.replace("    return best", "    raise ValueError('off by one')"),
    "none": "def robotplanner(envmap, robotpos, targetpos):\n    return None\n",
    "float": "def robotplanner(envmap, robotpos, targetpos):\n    return robotpos * 1.0\n",
    "triple": "def robotplanner(envmap, robotpos, targetpos):\n    return (0, 0, 0)\n",
    "named": GOOD.replace("def robotplanner", "def plan_robot"),
    "extra": GOOD.replace("targetpos):", "targetpos, algo):", 1),
    "needs": "import not_installed_pkg\n" + GOOD,
    "teleports": "def robotplanner(envmap, robotpos, targetpos):\n    return targetpos\n",
}
HOSTILE_MIX = ("hang", "memory_bomb", "memory_bomb", "exits", "exits", "hard_exit",
               "hard_exit", "writes_elsewhere", "reads_scenes")


def write_class(folder: Path, students: int) -> dict[str, int]:
    """``students`` submissions: 50 % good, 6 % slow, 30 % faulty, the rest hostile."""
    kinds = {"good": students // 2, "slow": max(1, students * 6 // 100),
             "faulty": students * 30 // 100}
    kinds["hostile"] = students - sum(kinds.values())
    folder.mkdir()
    number = 0
    for kind, count in kinds.items():
        for index in range(count):
            if kind == "good":
                text = CHASE if index % 2 else GOOD
            elif kind == "slow":
                text = SLOW_FIRST_MOVE
            elif kind == "faulty":
                text = list(FAULTY.values())[index % len(FAULTY)]
            elif index < 2:
                text = lingering_fork(folder.parent / f"fork{index}.pid")
            else:
                text = HOSTILE[HOSTILE_MIX[index % len(HOSTILE_MIX)]]
            (folder / f"s{number:03d}_{kind}.py").write_text(text + f"\n# student {number}\n")
            number += 1
    return kinds


def tree_rss_mb(process: psutil.Process) -> float:
    total = 0
    for member in [process, *process.children(recursive=True)]:
        try:
            total += member.memory_info().rss
        except psutil.Error:
            pass
    return total / 2**20


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--students", type=int, default=100)
    parser.add_argument("--scenes", type=int, default=20)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--size", default="32x32")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as temporary:
        root = Path(temporary)
        kinds = write_class(root / "class", args.students)
        command = [sys.executable, "-m", "intercept", "grade", str(root / "class"),
                   "--suite", "random", "--count", str(args.scenes), "--size", args.size,
                   "--seed", "7", "--out", str(root / "out"), "--workers", str(args.workers),
                   "--move-seconds", "3", "--episode-seconds", "120", "--memory-limit", "1024",
                   "--quiet"]
        started = time.monotonic()
        grader = psutil.Popen(command, cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)))
        peak = 0.0
        while grader.poll() is None:
            peak = max(peak, tree_rss_mb(grader))
            time.sleep(0.2)
        wall = time.monotonic() - started
        rows = [json.loads(line) for line in (root / "out" / "results.jsonl").open()]
    episodes = len(rows)
    inside = sum(row.get("seconds", 0.0) for row in rows) / max(episodes, 1)
    caught = sum(1 for row in rows if row["caught"])
    print(f"class: {kinds}; {args.scenes} random {args.size} scenes; {args.workers} workers")
    print(f"exit status {grader.returncode}; {episodes} episodes ({caught} caught) in "
          f"{wall:.1f} s: {episodes / wall:.2f} episodes/s; "
          f"{wall * args.workers / max(episodes, 1):.2f} worker-seconds per episode; "
          f"mean time inside an episode {inside:.3f} s; peak memory of the process tree "
          f"{peak:.0f} MB")


if __name__ == "__main__":
    main()
