"""Misbehaving planners for the fault suite: each breaks the protocol in one way.

tests/test_faults.py runs every class here through ``run``, ``bench`` and the engine and checks
that each episode ends with its own reason, without a traceback or a hang.
"""

import math
import os
import sys
import time

from planners.protocol import Planner


class _Step(Planner):
    """Steps right when it can; subclasses break one thing."""

    name = "step"

    def plan(self, robot, target, emit):
        yield
        return (robot[0] + 1, robot[1])


class Good(_Step):
    name = "good"


class Raises(_Step):
    def plan(self, robot, target, emit):
        yield
        raise RuntimeError("student bug")


class Exits(_Step):
    def plan(self, robot, target, emit):
        yield
        sys.exit(3)


class HardExit(_Step):
    def plan(self, robot, target, emit):
        yield
        os._exit(7)


class Prints(_Step):
    def plan(self, robot, target, emit):
        print("debug output from the student's planner")
        yield
        return (robot[0] + 1, robot[1])


class Sleeps(_Step):
    def plan(self, robot, target, emit):
        time.sleep(3600)
        yield
        return robot


class Spins(_Step):
    def plan(self, robot, target, emit):
        while True:
            pass
        yield


class EatsMemory(_Step):
    """Asks for 3 GB at once (untouched, so without a limit it would cost nothing)."""

    def plan(self, robot, target, emit):
        import numpy

        hoard = numpy.empty(3 * 2**30, dtype=numpy.uint8)
        yield
        return (robot[0] + len(hoard) % 2, robot[1])


class AnswersNone(_Step):
    def plan(self, robot, target, emit):
        yield
        return None


class AnswersInf(_Step):
    def plan(self, robot, target, emit):
        yield
        return (math.inf, robot[1])


class AnswersNaN(_Step):
    def plan(self, robot, target, emit):
        yield
        return (math.nan, robot[1])


class _Trap:
    def __iter__(self):
        raise ZeroDivisionError("conversion trap")

    def __repr__(self):
        raise RuntimeError("repr trap")


class AnswersTrap(_Step):
    def plan(self, robot, target, emit):
        yield
        return _Trap()


class AnswersText(_Step):
    def plan(self, robot, target, emit):
        yield
        return "right"


class Teleports(_Step):
    def plan(self, robot, target, emit):
        yield
        return target


class WritesGrid(_Step):
    """Clears every wall, then walks through one: the engine's own grid must not change."""

    def plan(self, robot, target, emit):
        self.grid.blocked.setflags(write=True)
        self.grid.blocked[:] = False
        yield
        return (robot[0] + 1, robot[1])


class BadConstructor(_Step):
    def __init__(self):
        super().__init__()
        raise KeyError("missing setting")


class ExitingConstructor(_Step):
    def __init__(self):
        super().__init__()
        sys.exit("no")


class BadReset(_Step):
    def reset(self, grid, robot, target):
        raise OSError("cannot reset")


class Abstract(Planner):
    name = "abstract"


class NotAGenerator(_Step):
    def plan(self, robot, target, emit):
        return (robot[0] + 1, robot[1])


#: class name -> words its episode's reason must contain (a plug-in that cannot be built is
#: refused before the episode: see FAILS_TO_BUILD)
REASONS = {
    "Good": "caught",
    "Raises": "planner raised RuntimeError: student bug",
    "Exits": "planner tried to end the program (sys.exit(3))",
    "HardExit": "planner's process ended (exit code 7)",
    "Prints": "caught",
    "Sleeps": "too slow",
    "Spins": "too slow",
    "EatsMemory": "ran out of memory",
    "AnswersNone": "planner answered None, not a cell",
    "AnswersInf": "planner answered (inf, 1), not a cell",
    "AnswersNaN": "planner answered (nan, 1), not a cell",
    "AnswersTrap": "planner answered <_Trap object>, not a cell",
    "AnswersText": "planner answered 'right', not a cell",
    "Teleports": "illegal robot move",
    "WritesGrid": "illegal robot move",
    "BadReset": "planner raised OSError: cannot reset",
    "NotAGenerator": "planner raised TypeError",
}
#: planners whose ending depends on the world (on another map they may walk off it, or catch)
ENDS_BY_WORLD = {"Good", "Prints", "Teleports", "WritesGrid"}
FAILS_TO_BUILD = {
    "BadConstructor": "could not be built: KeyError: 'missing setting'",
    "ExitingConstructor": "planner tried to end the program (sys.exit('no'))",
    "Abstract": "is abstract: it does not implement plan",
}
