"""Lesson files: the step syntax, and errors that name the file, the line and the fix."""

from pathlib import Path

import pytest

from game.engine.lessons.figures import Colour, Figure, Quantity, markers, matches, render
from game.engine.lessons.format import LessonError, RunPoint, parse_lesson
from planners.events import CoarsePath, NodeExpanded, OpenFull, OuterAdded

LESSON = '''+++
title = "A tiny lesson"
+++

# A tiny lesson

Welcome.

## First step

```step
builtin = "arena"
planner = "limited-astar"
params = { n = 6 }
run = "next outer"
highlight = ["frontier", [3, 4]]

[question]
ask = "How many?"
number = "outer"
tolerance = 1
hint = "Count them."
```

OUTER ({{colour OUTER}}) holds {{outer = 1}} cell.

## Second step

Nothing set: the same episode goes on.
'''


def test_a_lesson_reads_into_steps_with_their_settings_and_narration():
    lesson = parse_lesson(LESSON, Path("tiny.md"))
    assert lesson.title == "A tiny lesson" and lesson.intro == "Welcome."
    first, second = lesson.steps
    assert first.title == "First step" and first.line == 9
    assert first.world.builtin == "arena" and first.world.params == {"n": 6}
    assert first.run == RunPoint("next", event=OuterAdded)
    assert first.highlight == ("frontier", (3, 4))
    assert first.question is not None and first.question.kind == "number"
    assert first.question.answer == "outer" and first.question.tolerance == 1
    assert "```" not in first.narration and first.narration.startswith("OUTER")
    assert second.world.empty and second.run is None and second.question is None


@pytest.mark.parametrize(("text", "kind", "count"), [
    ("end", "end", 0), ("move 12", "move", 12), ("expansions 3", "expansions", 3)])
def test_run_points(text, kind, count):
    point = RunPoint.parse(text)
    assert (point.kind, point.count) == (kind, count)


def test_an_event_kind_may_be_a_class_name():
    assert RunPoint.parse("next NodeExpanded").event is NodeExpanded


def test_open_full_and_the_coarse_path_have_short_names():
    assert RunPoint.parse("next full").event is OpenFull
    assert RunPoint.parse("next OpenFull").event is OpenFull
    assert RunPoint.parse("next coarse").event is CoarsePath


@pytest.mark.parametrize(("change", "message"), [
    (("run = \"next outer\"", "run = \"next nothing\""), "unknown event kind 'nothing'"),
    (("planner = ", "plannr = "), "unknown key 'plannr'"),
    (("number = \"outer\"", "number = \"outer\"\ncell = \"frontier\""), "exactly one of"),
    (("{{outer = 1}}", "{{outer=1}}"), "neither"),
    (("params = { n = 6 }", "params = { n = 6"), "not valid TOML"),
    (("title = \"A tiny lesson\"", "name = 1"), "needs title"),
    (("planner = \"limited-astar\"", "planner = \"evil.py:Planner\""), "would run code"),
])
def test_mistakes_are_reported_with_the_line(change, message):
    with pytest.raises(LessonError, match=message) as raised:
        parse_lesson(LESSON.replace(*change), Path("tiny.md"))
    assert str(raised.value).startswith("tiny.md:")


def test_a_choice_answer_must_be_one_of_the_choices():
    text = LESSON.replace('number = "outer"', 'choices = ["a", "b"]\nanswer = "c"')
    with pytest.raises(LessonError, match="must be one of the choices"):
        parse_lesson(text)


def test_markers_are_figures_or_colours():
    assert markers("{{catch planner=rtaa n=100 = 215}} and {{colour OUTER}}") == [
        Figure(Quantity("catch", (("planner", "rtaa"), ("n", "100"))), "215"), Colour("outer")]


def test_rendering_shows_the_quoted_figure_and_the_palette_word():
    text = "OUTER is {{colour outer}}, {{outer = 12}} cells, {{colour nowhere}}."
    assert render(text, {"outer": "purple"}) == "OUTER is purple, 12 cells, nowhere."


@pytest.mark.parametrize(("quoted", "value", "same"), [
    ("183", 183, True), ("183", 184, False), ("1.41", 2 ** 0.5, True), ("1.4", 2 ** 0.5, True),
    ("1.42", 2 ** 0.5, False), ("never", "never", True), ("(3, 4)", (3, 4), True),
    ("(3, 5)", (3, 4), False), ("lots", 3, False)])
def test_a_quoted_figure_matches_to_the_places_it_quotes(quoted, value, same):
    assert matches(quoted, value) is same
