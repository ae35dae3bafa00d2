"""Ending a plug-in's worker together with every process its code started, without cgroups.

A planner may start processes (``subprocess.Popen``, ``os.fork``, a daemon that calls
``setsid``); none may outlive its worker, hold the caller's output open or spin a core. Three
marks find them, so that one missed by one mark is found by another:

- descendants: the worker is a child subreaper (Linux ``PR_SET_CHILD_SUBREAPER``), so a
  grandchild whose parent exits is re-parented to the worker and stays in its tree;
- the process group: the worker leads its own group, which its children join by default;
- a tag: the worker puts a random token in its environment, which every descendant inherits
  (found even after ``setsid`` and after the worker itself died, in a process that runs a
  program: ``/proc`` shows the environment a process was started with);
- a note: every process forked from the worker by ``os.fork`` writes its number and start
  time to a file named by the tag (``os.register_at_fork``), so a daemon the plug-in forked
  (fork, setsid, fork, exit: no group, no tag in ``/proc``) is found even where it was
  re-parented to init before the worker could see it as its descendant.

:func:`end_tree` stops every marked process first (a stopped process cannot fork), looks again
until no new one appears, then kills them all and waits until they have ended. Where there is
no ``/proc`` (macOS), the process group is all it can end.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import os
import signal
import tempfile
import time
from pathlib import Path

TAG_VARIABLE = "INTERCEPT_PLANNER_WORKER"
PR_SET_CHILD_SUBREAPER = 36
PROC = Path("/proc")
ROUNDS = 50  # looks for newly forked processes before killing what was stopped
KILL_SECONDS = 2.0  # the longest end_tree waits for the killed processes to end


def mark_worker(tag: str) -> None:
    """Called in the worker before any plug-in code: the marks :func:`end_tree` looks for."""
    with contextlib.suppress(OSError):
        os.setpgid(0, 0)
    os.environ[TAG_VARIABLE] = tag
    become_subreaper()
    os.register_at_fork(after_in_child=lambda: _note_fork(tag))


def become_subreaper() -> None:
    """Orphaned descendants re-parent to this process instead of init (Linux only)."""
    name = ctypes.util.find_library("c")
    if not name or not PROC.is_dir():
        return
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(name, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)


def end_tree(root: int, tag: str, include_root: bool = True) -> None:
    """Kill ``root`` (unless ``include_root`` is False: a worker cleaning up after itself), its
    descendants, its process group and every process tagged ``tag``."""
    spared = {os.getpid()} | (set() if include_root else {root})
    if not PROC.is_dir():
        with contextlib.suppress(OSError):
            os.killpg(root, signal.SIGKILL)
        return
    stopped: set[int] = set()
    for _ in range(ROUNDS):
        found = _marked(root, tag) - stopped - spared
        if not found:
            break
        for pid in found:
            _signal(pid, signal.SIGSTOP)
        stopped |= found
    for pid in stopped:
        _signal(pid, signal.SIGKILL)
    _wait_ended(stopped)
    if include_root:  # the last to look: the worker itself looks first, then its parent
        with contextlib.suppress(OSError):
            _notes(tag).unlink()


def _marked(root: int, tag: str) -> set[int]:
    """Live processes that are ``root``, below it, in its group or carry its tag."""
    needle = f"{TAG_VARIABLE}={tag}".encode()
    children: dict[int, list[int]] = {}
    marked: set[int] = set()
    for entry in PROC.iterdir():
        if not entry.name.isdigit():
            continue
        pid = int(entry.name)
        stat = _stat(entry)
        if stat is None or stat[0] == "Z":
            continue
        _, parent, group, _ = stat
        children.setdefault(parent, []).append(pid)
        if pid == root or group == root or _carries(entry, needle):
            marked.add(pid)
    marked |= _forked(tag)
    waiting = [root]
    while waiting:
        for child in children.get(waiting.pop(), []):
            if child not in marked:
                marked.add(child)
                waiting.append(child)
    return marked


def _wait_ended(pids: set[int]) -> None:
    """Until the killed processes have ended (a zombie has) or KILL_SECONDS passed: a kill is
    delivered when the process next runs, so a caller that checks at once could still see it."""
    deadline = time.monotonic() + KILL_SECONDS
    waiting = set(pids)
    while waiting and time.monotonic() < deadline:
        waiting = {pid for pid in waiting if (_stat(PROC / str(pid)) or ("Z",))[0] != "Z"}
        if waiting:
            time.sleep(0.001)


def _notes(tag: str) -> Path:
    """The file where processes forked in the tree tagged ``tag`` note themselves."""
    return Path(tempfile.gettempdir()) / f"intercept-planner-{tag}.forks"


def _note_fork(tag: str) -> None:
    """In a process just forked in the worker's tree: note its number and start time."""
    with contextlib.suppress(OSError), _notes(tag).open("a", encoding="ascii") as notes:
        stat = _stat(PROC / str(os.getpid()))
        notes.write(f"{os.getpid()} {stat[3] if stat else ''}\n")


def _forked(tag: str) -> set[int]:
    """The noted processes still running with the start time they noted (so not another
    process that got the number of one that ended)."""
    try:
        lines = _notes(tag).read_text(encoding="ascii").split("\n")
    except OSError:
        return set()
    alive = set()
    for line in lines:
        number, _, started = line.partition(" ")
        stat = _stat(PROC / number) if number.isdigit() and started else None
        if stat is not None and stat[0] != "Z" and stat[3] == started:
            alive.add(int(number))
    return alive


def _stat(entry: Path) -> tuple[str, int, int, str] | None:
    """State, parent, process group and start time (clock ticks after boot) from
    ``/proc/PID/stat`` (None if it is gone)."""
    try:
        text = (entry / "stat").read_text()
    except OSError:
        return None
    fields = text[text.rfind(")") + 2:].split()
    return fields[0], int(fields[1]), int(fields[2]), fields[19]


def _carries(entry: Path, needle: bytes) -> bool:
    try:
        return needle in (entry / "environ").read_bytes().split(b"\0")
    except OSError:  # another user's process, or gone
        return False


def _signal(pid: int, signum: signal.Signals) -> None:
    with contextlib.suppress(OSError):
        os.kill(pid, signum)
