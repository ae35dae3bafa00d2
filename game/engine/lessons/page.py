"""What the narration panel shows for the open step, as Markdown, for both front ends.

One text for both, so the desktop game and the terminal app never tell a learner different
things: where they are in the lesson, the narration, the question and its choices, the
verdict on the last answer, the score table after a play step, and what to press next (the
front end names its own keys).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from game.engine.lessons.figures import Quantity, render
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
    cancel: str


def colour_words(theme: str = "light") -> dict[str, str]:
    """What ``{{colour NAME}}`` says in ``theme``: the palette's word for a layer (``open``,
    ``outer``...), for the heat map of learned h (``learned``) and for a lesson's frame
    (``highlight``), as that theme draws them."""
    project = palette()
    words = {layer.name.lower(): look.word_in(theme) for layer, look in project.looks.items()}
    low, high = (project.mark_word(mark, theme) for mark in ("heat_low", "heat_high"))
    words["learned"] = f"{low} (low) to {high} (high)"
    words["highlight"] = project.mark_word("highlight", theme)
    return words


def page(run: LessonRun, keys: Keys, choices: bool = True, theme: str = "light",
         working: str | None = None, stoppable: bool = False) -> str:
    """The panel's Markdown for the step that is open; ``choices=False`` leaves the choices
    out, for a front end that shows them as widgets of its own; colours are named as
    ``theme`` draws them; ``working``: what is being computed (the controller's line), and
    whether the cancel key stops it."""
    step = run.step
    asked = sum(1 for s in run.lesson.steps if s.question is not None)
    header = f"**{_escaped(run.lesson.title)}**, step {run.index + 1} of {run.count}"
    if asked:
        header += f", questions answered {len(run.progress.solved)} of {asked}"
    words = colour_words(theme)
    parts = [header, *_earlier_verdict(run, words), f"## {_escaped(step.title)}",
             run.narration(words)]
    if step.after and run.available and run.reached:
        parts.append(render(step.after, words))
    parts.append(_figures(run))
    parts += _question(run, choices, words)
    if run.feedback is not None and run.feedback.step in (None, run.index):
        parts.append(_verdict(run.feedback.correct, run.feedback.text, words))
    table = run.score_table()
    if table:
        parts.append("| | moves |\n|---|---|\n" + "\n".join(f"| {a} | {b} |" for a, b in table))
    status = _status(run, keys) if working is None else (
        f"{working} {keys.cancel}: stop." if stoppable else working)
    parts.append(f"*{status}*")
    return "\n\n".join(part for part in parts if part)


def _verdict(correct: bool, text: str, words: dict[str, str]) -> str:
    mark = "Right" if correct else "Not yet"
    shown = text.removeprefix("Right.").strip() if correct else text
    return f"> **{mark}.** {_escaped(render(shown, words))}".rstrip()


def _earlier_verdict(run: LessonRun, words: dict[str, str]) -> list[str]:
    """A right answer moves the lesson on: its verdict stays in sight, under its own question
    repeated, above the new step (never under the new step's question)."""
    feedback = run.feedback
    if feedback is None or feedback.step is None or feedback.step == run.index:
        return []
    question = run.lesson.steps[feedback.step].question
    if question is None:
        return []
    asked = _escaped(render(question.ask, words))
    return [f"**Step {feedback.step + 1}'s question.** {asked}",
            _verdict(feedback.correct, feedback.text, words)]


def _figures(run: LessonRun) -> str:
    """The readouts a question may ask about, in both front ends: moves so far, cells the
    robot has stood on, the sizes of the drawn search, its expansions, the searches played and
    the largest, when OPEN became full, learned h and the de-sized map's path."""
    if run.stepper is None:  # the step's world is absent: it is skipped
        return ""
    overlay, facts = run.stepper.overlay, run.facts
    sizes = overlay.sizes()
    shown = [f"Moves: {run.episode.moves}", f"visited {facts.value(Quantity('visited'))}",
             f"EXPANDED {sizes['expanded']}", f"OPEN {sizes['open']}",
             f"OUTER {sizes['outer']}", f"expansions {facts.value(Quantity('expansions'))}"]
    searched = [r.expansions for r in run.episode.rounds if r.expansions]
    if searched:
        shown.append(f"searches {len(searched)}, the largest {max(searched)} expansions")
    if overlay.full_after is not None:
        shown.append(f"OPEN full after {overlay.full_after} expansions")
    learned = facts.value(Quantity("learned"))
    if learned:
        shown.append(f"learned h {learned}")
    if overlay.coarse_block:
        shown.append(f"small-map path {max(0, len(overlay.coarse_path) - 1)} steps")
    return " · ".join(shown)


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
    if run.play_mode == "evade":
        return f"Your move: {keys.evade}. {keys.restart}: start again."
    if run.play_mode == "race":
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
