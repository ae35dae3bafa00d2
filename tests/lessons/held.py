"""A lesson whose planners the test holds: every search waits at a gate until the test opens
it, so a test sees what a front end shows while a lesson computes (a step being opened, a run
being finished, a play step's reply) and then, once it lets go, the result; no timing."""

from __future__ import annotations

import threading

from game.engine import playback
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from planners.registry import create_planner
from tests.conftest import FRONT_END_SETTLE

LESSON = """+++
title = "Held"
+++

# Held

## Three moves

```step
builtin = "arena"
planner = "astar"
policy = "stationary"
run = "move 3"
```

The robot moves three times.

## Two more

```step
run = "move 5"
```

Two more moves.

## Evade

```step
builtin = "arena"
planner = "astar"
policy = "minimax"
play = "evade"
run = "end"
```

You are the target.
"""


class Gate:
    """Every search of the planners it makes waits until the test opens the gate. A gate left
    shut opens by itself after 10 s, so code that waits for a search on the caller's thread
    gets on and fails the test's checks instead of hanging it."""

    def __init__(self) -> None:
        self.opened = threading.Event()

    def make_planner(self, spec, **params):
        planner = create_planner(spec, **params)
        base, opened = type(planner), self.opened

        def plan(self, robot, target, emit):
            if not opened.wait(10):
                opened.set()
            return (yield from base.plan(self, robot, target, emit))

        planner.__class__ = type(f"Held{base.__name__}", (base,), {"plan": plan})
        return planner


def held_lesson(tmp_path, monkeypatch) -> tuple[Gate, LessonRun]:
    """The lesson above (steps: a run to move 3, on to move 5, an evade step), its planners
    held by a shut gate, and the front ends' own settle time back (the tests' default waits)."""
    monkeypatch.setattr(playback, "SETTLE_SECONDS", FRONT_END_SETTLE)
    path = tmp_path / "held.md"
    path.write_text(LESSON)
    gate = Gate()
    return gate, LessonRun(load_lesson(path), make_planner=gate.make_planner)
