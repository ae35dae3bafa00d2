"""A class's submissions: one file or one folder per student, each with a content hash.

A folder's entry is named in an optional ``entry.txt`` (``file.py`` or ``file.py:NAME``); else
its ``main.py``, ``robotplanner.py`` or ``planner.py``, else its only Python file. A file's
planner is found as a plug-in's is (planners.plugin_files): ``robotplanner``, the one Planner
class, ... The hash covers every file of the submission, so a changed helper module reruns
that student and nobody else.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from planners.errors import InterceptError

ENTRY_FILE = "entry.txt"
ENTRY_NAMES = ("main.py", "robotplanner.py", "planner.py")
MAX_FILES = 200  # per submission: a folder with more is not a planner
MAX_BYTES = 20 * 1024 * 1024


class SubmissionError(InterceptError):
    """A submissions folder that cannot be graded; the message names it."""


@dataclass(frozen=True)
class Submission:
    """One student's code: ``files`` (relative path -> bytes) and the entry to run."""

    student: str
    entry: str  # relative path of the Python file, ":NAME" optional
    files: tuple[tuple[str, bytes], ...]
    digest: str
    problem: str = ""  # why it cannot be run at all (no Python file), shown as its result

    def spec(self, folder: Path) -> str:
        """The planner spec of this submission copied into ``folder``."""
        path, _, name = self.entry.partition(":")
        return f"{folder / path}:{name}"


def find_submissions(folder: Path) -> list[Submission]:
    """Every submission in ``folder``, by student name (file stem or folder name)."""
    if not folder.is_dir():
        raise SubmissionError(f"submissions folder {folder} is not a folder")
    found = []
    for entry in sorted(folder.iterdir()):
        if entry.name.startswith((".", "_")):
            continue
        if entry.is_file() and entry.suffix == ".py":
            found.append(_submission(entry.stem, entry.parent, [entry], entry.name))
        elif entry.is_dir():
            found.append(_folder_submission(entry))
    if not found:
        raise SubmissionError(f"{folder}: no submissions (a .py file or a folder per student)")
    return found


def _folder_submission(folder: Path) -> Submission:
    files = sorted(p for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts)
    if len(files) > MAX_FILES:
        return _refused(folder.name, f"more than {MAX_FILES} files in {folder}")
    named = folder / ENTRY_FILE
    if named.is_file():
        entry = named.read_text(encoding="utf-8", errors="replace").strip()
    else:
        scripts = [p for p in files if p.suffix == ".py" and p.parent == folder]
        preferred = [p for name in ENTRY_NAMES for p in scripts if p.name == name]
        if not preferred and len(scripts) != 1:
            listed = ", ".join(p.name for p in scripts) or "none"
            return _refused(folder.name, f"no entry: name it in {ENTRY_FILE} (Python files: "
                            f"{listed}; looked for {', '.join(ENTRY_NAMES)})")
        entry = (preferred or scripts)[0].name
    if not (folder / entry.partition(":")[0]).is_file():
        return _refused(folder.name, f"{ENTRY_FILE} names {entry!r}, which is not a file here")
    return _submission(folder.name, folder, files, entry)


def _submission(student: str, root: Path, files: list[Path], entry: str) -> Submission:
    contents = []
    total = 0
    for path in files:
        data = path.read_bytes()
        total += len(data)
        if total > MAX_BYTES:
            return _refused(student, f"more than {MAX_BYTES // 2**20} MB of files")
        contents.append((path.relative_to(root).as_posix(), data))
    digest = hashlib.sha256()
    digest.update(entry.encode())
    for name, data in contents:
        digest.update(b"\0" + name.encode() + b"\0" + hashlib.sha256(data).digest())
    return Submission(student, entry, tuple(contents), digest.hexdigest()[:16])


def _refused(student: str, problem: str) -> Submission:
    return Submission(student, "", (), hashlib.sha256(problem.encode()).hexdigest()[:16], problem)
