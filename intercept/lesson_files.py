"""Finding a lesson by its number in the course or by its file."""

from __future__ import annotations

from pathlib import Path

from game.engine.lessons.format import LessonError

#: Where the course's lessons are: installed, the data package ``intercept.lessons`` beside
#: this module (setup.py maps the repository's lessons/ there); in a clone, lessons/ beside
#: the packages.
HERE = Path(__file__).resolve().parent
PLACES = (HERE / "lessons", HERE.parent / "lessons")


def find_lesson(spec: str) -> Path:
    """``3`` is the course's third lesson (lessons/03-*.md); anything else is a file path."""
    if spec.isdigit():
        for folder in PLACES:
            found = sorted(folder.glob(f"{int(spec):02d}-*.md"))
            if found:
                return found[0]
        where = " or ".join(str(folder) for folder in PLACES)
        raise LessonError(f"no lesson {spec} in {where}; the course has lessons "
                          f"{', '.join(available())}, or give a lesson's file")
    path = Path(spec)
    if not path.is_file():
        what = "is a folder, not a file" if path.is_dir() else "does not exist"
        raise LessonError(f"lesson file {path} {what}")
    return path


def available() -> list[str]:
    """The numbers of the course's lessons, as ``find_lesson`` takes them."""
    for folder in PLACES:
        found = sorted(folder.glob("[0-9][0-9]-*.md"))
        if found:
            return [str(int(path.name[:2])) for path in found]
    return []
