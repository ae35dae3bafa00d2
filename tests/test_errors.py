"""Errors that never hide a bug: every error raised on purpose about what the user gave is an
InterceptError (a one-line notice), and nothing else is."""

import pytest

from game.engine.editor import SizeError, WorldEditor, parse_size
from game.engine.episode import ClockError, make_clock
from game.engine.lessons.answers import AnswerError, is_right
from game.engine.lessons.figures import MarkerError, Quantity
from game.engine.lessons.format import Question
from game.engine.lessons.quantities import QuantityError
from game.engine.session import Session
from planners.errors import InterceptError
from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Grid, GridError
from planners.protocol import Planner
from planners.registry import PlannerError


def test_an_unknown_clock_is_a_clock_error_naming_the_choices():
    with pytest.raises(ClockError, match="'sundial'.*logical or realtime"):
        make_clock("sundial")


def test_lesson_marker_and_quantity_errors_are_intercept_errors():
    assert issubclass(QuantityError, InterceptError)
    with pytest.raises(MarkerError) as raised:
        Quantity.parse("moves n")
    assert isinstance(raised.value, InterceptError)


def test_intercept_error_is_not_a_value_error():
    """So ``except InterceptError`` in a front end never catches a ValueError from a bug."""
    assert not issubclass(InterceptError, ValueError)


def test_a_bug_in_building_a_planner_reaches_the_session_caller_as_itself():
    """A ValueError inside the planner factory is a bug, not a bad choice: the session lets it
    through as a ValueError (the front ends notify only InterceptErrors), while a bad name is
    a PlannerError they show as a notice."""
    def buggy_factory(spec: str, **params: object) -> Planner:
        raise ValueError("bug: unpacking went wrong")

    session = Session(builtin_scenario(), make_planner=buggy_factory)
    with pytest.raises(ValueError, match="bug") as raised:
        session.choose(planner="astar")
    assert not isinstance(raised.value, InterceptError)
    assert session.planner_name == builtin_scenario().planner  # nothing changed
    with pytest.raises(PlannerError, match="nonesuch"):
        Session(builtin_scenario()).choose(planner="nonesuch")


def test_the_editors_size_grammar_raises_a_size_error_and_only_for_bad_text():
    assert parse_size(" 64 x 48 ") == (64, 48) and parse_size("32") == (32, 32)
    for bad in ("sixty", "-5", "3x4x5", "x", ""):
        with pytest.raises(SizeError):
            parse_size(bad)
    with pytest.raises(SizeError, match="WIDTHxHEIGHT"):
        parse_size("sixty")
    editor = WorldEditor(builtin_scenario().world)
    with pytest.raises(SizeError, match="at least 2x2"):
        editor.resize(1, 5)


def test_a_ragged_inline_map_is_a_grid_error_not_numpys_value_error():
    with pytest.raises(GridError, match="rows of equal length"):
        Grid([[0, 1], [0]])


def test_a_word_for_a_cell_answer_is_an_answer_error():
    question = Question("Where?", "cell", "robot")
    with pytest.raises(AnswerError, match="X,Y"):
        is_right(question, "over there", None)  # parsed before any fact is looked at
