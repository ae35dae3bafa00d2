"""The lesson page both front ends show: where the learner is, the question, the verdict."""

from pathlib import Path

from game.engine.lessons.format import load_lesson
from game.engine.lessons.page import Keys, colour_words, page
from game.engine.lessons.run import LessonRun
from game.engine.palette import palette
from planners.maps.grid import Cell

LESSONS = Path(__file__).resolve().parents[2] / "lessons"
KEYS = Keys(next="N", back="B", start="S", evade="arrows", race="digits", restart="R",
            cancel="Esc")


def test_the_page_says_where_the_learner_is_and_what_to_press():
    run = LessonRun(load_lesson(LESSONS / "01-astar.md"))
    run.finish()
    text = page(run, KEYS)
    assert "step 1 of 4, questions answered 0 of 4" in text
    assert "**Question.** The robot's cell has just been expanded" in text
    assert "Type the number and press Enter." in text and "Answer the question to go on." in text
    run.answer("3")
    assert "> **Not yet.** Expanding a cell" in page(run, KEYS)
    run.answer(run.right_answer())
    text = page(run, KEYS)
    assert "questions answered 1 of 4" in text and "> **Right.**" in text


def test_the_page_shows_the_figures_a_question_asks_about():
    run = LessonRun(load_lesson(LESSONS / "01-astar.md"))
    run.finish()
    sizes = run.stepper.overlay.sizes()
    assert (f"Moves: 0 · visited 1 · EXPANDED {sizes['expanded']} · OPEN {sizes['open']} · "
            f"OUTER {sizes['outer']} · expansions 1") in page(run, KEYS)


def test_choices_are_listed_unless_the_front_end_shows_its_own():
    run = LessonRun(load_lesson(LESSONS / "02-replan.md"))
    target_next: Cell = run.right_answer()
    run.answer(target_next)
    run.finish()
    assert "1. Yes: the target only moved one cell" in page(run, KEYS)
    assert "1. Yes" not in page(run, KEYS, choices=False)


def test_colour_words_are_the_palettes():
    words = colour_words()
    for layer, look in palette().looks.items():
        assert words[layer.name.lower()] == look.word
    assert palette().mark_words["heat_high"] in words["learned"]


def test_the_title_is_escaped_so_a_star_shows_as_a_star():
    run = LessonRun(load_lesson(LESSONS / "01-astar.md"))
    assert page(run, KEYS).startswith("**How A\\* searches**, step 1")


def test_a_verdict_shows_under_its_own_question_only():
    run = LessonRun(load_lesson(LESSONS / "01-astar.md"))
    run.finish()
    run.answer(run.right_answer())
    text = page(run, KEYS)
    heading = text.index("## Which cell is next?")
    earlier = text.index("**Step 1's question.** The robot's cell has just been expanded")
    assert earlier < text.index("> **Right.**") < heading
    assert "> **" not in text[heading:]
    run.answer("0,0")
    text = page(run, KEYS)
    assert "Step 1's question" not in text
    assert text.index("**Question.** Click a cell") < text.index("> **Not yet.**")


def test_colour_words_follow_the_active_theme():
    light, dark = colour_words("light"), colour_words("dark")
    assert light["coarse_blocked"] == "beige" and dark["coarse_blocked"] == "dark grey"
    assert light["learned"] == "pale purple (low) to purple (high)"
    assert dark["learned"] == "dark purple (low) to light purple (high)"
    assert dark["open"] == light["open"] == "green"
