"""A printable handout of a lesson, for the teacher: made from the lesson and its checked
figures, never typed apart from it.

:func:`build_handout` plays the lesson through as ``--check`` does (and refuses a lesson whose
figures are not all as quoted: a handout must not print a false figure), and collects what a
class needs: objectives, a timing for a 50-minute class, each step's narration, its question
(the student copy leaves room to answer) and its answer with the reasons (the instructor
copy), and the commands to run. :func:`handout_html` renders it as one HTML page with print
styles.
"""

from __future__ import annotations

import html
from dataclasses import dataclass

from markdown_it import MarkdownIt

from game.engine.lessons import answers
from game.engine.lessons.check import check_lesson, play_to_point
from game.engine.lessons.figures import format_value, render
from game.engine.lessons.format import Lesson, LessonError
from game.engine.lessons.page import colour_words
from game.engine.lessons.quantities import CELL_SETS
from game.engine.lessons.run import LessonRun

CLASS_MINUTES = 50
#: Minutes of the class before and after the steps: the introduction, and the wrap-up.
OPENING, CLOSING = 5, 5


@dataclass(frozen=True)
class HandoutQuestion:
    ask: str
    choices: tuple[str, ...]
    answer: str
    why_right: str
    why_choices: tuple[str, ...]
    hint: str


@dataclass(frozen=True)
class HandoutStep:
    number: int
    title: str
    minutes: int
    narration: str  # Markdown, figures and colours rendered (the light theme: paper)
    after: str
    question: HandoutQuestion | None
    skipped: str | None  # why the step's world was absent where the handout was made


@dataclass(frozen=True)
class Handout:
    number: str
    title: str
    intro: str
    objectives: tuple[str, ...]
    steps: tuple[HandoutStep, ...]
    commands: tuple[str, ...]


def build_handout(lesson: Lesson, spec: str) -> Handout:
    """The handout of ``lesson`` (opened as ``spec``: its number or its file, for the
    commands). Raises LessonError when a figure of the lesson is not as quoted."""
    problems, _ = check_lesson(lesson)
    if problems:
        raise LessonError(f"{lesson.path}: no handout of a lesson whose check fails "
                          f"({len(problems)} problems; run intercept lesson {spec} --check)")
    words = colour_words("light")
    run = LessonRun(lesson, time_limit=None)
    minutes = _timing(lesson)
    steps = []
    for index, step in enumerate(lesson.steps):
        run.goto(index)
        question = None
        if run.available:
            play_to_point(run)
            if step.question is not None:
                question = _question(run, words)
        steps.append(HandoutStep(index + 1, step.title, minutes[index],
                                 render(step.narration, words), render(step.after, words),
                                 question, run.missing))
    number = lesson.path.name[:2] if lesson.path is not None else spec
    return Handout(number, lesson.title, render(lesson.intro, words), _objectives(lesson),
                   tuple(steps), _commands(lesson, spec))


def _question(run: LessonRun, words: dict[str, str]) -> HandoutQuestion:
    question = run.step.question
    assert question is not None
    right = run.right_answer()
    shown = format_value(right) if isinstance(right, tuple) else str(right)
    if question.kind == "cell" and question.answer in CELL_SETS:
        shown = f"{shown}, or any cell of {question.answer.replace('_', ' ')}"
    elif question.kind == "number" and question.tolerance:
        shown = f"{shown} (accepted within {question.tolerance:g})"
    return HandoutQuestion(
        render(question.ask, words), question.choices, shown,
        render(answers.why_right(question), words),
        tuple(render(w, words) for w in question.why), render(question.hint, words))


