"""Saving a file so that a failed or interrupted save never destroys the previous one.

The data goes to a temporary file beside the target, is flushed to disk, and is then renamed
over it; the folder is flushed too, so the rename survives a power cut. A save keeps what the
user set up: the file's permission bits, and a symbolic link (the file it points to is
replaced, the link stays). A save killed half-way leaves its temporary file behind; each
temporary carries its writer's process id, and the next save of the same file removes those
whose writer is gone.
"""

from __future__ import annotations

import contextlib
import glob
import os
import stat
import tempfile
from pathlib import Path

from planners.errors import InterceptError, shown_path

SUFFIX = ".partial"
_ACTIVE: set[str] = set()  # temporaries this process is writing right now (other threads)


class SaveError(InterceptError):
    """A file that cannot be written; the message is one line naming it and why."""


def write_atomically(path: Path, data: bytes, force: bool = False) -> None:
    """Write ``data`` to ``path`` (through a symbolic link) so that it is either all there
    or the old file is untouched. A read-only file (no write permission bit) is not replaced
    unless ``force``, as editors do: a rename would otherwise replace it silently."""
    target = Path(os.path.realpath(path))
    directory = target.parent
    if target.exists() and not target.is_file():
        raise SaveError(f"{shown_path(path)}: not a regular file")
    if not force and target.exists() and not target.stat().st_mode & 0o222:
        raise SaveError(f"{shown_path(path)}: the file is read-only; not replaced")
    mode = _mode_for(target)
    remove_stale_temporaries(target)
    try:
        fd, temporary = tempfile.mkstemp(
            prefix=f".{target.name}.{os.getpid()}.", suffix=SUFFIX, dir=directory)
    except OSError as error:
        raise SaveError(f"{shown_path(path)}: cannot write here: {error.strerror}") from None
    _ACTIVE.add(temporary)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fchmod(handle.fileno(), mode)
            os.fsync(handle.fileno())
        os.replace(temporary, target)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise SaveError(f"{shown_path(path)}: cannot write: {error.strerror}") from None
    finally:
        _ACTIVE.discard(temporary)
    _sync_directory(directory)


def _mode_for(target: Path) -> int:
    """The existing file's permission bits, or what a new file gets under the umask (mkstemp
    alone would make every saved file private, mode 0600)."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def remove_stale_temporaries(target: Path) -> None:
    """Delete this file's temporaries left by saves whose process no longer runs."""
    try:
        candidates = list(target.parent.glob(f".{glob.escape(target.name)}.*{SUFFIX}"))
    except OSError:
        return
    for candidate in candidates:
        if str(candidate) in _ACTIVE:
            continue
        middle = candidate.name[len(target.name) + 2 : -len(SUFFIX)]
        pid_text = middle.partition(".")[0]
        if pid_text.isdigit() and not _running(int(pid_text)):
            with contextlib.suppress(OSError):
                candidate.unlink()


def _running(pid: int) -> bool:
    if pid == os.getpid():
        return False  # this process's own saves in progress are skipped by name (_ACTIVE)
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # someone else's process: not ours to judge
    return True


def _sync_directory(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY | os.O_DIRECTORY)
    except OSError:
        return  # some file systems do not open folders; the data itself is synced
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
