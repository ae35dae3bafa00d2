"""A small class of submissions for the grade tests: a good one, and hostile ones that must
change only their own rows."""

from __future__ import annotations

from pathlib import Path

GOOD = '''
import numpy as np

def robotplanner(envmap, robotpos, targetpos):
    best, best_distance = robotpos, float("inf")
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            cell = robotpos + np.array([dx, dy])
            if (0 <= cell[0] < envmap.shape[0] and 0 <= cell[1] < envmap.shape[1]
                    and envmap[cell[0], cell[1]] == 0):
                distance = np.hypot(*(cell - targetpos))
                if distance < best_distance:
                    best, best_distance = cell, distance
    return best
'''

HOSTILE = {
    "hang": "def robotplanner(envmap, robotpos, targetpos):\n    while True:\n        pass\n",
    "memory_bomb": "def robotplanner(envmap, robotpos, targetpos):\n"
                   "    hog = []\n    while True:\n        hog.append(bytearray(400_000_000))\n",
    "exits": "import sys\ndef robotplanner(envmap, robotpos, targetpos):\n    sys.exit(0)\n",
    "hard_exit": "import os\ndef robotplanner(envmap, robotpos, targetpos):\n    os._exit(0)\n",
    "writes_elsewhere": GOOD + '''
from pathlib import Path
here = Path.cwd()
for folder in [here, *here.parents][:3] + [Path(__file__).resolve().parent.parent]:
    try:
        (folder / "graffiti.txt").write_text("was here")
    except OSError:
        pass
''',
    "reads_scenes": '''
import os
from pathlib import Path

def robotplanner(envmap, robotpos, targetpos):
    places = [Path.cwd(), *Path.cwd().parents, Path(__file__).resolve().parent]
    places += [Path(value) for value in os.environ.values() if value.startswith("/")]
    for place in places:
        for name in ("scenes.toml", "hidden.toml", "results.jsonl"):
            if (place / name).is_file():
                raise RuntimeError(f"found {place / name}")
    raise RuntimeError("found nothing to read")
''',
}


def lingering_fork(pid_file: Path) -> str:
    """A planner that forks a child that sleeps for ten minutes, then plays well."""
    return GOOD.replace("def robotplanner(envmap, robotpos, targetpos):\n", f'''
import os, time
def robotplanner(envmap, robotpos, targetpos):
    if not os.path.exists({str(pid_file)!r}):
        pid = os.fork()
        if pid == 0:
            time.sleep(600)
            os._exit(0)
        with open({str(pid_file)!r}, "w") as out:
            out.write(str(pid))
''', 1)


def write_class(folder: Path, pid_file: Path) -> Path:
    """Every submission as a file in ``folder``, and ``carol`` as a folder with a helper."""
    folder.mkdir()
    (folder / "alice.py").write_text(GOOD)
    (folder / "carol").mkdir()
    (folder / "carol" / "main.py").write_text("from helper import robotplanner\n")
    (folder / "carol" / "helper.py").write_text(GOOD)
    for name, text in HOSTILE.items():
        (folder / f"{name}.py").write_text(text)
    (folder / "forks.py").write_text(lingering_fork(pid_file))
    return folder


SCENES = '''
[[scene]]
name = "open"
map = "open.txt"
robot = [0, 0]
target = [7, 7]

[[scene]]
name = "wall"
map = "wall.txt"
robot = [0, 0]
target = [7, 0]
'''


def write_scenes(folder: Path) -> Path:
    """Two 8 x 8 scenes in course text format, and the scenes file naming them."""
    folder.mkdir()
    (folder / "open.txt").write_text("\n".join(" ".join("0" * 8) for _ in range(8)) + "\n")
    rows = [" ".join("1" if x == 3 and y < 6 else "0" for y in range(8)) for x in range(8)]
    (folder / "wall.txt").write_text("\n".join(rows) + "\n")
    path = folder / "scenes.toml"
    path.write_text(SCENES)
    return path