def _timing(lesson: Lesson) -> list[int]:
    """Minutes per step of a 50-minute class: a step with a question counts double, a play
    step triple; the minutes left after the opening and the closing are shared in proportion
    (whole minutes, at least one each, the rest to the first steps)."""
    weights = [3 if s.world.play else 2 if s.question is not None else 1 for s in lesson.steps]
    available = CLASS_MINUTES - OPENING - CLOSING
    minutes = [max(1, available * w // sum(weights)) for w in weights]
    for k in range(available - sum(minutes)):
        minutes[k % len(minutes)] += 1
    return minutes


def _objectives(lesson: Lesson) -> tuple[str, ...]:
    """What each student should be able to answer, and explain, by the end: the front
    matter's ``objectives`` if the lesson gives them, else its questions."""
    return lesson.objectives or tuple(step.question.ask for step in lesson.steps
                                      if step.question is not None)


def _commands(lesson: Lesson, spec: str) -> tuple[str, ...]:
    commands = [f"intercept lesson {spec}", f"intercept tui --lesson {spec}",
                f"intercept lesson {spec} --present   (projector)",
                f"intercept serve --lesson {spec} --present   (the class in a browser)",
                f"intercept lesson {spec} --check   (before class: every figure recomputed)"]
    if any("intercept check" in step.narration for step in lesson.steps):
        commands.append("intercept check my_planner.py:MyPlanner   (a student's planner)")
    return tuple(commands)


# -- HTML --------------------------------------------------------------------------------------

STYLE = """
body { font: 12pt/1.45 "DejaVu Sans", Arial, sans-serif; max-width: 46em; margin: 2em auto;
       color: #111; }
h1 { font-size: 20pt; margin-bottom: 0.2em; } h2 { font-size: 14pt; margin-top: 1.4em; }
.meta { color: #444; } .minutes { float: right; color: #444; font-weight: normal; }
.question { border: 1px solid #888; padding: 0.6em 0.9em; margin: 0.8em 0; }
.answer-space { height: 4.5em; border-bottom: 1px dotted #888; }
.answer { background: #eef5ee; padding: 0.5em 0.9em; } .why { color: #333; }
table { border-collapse: collapse; } td, th { border: 1px solid #999; padding: 0.2em 0.5em; }
pre, code { font-family: "DejaVu Sans Mono", monospace; font-size: 10.5pt; }
@media print {
  body { margin: 0; max-width: none; font-size: 11pt; }
  h2 { break-after: avoid; } .question, .answer, table { break-inside: avoid; }
  .no-print { display: none; }
  @page { size: A4; margin: 18mm 16mm; }
}
"""


def handout_html(handout: Handout, instructor: bool) -> str:
    """One page: the student copy, or with ``instructor`` the answers and their reasons."""
    md = MarkdownIt("commonmark").enable("table")
    copy = "instructor copy" if instructor else "student copy"
    parts = [f"<h1>{handout.number}. {html.escape(handout.title)}</h1>",
             f'<p class="meta">Intercept lesson {handout.number}, {copy}. A class of '
             f"{CLASS_MINUTES} minutes.</p>", md.render(handout.intro),
             "<h2>Objectives</h2><p>By the end, each student can answer, and explain:</p><ul>"
             + "".join(f"<li>{html.escape(o)}</li>" for o in handout.objectives) + "</ul>",
             "<h2>Timing</h2><table><tr><th>minutes</th><th>part</th></tr>"
             f"<tr><td>{OPENING}</td><td>introduction, the commands below</td></tr>"
             + "".join(f"<tr><td>{s.minutes}</td><td>{s.number}. {html.escape(s.title)}</td></tr>"
                       for s in handout.steps)
             + f"<tr><td>{CLOSING}</td><td>wrap-up: the answers, questions from the class</td>"
             "</tr></table>",
             "<h2>Commands</h2><pre>" + "\n".join(html.escape(c) for c in handout.commands)
             + "</pre>"]
    for step in handout.steps:
        parts.append(f'<h2>{step.number}. {html.escape(step.title)} '
                     f'<span class="minutes">{step.minutes} min</span></h2>')
        if step.skipped:
            parts.append(f"<p><em>Not played here: {html.escape(step.skipped)}.</em></p>")
        parts.append(md.render(step.narration))
        if step.after:
            parts.append(md.render(step.after) if instructor else "")
        if step.question is not None:
            parts.append(_question_html(step.question, instructor))
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(handout.title)} ({copy})</title><style>{STYLE}</style>"
            "</head><body>\n" + "\n".join(p for p in parts if p) + "\n</body></html>\n")


def _question_html(question: HandoutQuestion, instructor: bool) -> str:
    lines = [f'<div class="question"><p><strong>Question.</strong> {html.escape(question.ask)}'
             "</p>"]
    if question.choices:
        lines.append("<ol>" + "".join(f"<li>{html.escape(c)}</li>" for c in question.choices)
                     + "</ol>")
    if not instructor:
        lines.append('<div class="answer-space"></div></div>')
        return "".join(lines)
    lines.append(f'<div class="answer"><p><strong>Answer:</strong> {html.escape(question.answer)}'
                 "</p>")
    if question.why_right:
        lines.append(f'<p class="why"><strong>Why:</strong> {html.escape(question.why_right)}</p>')
    for choice, why in zip(question.choices, question.why_choices, strict=False):
        lines.append(f'<p class="why"><em>{html.escape(choice)}</em>: {html.escape(why)}</p>')
    if question.hint:
        lines.append(f'<p class="why"><strong>Hint for a wrong answer:</strong> '
                     f"{html.escape(question.hint)}</p>")
    return "".join(lines) + "</div></div>"
