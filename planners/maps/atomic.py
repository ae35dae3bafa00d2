"""Saving a file so that a failed or interrupted save never destroys the previous one.

The data goes to a temporary file beside the target, which is then renamed over it.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from planners.errors import InterceptError


class SaveError(InterceptError):
    """A file that cannot be written; the message is one line naming it and why."""


def write_atomically(path: Path, data: bytes) -> None:
    """Write to a temporary file beside ``path``, then rename it over ``path``."""
    directory = path.parent if str(path.parent) else Path(".")
    try:
        fd, temporary = tempfile.mkstemp(prefix=f".{path.name}.", dir=directory)
    except OSError as error:
        raise SaveError(f"{path}: cannot write here: {error.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(temporary, path)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise SaveError(f"{path}: cannot write: {error.strerror}") from None
