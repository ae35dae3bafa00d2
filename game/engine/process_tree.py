"""Ending a plug-in's worker together with every process its code started, without cgroups.

A planner may start processes (``subprocess.Popen``, ``os.fork``, a daemon that calls
``setsid``); none may outlive its worker, hold the caller's output open or spin a core. Three
marks find them, so that one missed by one mark is found by another:

- descendants: the worker is a child subreaper (Linux ``PR_SET_CHILD_SUBREAPER``), so a
  grandchild whose parent exits is re-parented to the worker and stays in its tree;
- the process group: the worker leads its own group, which its children join by default;
- a tag: the worker puts a random token in its environment, which every descendant inherits
  (found even after ``setsid`` and after the worker itself died).

:func:`end_tree` stops every marked process first (a stopped process cannot fork), looks again
until no new one appears, then kills them all. Where there is no ``/proc`` (macOS), the
process group is all it can end.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import os
import signal
from pathlib import Path

TAG_VARIABLE = "INTERCEPT_PLANNER_WORKER"
PR_SET_CHILD_SUBREAPER = 36
PROC = Path("/proc")
ROUNDS = 50  # looks for newly forked processes before killing what was stopped


def mark_worker(tag: str) -> None:
    """Called in the worker before any plug-in code: the marks :func:`end_tree` looks for."""
    with contextlib.suppress(OSError):
        os.setpgid(0, 0)
    os.environ[TAG_VARIABLE] = tag
    become_subreaper()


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
        _, parent, group = stat
        children.setdefault(parent, []).append(pid)
        if pid == root or group == root or _carries(entry, needle):
            marked.add(pid)
    waiting = [root]
    while waiting:
        for child in children.get(waiting.pop(), []):
            if child not in marked:
                marked.add(child)
                waiting.append(child)
    return marked


def _stat(entry: Path) -> tuple[str, int, int] | None:
    """State, parent and process group from ``/proc/PID/stat`` (None if it is gone)."""
    try:
        text = (entry / "stat").read_text()
    except OSError:
        return None
    fields = text[text.rfind(")") + 2:].split()
    return fields[0], int(fields[1]), int(fields[2])


def _carries(entry: Path, needle: bytes) -> bool:
    try:
        return needle in (entry / "environ").read_bytes().split(b"\0")
    except OSError:  # another user's process, or gone
        return False


def _signal(pid: int, signum: signal.Signals) -> None:
    with contextlib.suppress(OSError):
        os.kill(pid, signum)
