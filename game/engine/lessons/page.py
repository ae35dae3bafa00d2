"""What the narration panel shows for the open step, as Markdown, for both front ends.

One text for both, so the desktop game and the terminal app never tell a learner different
things: where they are in the lesson, the narration, the question and its choices, the
verdict on the last answer, the score table after a play step, and what to press next (the
front end names its own keys).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from game.engine.lessons.figures import render
from game.engine.lessons.run import LessonRun
from game.engine.palette import palette


@dataclass(frozen=True)
class Keys:
    """How a front end's keys are named in the panel."""

    next: str
    back: str
    start: str
    evade: str
    race: str
    restart: str


def colour_words() -> dict[str, str]:
    """What ``{{colour NAME}}`` says: the palette's word for a layer (``open``, ``outer``...),
    for the heat map of learned h (``learned``) and for a lesson's frame (``highlight``)."""
    project = palette()
    words = {layer.name.lower(): look.word for layer, look in project.looks.items()}
    heat = project.mark_words
    words["learned"] = f"{heat['heat_low']} (low) to {heat['heat_high']} (high)"
    words["highlight"] = heat["highlight"]
    return words


def page(run: LessonRun, keys: Keys, choices: bool = True) -> str:
    """The panel's Markdown for the step that is open; ``choices=False`` leaves the choices
    out, for a front end that shows them as widgets of its own."""
    step = run.step
    asked = sum(1 for s in run.lesson.steps if s.question is not None)
    header = f"**{run.lesson.title}**, step {run.index + 1} of {run.count}"
    if asked:
        header += f", questions answered {len(run.progress.solved)} of {asked}"
    words = colour_words()
    parts = [header, f"## {step.title}", run.narration(words), _figures(run)]
    parts += _question(run, choices, words)
    if run.feedback is not None:
        mark = "Right" if run.feedback.correct else "Not yet"
        text = run.feedback.text.removeprefix("Right.").strip() if run.feedback.correct \
            else run.feedback.text
        parts.append(f"> **{mark}.** {_escaped(render(text, words))}".rstrip())
    table = run.score_table()
    if table:
        parts.append("| | moves |\n|---|---|\n" + "\n".join(f"| {a} | {b} |" for a, b in table))
    parts.append(f"*{_status(run, keys)}*")
    return "\n\n".join(part for part in parts if part)


def _figures(run: LessonRun) -> str:
    """What the watch panel would show: moves so far and the sizes of the drawn search, so a
    learner can read what a question asks about."""
    if run.stepper is None:  # the step's world is absent: it is skipped
        return ""
    sizes = run.stepper.overlay.sizes()
    return (f"Moves: {run.episode.moves} · EXPANDED {sizes['expanded']} · "
            f"OPEN {sizes['open']} · OUTER {sizes['outer']}")


def _question(run: LessonRun, choices: bool, words: dict[str, str]) -> list[str]:
    question = run.step.question
    if question is None or not run.available or not run.reached:
        return []
    solved = run.index in run.progress.solved
    lines = [f"**Question.** {_escaped(render(question.ask, words))}"]
    if question.kind == "choice":
        if choices:
            lines.append("\n".join(f"{i}. {_escaped(c)}"
                                    for i, c in enumerate(question.choices, 1)))
        how = "Press the number of your answer, or click it."
    elif question.kind == "number":
        how = "Type the number and press Enter."
    else:
        how = "Click the cell on the map."
    if not solved:
        lines.append(f"*{how}*")
    return lines


def _escaped(text: str) -> str:
    """Plain text from a question (a TOML string) as Markdown: "A*" must not start emphasis."""
    return re.sub(r"([\\*_`])", r"\\\1", text)


def _status(run: LessonRun, keys: Keys) -> str:
    if run.failure is not None:
        return f"This step could not run: {run.failure}. {keys.next}: go on."
    if run.playing == "evade":
        return f"Your move: {keys.evade}. {keys.restart}: start again."
    if run.playing == "race":
        return f"Your move: {keys.race}. {keys.restart}: start again."
    if run.available and not run.started:
        return f"{keys.start}: start. {keys.back}: back."
    if run.running:
        return f"Running... {keys.next}: skip to the end of this step."
    if run.asking:
        return f"Answer the question to go on. {keys.back}: back."
    if run.at_last:
        return f"The end of the lesson. {keys.back}: back."
    return f"{keys.next}: next step. {keys.back}: back."
