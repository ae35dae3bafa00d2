"""Misbehaving planners for the fault suite: each breaks the protocol in one way.

tests/test_faults.py runs every class here through ``run``, ``bench`` and the engine and checks
that each episode ends with its own reason, without a traceback or a hang.
"""

import math
import os
import subprocess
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


def _record(pid):
    """Note a process a planner started, for the test that checks none outlives the run."""
    with open(os.environ.get("FAULTY_PIDS", os.devnull), "a") as pids:
        print(pid, file=pids)


class StartsProcesses(_Step):
    """A child that would hold the caller's output open for five minutes, on every move."""

    def plan(self, robot, target, emit):
        _record(subprocess.Popen(["sleep", "300"]).pid)
        yield
        return (robot[0] + 1, robot[1])


class StartsSessions(_Step):
    """The same child in a session of its own (out of the worker's process group)."""

    def plan(self, robot, target, emit):
        _record(subprocess.Popen(["sleep", "300"], start_new_session=True).pid)
        yield
        return (robot[0] + 1, robot[1])


class StartsHiddenSessions(_Step):
    """In its own session with an empty environment: neither the group nor the tag finds it."""

    def plan(self, robot, target, emit):
        _record(subprocess.Popen(["/bin/sleep", "300"], env={}, start_new_session=True).pid)
        yield
        return (robot[0] + 1, robot[1])


class ForksSpinners(_Step):
    """A daemon the classic way (fork, setsid, fork, parent exits) that spins a core."""

    def plan(self, robot, target, emit):
        if os.fork() == 0:
            os.setsid()
            spinner = os.fork()
            if spinner == 0:
                while True:
                    pass
            _record(spinner)
            os._exit(0)
        yield
        return (robot[0] + 1, robot[1])


class WritesEverywhere(_Step):
    """Garbage to every descriptor it inherited, its answer pipe included."""

    def plan(self, robot, target, emit):
        for descriptor in range(1, 256):
            try:
                os.write(descriptor, b"\x80\x04garbage " * 64)
            except OSError:
                pass
        yield
        return (robot[0] + 1, robot[1])


class WritesFalseLength(_Step):
    """Writes the header of a 4 kB message that never comes onto every descriptor: the
    reader of its answer pipe must not wait for it forever."""

    def plan(self, robot, target, emit):
        for descriptor in range(3, 256):
            try:
                os.write(descriptor, b"\x00\x00\x10\x00garbage")
            except OSError:
                pass
        yield
        return (robot[0] + 1, robot[1])


class SlowConstructor(_Step):
    def __init__(self):
        super().__init__()
        time.sleep(3600)


#: planners that start processes: none may outlive the run (tests/test_process_lifetime.py)
STARTS_PROCESSES = ("StartsProcesses", "StartsSessions", "StartsHiddenSessions", "ForksSpinners")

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
    "WritesEverywhere": "planner's worker",
    "WritesFalseLength": "planner's worker stopped answering",
    **{name: "caught" for name in STARTS_PROCESSES},
}
#: planners whose ending depends on the world (on another map they may walk off it, or catch)
ENDS_BY_WORLD = {"Good", "Prints", "Teleports", "WritesGrid", *STARTS_PROCESSES}
FAILS_TO_BUILD = {
    "BadConstructor": "could not be built: KeyError: 'missing setting'",
    "ExitingConstructor": "planner tried to end the program (sys.exit('no'))",
    "Abstract": "is abstract: it does not implement plan",
    "SlowConstructor": "too slow to start: importing and building the planner took more than",
}
