"""Finding a lesson by its number in the course or by its file."""

from __future__ import annotations

from pathlib import Path

from game.engine.lessons.format import LessonError

#: Where the course's lessons are looked for: beside the packages (a clone or an editable
#: install), then in the current directory (a clone installed with ``pip install .``).
PLACES = (Path(__file__).resolve().parents[1] / "lessons", Path("lessons"))


def find_lesson(spec: str) -> Path:
    """``3`` is the course's third lesson (lessons/03-*.md); anything else is a file path."""
    if spec.isdigit():
        for folder in PLACES:
            found = sorted(folder.glob(f"{int(spec):02d}-*.md"))
            if found:
                return found[0]
        where = " or ".join(str(folder) for folder in PLACES)
        raise LessonError(f"no lesson {spec} in {where}; run from the repository's folder "
                          "or give the lesson's file")
    path = Path(spec)
    if not path.is_file():
        raise LessonError(f"lesson file {path} does not exist")
    return path
