"""Where the prints of plug-in planners go.

A worker's standard output and error are one pipe, never the caller's own descriptors (so no
process a planner starts can hold a pipeline's output open). Here a thread per worker copies
that pipe on: to this program's standard error by default (the command line: a student sees
their debugging prints, and ``--json`` output stays one line), or to a log file once a front end
that draws on the terminal calls :func:`send_to_log` (the terminal app: prints would garble its
screen). :func:`log_path` tells the front end where the log is, to show the user.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
import threading
from pathlib import Path

CHUNK = 65536

_log: Path | None = None
_lock = threading.Lock()


def send_to_log(path: Path | None = None) -> Path:
    """From now on, plug-ins' output is appended to ``path`` (a new temporary file if None)."""
    global _log
    if path is None:
        handle, name = tempfile.mkstemp(prefix="intercept-planner-output-", suffix=".log")
        os.close(handle)
        path = Path(name)
    _log = path
    return path


def log_path() -> Path | None:
    """The log file plug-ins write to, or None while their output goes to standard error."""
    return _log


def relay(reader: int, name: str) -> None:
    """Copy everything read from the descriptor ``reader`` on, until every writer is gone."""
    threading.Thread(target=_copy, args=(reader,), daemon=True, name=f"output of {name}").start()


def _copy(reader: int) -> None:
    try:
        while chunk := os.read(reader, CHUNK):
            _write(chunk)
    except OSError:
        pass
    finally:
        os.close(reader)


def _write(chunk: bytes) -> None:
    """Write on, never failing: a full disk or a closed stderr must not stop the draining (the
    worker would block on a full pipe)."""
    with _lock, contextlib.suppress(OSError, ValueError):
        if _log is not None:
            with open(_log, "ab") as log:
                log.write(chunk)
        else:
            stream = sys.__stderr__
            if stream is not None:
                stream.flush()
                written, descriptor = 0, stream.fileno()
                while written < len(chunk):
                    written += os.write(descriptor, chunk[written:])
