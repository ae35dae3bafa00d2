"""Finding a lesson by its number in the course or by its file."""

from __future__ import annotations

from pathlib import Path

from planners.errors import InterceptError

#: The course's lessons, beside the packages in a clone of the repository.
LESSONS = Path(__file__).resolve().parents[1] / "lessons"


def find_lesson(spec: str) -> Path:
    """``3`` is the course's third lesson (lessons/03-*.md); anything else is a file path."""
    if spec.isdigit():
        found = sorted(LESSONS.glob(f"{int(spec):02d}-*.md"))
        if not found:
            numbers = sorted(p.name[:2].lstrip("0") for p in LESSONS.glob("[0-9][0-9]-*.md"))
            raise InterceptError(f"no lesson {spec} in {LESSONS}; the course has "
                                 f"{', '.join(numbers) or 'none'}")
        return found[0]
    path = Path(spec)
    if not path.is_file():
        raise InterceptError(f"lesson file {path} does not exist")
    return path
