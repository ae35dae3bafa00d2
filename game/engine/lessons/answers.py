"""Checking a learner's answer against what the project computes at that point of a lesson.

Answers are never stored in the lesson as results: a number question names a quantity and a
click question a place, and both are evaluated on the episode the learner is looking at.
"""

from __future__ import annotations

from game.engine.lessons.figures import Quantity, format_value
from game.engine.lessons.format import Question
from game.engine.lessons.quantities import Facts, QuantityError
from planners.errors import InterceptError
from planners.maps.grid import Cell, GridError, chebyshev, parse_cell

#: How a wrong answer without a hint of its own is answered.
TRY_AGAIN = "Not quite: try again."


class AnswerError(InterceptError):
    """What the learner gave is no answer at all (a word for a number, a missing choice)."""


def is_right(question: Question, given: str | Cell, facts: Facts) -> bool:
    """Whether ``given`` answers the question; AnswerError when it is no answer at all (a word
    for a number, a choice that does not exist), so the learner is asked again, not marked."""
    if question.kind == "choice":
        return choice(question, given) == question.answer
    if question.kind == "number":
        value = facts.value(Quantity.parse(question.answer))
        if isinstance(value, str | tuple):
            raise QuantityError(f"{question.answer} is {value!r} here, not a number")
        try:
            number = float(str(given).strip())
        except ValueError:
            raise AnswerError(f"{given!r} is not a number") from None
        return abs(number - float(value)) <= question.tolerance + 1e-9
    try:
        cell = given if isinstance(given, tuple) else parse_cell(str(given))
    except GridError as error:
        raise AnswerError(str(error)) from None
    return any(chebyshev(cell, right) <= question.tolerance
               for right in facts.cells(question.answer))


def choice(question: Question, given: str | Cell) -> str:
    """The choice a learner means by its number (1, 2, ...), its letter (a, b, ...) or text."""
    text = str(given).strip()
    choices = question.choices
    if text.isdigit() and 1 <= int(text) <= len(choices):
        return choices[int(text) - 1]
    if len(text) == 1 and text.isalpha() and ord(text.lower()) - ord("a") < len(choices):
        return choices[ord(text.lower()) - ord("a")]
    if text in choices:
        return text
    raise AnswerError(f"choose 1 to {len(choices)}")


def right_answer(question: Question, facts: Facts) -> str | Cell:
    """An answer the question accepts (for a teacher's reveal, and for tests)."""
    if question.kind == "choice":
        return question.answer
    if question.kind == "number":
        return format_value(facts.value(Quantity.parse(question.answer)))
    cells = list(facts.cells(question.answer))
    if not cells:
        raise QuantityError(f"{question.answer} has no cells here")
    return cells[0]


def why_wrong(question: Question, given: str | Cell) -> str:
    """What a wrong answer is told: the reason the lesson gives for that choice, else the
    hint (what to look at), else to try again."""
    if question.kind == "choice" and question.why:
        picked = choice(question, given)
        return question.why[question.choices.index(picked)]
    return question.hint or TRY_AGAIN


def why_right(question: Question) -> str:
    """What a right answer is told: why it is right."""
    if question.explain:
        return question.explain
    if question.kind == "choice" and question.why:
        return question.why[question.choices.index(question.answer)]
    return ""
