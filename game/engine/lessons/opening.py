"""Opening a lesson's step off the front end's thread.

Going to a step replays the runs of the steps before it, and Next on a run being shown plays
it to its point; on a course map either takes seconds. A front end's controller does both on a
twin of the run (:meth:`LessonRun.twin`, its own episodes built from the lesson) in a
:class:`BackgroundCall`, and the run takes over the twin's step once it is done
(:meth:`LessonRun.adopt`, on the front end's thread). Meanwhile nothing the front end draws
is touched, keys are answered, and stopping (Esc) drops the twin: the lesson stays where it
was. Episodes are deterministic, so the step opened is the one the synchronous
:meth:`LessonRun.goto` and :meth:`LessonRun.finish` give (but for a planner whose searches are
bounded by time, as they are when a step is replayed). Next on a run opens its step again from
the step that set its world rather than finishing the run in place: that costs the earlier
steps' runs again, and keeps the episode drawn untouched by the worker.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

from game.engine.background import BackgroundCall
from game.engine.lessons.run import LessonRun


@dataclass(frozen=True)
class Opening:
    """A step being opened in the background: ``label`` says what for the learner."""

    label: str
    call: BackgroundCall


def open_in_background(run: LessonRun, index: int, reached: bool) -> Opening:
    """Start opening step ``index`` of ``run`` (as at the end of its run when ``reached``)."""
    twin = run.twin()

    def work(stop: threading.Event) -> LessonRun:
        twin.stop = stop
        twin.goto(index, reached)
        return twin

    return Opening(label(run, index, reached), BackgroundCall(work))


def label(run: LessonRun, index: int, reached: bool) -> str:
    """What is being computed: "finishing the run", "replaying steps 1–4" (the runs before
    the step, and its own when going back to it), or "opening step 5"."""
    if index == run.index and reached and run.running:
        return "finishing the run"
    first = run.world_step(index) + 1  # as the learner counts
    last = index + (1 if reached else 0)
    if last < first:
        return f"opening step {index + 1}"
    return f"replaying step {first}" if last == first else f"replaying steps {first}–{last}"
