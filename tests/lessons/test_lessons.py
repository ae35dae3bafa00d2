"""Every lesson under lessons/, played through headlessly: each world loads, each run reaches
its point, each quoted figure is what the project computes, each question takes a wrong answer
(with a hint) and then the right one."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from game.engine.lessons.figures import MARKER, Quantity, colours, figures
from game.engine.lessons.format import load_lesson
from game.engine.lessons.page import colour_words
from game.engine.lessons.run import LessonRun
from tests.lessons.play import play_step, wrong_answer

LESSONS = sorted((Path(__file__).resolve().parents[2] / "lessons").glob("[0-9]*.md"))
#: A number in prose outside a marker. Single digits of the rules, a setting the text gives
#: (``n = 300``) and map names (``map5``) are allowed unmarked; every other number is a figure.
FIGURE = re.compile(r"(?<![\w.])(?<!n = )\d+(?:\.\d+)?")


def test_the_course_has_at_least_eight_lessons_numbered_in_order():
    assert len(LESSONS) >= 8
    assert [p.name[:2] for p in LESSONS] == [f"{i:02d}" for i in range(1, len(LESSONS) + 1)]


def _prose(text: str) -> str:
    """Narration without markers, inline code, code blocks and headings."""
    text = re.sub(r"```.*?```", "", text, flags=re.DOTALL)
    text = re.sub(r"`[^`]*`", "", text)
    text = MARKER.sub("", text)
    return "\n".join(line for line in text.splitlines() if not line.startswith("#"))


def _texts(step) -> str:
    """Everything of a step the learner reads: narration and question."""
    question = step.question
    extra = [] if question is None else [*question.texts(), *question.choices]
    return "\n".join([step.narration, step.after, *extra])


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_every_figure_in_the_prose_is_marked(path):
    lesson = load_lesson(path)
    for step in lesson.steps:
        loose = [n for n in FIGURE.findall(_prose(lesson.intro + "\n" + _texts(step)))
                 if len(n) > 1]
        assert not loose, f"{path.name}, step {step.title!r}: mark {loose} as {{{{quantity = value}}}}"


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_no_step_gives_its_own_answer_away(path):
    """The narration a learner reads before answering never quotes the number asked for, and a
    highlight never marks the cell to click (the explanation shown after may)."""
    for step in load_lesson(path).steps:
        question = step.question
        if question is None or question.kind == "choice":
            continue
        asked = Quantity.parse(question.answer)
        before = "\n".join((step.narration, step.after, question.ask, question.hint))
        assert asked not in [f.quantity for f in figures(before)], (path.name, step.title)
        assert question.answer not in step.highlight, (path.name, step.title)


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_every_answer_says_why(path):
    """Right or wrong, the learner is told why: every question explains its right answer, and
    a choice question gives a reason for each choice (or a hint for every wrong one)."""
    for step in load_lesson(path).steps:
        question = step.question
        if question is None:
            continue
        assert question.explain or question.why, (path.name, step.title, "no explain")
        assert question.hint or question.why, (path.name, step.title, "no hint nor why")


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_a_claim_that_the_limit_binds_or_not_is_a_checked_figure(path):
    """"The limit never binds" is a claim about every search of a run: a step that makes it
    quotes ``full_searches`` (the searches in which OPEN became full), so --check recomputes it."""
    for step in load_lesson(path).steps:
        text = _texts(step)
        if re.search(r"\bbind", text):
            assert "full_searches" in text, (path.name, step.title)


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_every_colour_named_is_one_the_front_ends_draw(path):
    lesson = load_lesson(path)
    named = {c.name for step in lesson.steps
             for c in colours(lesson.intro + step.narration + step.after)}
    assert named <= set(colour_words()), named - set(colour_words())


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_every_lesson_plays_through(path):
    run = LessonRun(load_lesson(path))
    questions = asked = 0  # answered; asked by the steps whose world is here
    while True:
        if not run.available:
            if run.at_last:
                break
            run.next()
            continue
        asked += run.step.question is not None
        play_step(run)
        assert run.reached, f"{path.name}, step {run.index + 1}: {run.failure}"
        bad = [str(c) for c in run.check_figures() if not c.ok]
        assert not bad, f"{path.name}, step {run.index + 1} {run.step.title!r}: {bad}"
        last = run.at_last
        if run.asking:
            questions += 1
            index = run.index
            assert not run.answer(wrong_answer(run)).correct and run.index == index
            assert run.feedback is not None and run.feedback.text
            assert run.answer(run.right_answer()).correct
            assert run.index == index + (0 if last else 1)
            if last:
                break
            continue
        if last:
            break
        assert run.next()
    # Every question of a step that plays was answered; the lesson as written asks two or more
    # (without ../shared its optional steps on the course maps are skipped, with their questions).
    assert questions == asked
    assert sum(step.question is not None for step in run.lesson.steps) >= 2
    assert len(run.progress.solved) == questions
