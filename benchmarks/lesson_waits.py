"""How long a lesson's keys hold the front end's thread: Next on a run being shown, and going
on to the next step (the runs before it replayed), done at once (``LessonRun.next``, what both
front ends did before the lesson controller opened steps in the background) and through the
``LessonController`` a front end drives (``handle("next_step")``, then a 60 Hz loop of
``tick`` until the step is open, no drawing).

For each lesson: the longest single call on the caller's thread either way, and the longest
time from a key to the step open through the controller. Play steps are played at once as a
learner who does nothing would (the check's way), outside the figures. A key through the
controller waits up to ``SETTLE_SECONDS`` (0.2 s) for a step that opens quickly.
``--course`` adds a lesson of two steps on the course's map3 (A* from (4, 399) to (399, 399),
to move 3 and on to move 6; the maps in ``../shared``), where each move's search is large.
Usage: python benchmarks/lesson_waits.py [--lessons 4,9] [--course]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
FRAME = 1 / 60
MAP3 = ROOT.parent / "shared" / "maps" / "ece276b" / "map3.txt.gz"
COURSE_LESSON = """+++
title = "map3"
+++

# map3

## Three moves

```step
map = "{map}"
robot = [4, 399]
target = [399, 399]
planner = "astar"
policy = "minimax"
run = "move 3"
```

Three moves.

## Three more

```step
run = "move 6"
```

Three more.
"""


def walk_at_once(path: Path) -> float:
    """The longest ``LessonRun.next`` call, walking the lesson with right answers."""
    from game.engine.lessons.check import play_to_point
    from game.engine.lessons.format import load_lesson
    from game.engine.lessons.run import LessonRun

    run = LessonRun(load_lesson(path))
    longest = 0.0
    while True:
        if run.available and not run.started:
            run.start()
        if run.play_mode is not None:
            play_to_point(run)
        if run.asking:
            run.answer(run.right_answer(), move_on=False)
        start = time.perf_counter()
        moved = run.next()
        longest = max(longest, time.perf_counter() - start)
        if not moved and run.at_last:
            return longest


def walk_through_controller(path: Path) -> tuple[float, float]:
    """The longest call on the front end's thread through the controller, and the longest
    time from a key to the step being open (or its run finished)."""
    from game.engine.controllers.lesson import LessonController
    from game.engine.lessons.check import play_to_point
    from game.engine.lessons.format import load_lesson
    from game.engine.lessons.run import LessonRun

    run = LessonRun(load_lesson(path))
    pace = LessonController(run)
    longest_call = longest_open = 0.0
    while True:
        if run.available and not run.started:
            pace.handle("play")
        if run.play_mode is not None:
            play_to_point(run)
        if run.asking:
            run.answer(run.right_answer(), move_on=False)
        before = (run.index, run.reached)
        key = time.perf_counter()
        pace.handle("next_step")
        longest_call = max(longest_call, time.perf_counter() - key)
        while pace.opening is not None:
            start = time.perf_counter()
            pace.tick(FRAME)
            longest_call = max(longest_call, time.perf_counter() - start)
            time.sleep(FRAME)
        longest_open = max(longest_open, time.perf_counter() - key)
        if (run.index, run.reached) == before and run.at_last:
            return longest_call, longest_open


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lessons", default="", help="lesson numbers (default: all)")
    parser.add_argument("--course", action="store_true", help="add a lesson on map3")
    args = parser.parse_args()
    wanted = {int(n) for n in args.lessons.split(",") if n}
    paths = [path for path in sorted((ROOT / "lessons").glob("[0-9]*.md"))
             if not wanted or int(path.name[:2]) in wanted]
    if args.course:
        course = Path(tempfile.mkdtemp()) / "99-map3.md"
        course.write_text(COURSE_LESSON.format(map=MAP3))
        paths.append(course)
    # numba's kernels loaded (or compiled) first, outside the figures
    walk_at_once(ROOT / "lessons" / "01-astar.md")
    print("| lesson | longest key, at once | longest call, controller | key to step open |")
    print("|---|---|---|---|")
    for path in paths:
        at_once = walk_at_once(path)
        call, opened = walk_through_controller(path)
        print(f"| {path.stem} | {at_once:.2f} s | {call:.3f} s | {opened:.2f} s |", flush=True)


if __name__ == "__main__":
    main()
