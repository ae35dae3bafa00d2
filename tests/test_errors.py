"""Errors that never hide a bug: every error raised on purpose about what the user gave is an
InterceptError (a one-line notice), and nothing else is."""

import pytest

from game.engine.episode import ClockError, make_clock
from game.engine.lessons.figures import MarkerError, Quantity
from game.engine.lessons.quantities import QuantityError
from planners.errors import InterceptError


def test_an_unknown_clock_is_a_clock_error_naming_the_choices():
    with pytest.raises(ClockError, match="'sundial'.*logical or realtime"):
        make_clock("sundial")


def test_lesson_marker_and_quantity_errors_are_intercept_errors():
    assert issubclass(QuantityError, InterceptError)
    with pytest.raises(MarkerError) as raised:
        Quantity.parse("moves n")
    assert isinstance(raised.value, InterceptError)
