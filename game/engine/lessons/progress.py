"""What a lesson run keeps of the learner: the verdict on an answer, the attempts, the steps
visited and solved, the play steps' moves and best scores, and a quoted figure's check."""

from __future__ import annotations

from dataclasses import dataclass, field

from game.engine.lessons.figures import Figure, Value, format_value, matches
from planners.maps.grid import Cell


@dataclass(frozen=True)
class Verdict:
    """What the learner is told after an answer; ``step`` is the step whose question it
    answers (None: no question's), so a page shows it under that question only."""

    correct: bool
    text: str
    step: int | None = None


@dataclass(frozen=True)
class Attempt:
    answer: str
    correct: bool


@dataclass(frozen=True)
class FigureCheck:
    """A quoted figure beside what the project computes at that point of the lesson."""

    figure: Figure
    value: Value | None
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None and self.value is not None and matches(self.figure.quoted,
                                                                         self.value)

    def __str__(self) -> str:
        found = format_value(self.value) if self.value is not None else self.error
        return f"{{{{{self.figure.quantity} = {self.figure.quoted}}}}}: computed {found}"


@dataclass
class Progress:
    """What the learner has done while the lesson is open."""

    attempts: dict[int, list[Attempt]] = field(default_factory=dict)
    solved: set[int] = field(default_factory=set)
    visited: set[int] = field(default_factory=set)
    presses: dict[int, list[Cell | None]] = field(default_factory=dict)  # play steps' moves
    best: dict[int, int] = field(default_factory=dict)  # play steps: the learner's best score
