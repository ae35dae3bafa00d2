"""``intercept check FILE.py:Class|FOLDER ...``: a student's planner beside the paper's.

Each planner is played beside ``limited-astar`` on lesson 3's room and the course's map0, map2
and map5, and compared search by search (see intercept/planner_check.py). A folder checks every
``*.py`` file in it for the class ``--class`` (a teacher's folder of submissions). Exit status
0 when every planner matched everywhere, 1 otherwise.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from intercept.lesson_files import PLACES
from intercept.planner_check import check_planner, default_scenes
from planners.errors import InterceptError
from planners.registry import check_spec

#: Lesson 11's skeleton: installed with the lessons, or lessons/skeleton of a clone.
SKELETON = next((folder / "skeleton" / "my_planner.py" for folder in PLACES
                 if (folder / "skeleton" / "my_planner.py").is_file()),
                PLACES[-1] / "skeleton" / "my_planner.py")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("planners", nargs="*", metavar="FILE.py:Class|FOLDER",
                        help="a planner to check, or a folder of submissions")
    parser.add_argument("--skeleton", action="store_true",
                        help="write lesson 11's skeleton, my_planner.py, into the current folder")
    parser.add_argument("--class", dest="class_name", default="MyPlanner",
                        help="the class to check in each file of a folder (MyPlanner, the "
                        "skeleton's)")
    parser.add_argument("--maps", type=Path, default=None, metavar="DIR",
                        help="the course maps (the folder with SCENES.md); default ../shared "
                        "beside a clone")


def specs(given: list[str], class_name: str) -> list[str]:
    """The planners named: ``file.py:Class`` as given, a folder as each of its files."""
    found: list[str] = []
    for item in given:
        path = Path(item)
        if path.is_dir():
            files = sorted(path.glob("*.py"))
            if not files:
                raise InterceptError(f"no .py files in {path}")
            found += [f"{file}:{class_name}" for file in files]
        elif ".py:" in item:
            check_spec(item)  # a file that is not there is the user's slip, not a difference
            found.append(item)
        else:
            raise InterceptError(f"{item!r} is neither FILE.py:Class nor a folder")
    return found


def write_skeleton(folder: Path) -> Path:
    """Copy lesson 11's skeleton into ``folder`` (never over a file already there)."""
    target = folder / SKELETON.name
    if target.exists():
        raise InterceptError(f"{target} exists already: check it, or remove it first")
    target.write_text(SKELETON.read_text(encoding="utf-8"), encoding="utf-8")
    return target


def run(args: argparse.Namespace) -> int:
    if args.skeleton:
        target = write_skeleton(Path.cwd())
        print(f"wrote {target}: write its three methods, then: intercept check "
              f"{target.name}:MyPlanner")
        return 0
    if not args.planners:
        raise InterceptError("name a planner to check (FILE.py:Class or a folder), or ask "
                             "for --skeleton")
    scenes, notes = default_scenes(args.maps)
    for note in notes:
        print(f"note: {note}")
    passed = True
    for spec in specs(args.planners, args.class_name):
        report = check_planner(spec, scenes)
        for line in report.lines():
            print(line)
        passed = passed and report.ok
    return 0 if passed else 1
