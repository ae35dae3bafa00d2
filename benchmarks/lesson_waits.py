"""How long a lesson's keys hold the front end's thread: Next on a run being shown, and going
on to the next step (the runs before it replayed), done at once (``LessonRun.next``, what both
front ends did before the lesson controller opened steps in the background) and through the
``LessonController`` a front end drives (``handle("next_step")``, then a 60 Hz loop of
``tick`` until the step is open, no drawing).

For each lesson: the longest single call on the caller's thread either way, and the longest
time from a key to the step open through the controller. Play steps are left unplayed.
Usage: python benchmarks/lesson_waits.py [--lessons 4,9]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
FRAME = 1 / 60


def walk_at_once(path: Path) -> float:
    """The longest ``LessonRun.next`` call, walking the lesson with right answers."""
    from game.engine.lessons.format import load_lesson
    from game.engine.lessons.run import LessonRun

    run = LessonRun(load_lesson(path))
    longest = 0.0
    while True:
        if run.available and not run.started:
            run.start()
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
    from game.engine.lessons.format import load_lesson
    from game.engine.lessons.run import LessonRun

    run = LessonRun(load_lesson(path))
    pace = LessonController(run)
    longest_call = longest_open = 0.0
    while True:
        if run.available and not run.started:
            pace.handle("play")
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
    args = parser.parse_args()
    wanted = {int(n) for n in args.lessons.split(",") if n}
    paths = sorted((ROOT / "lessons").glob("[0-9]*.md"))
    print("| lesson | longest key, at once | longest call, controller | key to step open |")
    print("|---|---|---|---|")
    for path in paths:
        if wanted and int(path.name[:2]) not in wanted:
            continue
        at_once = walk_at_once(path)
        call, opened = walk_through_controller(path)
        print(f"| {path.stem} | {at_once:.2f} s | {call:.3f} s | {opened:.2f} s |", flush=True)


if __name__ == "__main__":
    main()
