"""The lesson runner: steps, runs to their points, questions, going back, play steps."""

from pathlib import Path

import pytest

from game.engine.episode import Episode
from game.engine.lessons.format import LessonError, load_lesson, parse_lesson
from game.engine.lessons.run import LessonRun
from game.engine.speeds import DEFAULT_SPEED
from planners.events import OuterAdded
from planners.registry import create_planner
from planners.targets import Minimax

MAP = """
..........
..........
..........
..........
..........
"""


def lesson(steps: str, tmp_path: Path | None = None) -> LessonRun:
    text = '+++\ntitle = "test"\n+++\n\nIntro.\n\n' + steps
    path = None
    if tmp_path is not None:
        (tmp_path / "open.txt").write_text("\n".join(" ".join("0" * 6) for _ in range(8)))
        path = tmp_path / "lesson.md"
    return LessonRun(parse_lesson(text, path))


SMALL = '''
## Start
```step
map = "open.txt"
robot = [0, 0]
target = [7, 5]
planner = "limited-astar"
params = { n = 6 }
policy = "stationary"
run = "next outer"
```
The first OUTER cell.

## Search
```step
run = "next path"
[question]
ask = "How many cells did it expand?"
number = "expanded"
hint = "Count the expanded cells."
```
It expanded {{expanded = 9}} cells and put {{outer = 9}} into OUTER.

## Move on
```step
run = "move 3"
```
Three moves: {{moves = 3}}.

## Which way
```step
[question]
ask = "Pick b"
choices = ["a", "b"]
answer = "b"
```
'''


def test_each_step_runs_to_its_point_and_quotes_what_was_computed(tmp_path):
    run = lesson(SMALL, tmp_path)
    assert run.running
    while run.running:  # the front end's timer: the run played on through its Playback
        run.tick(0.05, DEFAULT_SPEED, True)
    assert run.reached
    assert run.next() and run.index == 1
    run.finish()
    assert run.reached and run.asking
    assert all(check.ok for check in run.check_figures()), run.check_figures()


def test_a_run_stops_at_the_event_it_names(tmp_path):
    run = lesson(SMALL, tmp_path)
    run.finish()
    assert len(run.stepper.overlay.outer) == 1


def test_next_is_refused_until_the_question_is_answered_right(tmp_path):
    run = lesson(SMALL, tmp_path)
    run.goto(1)
    run.finish()
    assert not run.next() and run.feedback.text == "Answer the question first."
    wrong = run.answer("3")
    assert not wrong.correct and wrong.text == "Count the expanded cells." and run.index == 1
    right = run.answer(run.right_answer())
    assert right.correct and run.index == 2
    assert [a.correct for a in run.progress.attempts[1]] == [False, True]


def test_a_choice_is_answered_by_number_letter_or_text(tmp_path):
    run = lesson(SMALL, tmp_path)
    run.goto(3)
    assert not run.answer("a").correct
    assert not run.answer("1").correct
    assert run.answer("B").correct


def test_going_back_shows_the_step_as_it_ended(tmp_path):
    run = lesson(SMALL, tmp_path)
    run.goto(2)
    run.finish()
    moved = run.episode.robot
    assert run.episode.moves == 3
    run.goto(3)
    assert run.back() and run.index == 2 and run.reached
    assert run.episode.moves == 3 and run.episode.robot == moved
    assert all(check.ok for check in run.check_figures())


def test_a_paused_run_waits_to_be_started(tmp_path):
    run = lesson(SMALL.replace('run = "next outer"', 'run = "next outer"\npause = true'),
                 tmp_path)
    assert not run.running and not run.tick(5.0, DEFAULT_SPEED, True)
    run.start()
    assert run.running
    for _ in range(1000):
        if run.tick(0.05, DEFAULT_SPEED, True) and run.reached:
            break
    assert run.reached
    assert len(run.stepper.overlay.outer) == 1


def test_a_wrong_figure_is_reported(tmp_path):
    run = lesson(SMALL.replace("{{moves = 3}}", "{{moves = 4}}"), tmp_path)
    run.goto(2)
    run.finish()
    (check,) = run.check_figures()
    assert not check.ok and "computed 3" in str(check)


def test_a_run_that_cannot_reach_its_point_says_why(tmp_path):
    run = lesson(SMALL.replace('run = "move 3"', 'run = "move 500"'), tmp_path)
    run.goto(2)
    run.finish()
    assert not run.reached and "caught" in run.failure


def test_a_missing_optional_world_skips_the_step(tmp_path):
    steps = '## Course\n```step\nmap = "absent.txt.gz"\nrobot = [0, 0]\ntarget = [1, 1]\n' \
            'optional = true\nrun = "end"\n[question]\nask = "?"\nnumber = "moves"\n```\nText.\n'
    run = lesson(steps, tmp_path)
    assert not run.available and not run.asking and "absent.txt.gz is absent" in run.narration()


def test_a_missing_world_that_is_not_optional_is_a_lesson_error(tmp_path):
    steps = '## Course\n```step\nmap = "absent.txt"\nrobot = [0, 0]\ntarget = [1, 1]\n```\n'
    with pytest.raises(LessonError, match="absent"):
        lesson(steps, tmp_path)


def test_headless_figures_run_the_project_itself(tmp_path):
    steps = ('## Compare\n```step\nbuiltin = "arena"\nplanner = "astar"\n```\n'
             '{{catch = 39}} {{catch planner=greedy max_moves=60 = never}} {{n = 6}}\n')
    run = lesson(steps, tmp_path)
    checks = run.check_figures()
    by_hand = Episode(run.scenario.world, create_planner("astar"), Minimax())
    assert by_hand.run().caught and checks[0].value == by_hand.moves
    assert checks[1].value == "never"
    assert checks[2].error is not None and "unknown quantity 'n'" in checks[2].error


def test_evade_the_learner_moves_the_target(tmp_path):
    steps = ('## Evade\n```step\nmap = "open.txt"\nrobot = [0, 0]\ntarget = [7, 5]\n'
             'planner = "astar"\nplay = "evade"\nrun = "end"\n```\nRun!\n## After\nDone.\n')
    run = lesson(steps, tmp_path)
    assert run.play_mode == "evade"
    while run.play_mode:
        assert run.press((1, 0) if run.episode.target[0] < 7 else None)
    assert run.episode.ending.caught and run.reached
    moves = run.episode.moves
    run.next()
    run.back()
    assert run.episode.moves == moves and run.reached  # the learner's moves replayed


def test_race_the_learner_moves_the_robot(tmp_path):
    steps = ('## Race\n```step\nmap = "open.txt"\nrobot = [0, 0]\ntarget = [3, 3]\n'
             'policy = "stationary"\nplay = "race"\nrun = "end"\n```\nGo!\n')
    run = lesson(steps, tmp_path)
    assert not run.press((-1, 0))  # off the map
    assert run.press((1, 1)) and run.press((1, 1))
    assert run.episode.ending.caught and run.episode.moves == 2 and run.play_mode is None


def test_a_search_event_run_point_by_class_name(tmp_path):
    run = lesson(SMALL.replace('"next outer"', '"next OuterAdded"'), tmp_path)
    run.finish()
    assert run.reached and run.step.run.event is OuterAdded


def test_a_run_stops_where_open_becomes_full(tmp_path):
    run = lesson(SMALL.replace('"next outer"', '"next full"').replace(
        "The first OUTER cell.", "Full after {{full_after = 2}} expansions, {{outer = 0}} OUTER."),
        tmp_path)
    assert run.stepper.overlay.full_after is None
    run.finish()
    assert run.reached and run.stepper.overlay.full_after == 2
    assert all(check.ok for check in run.check_figures()), run.check_figures()


def test_after_a_race_the_score_table_puts_the_learner_beside_the_planner_and_the_optimum(tmp_path):
    steps = ('## Race\n```step\nmap = "open.txt"\nrobot = [0, 0]\ntarget = [3, 3]\n'
             'planner = "astar"\nplay = "race"\nrun = "end"\n```\nGo!\n')
    run = lesson(steps, tmp_path)
    assert run.score_table() == []
    for _ in range(20):
        if run.play_mode is None:
            break
        run.press((1, 1))
    table = dict(run.score_table())
    assert table["you"] == f"{run.episode.moves} moves"
    assert table["astar"].endswith("moves") and table["optimum (oracle)"].endswith("moves")
    assert table["your best in this lesson"] == f"{run.episode.moves} moves"
    run.restart_play()
    assert run.episode.moves == 0 and run.play_mode == "race"
    assert dict(run.score_table()) == {}


def test_a_lesson_with_an_unknown_planner_is_refused_when_it_opens(tmp_path):
    steps = SMALL.replace('## Move on\n```step\nrun = "move 3"',
                          '## Move on\n```step\nplanner = "nonsense"\nrun = "move 3"')
    with pytest.raises(LessonError, match="nonsense"):
        lesson(steps, tmp_path)


def test_a_step_that_only_changes_an_absent_world_is_skipped_too(tmp_path):
    steps = ('## Course\n```step\nmap = "absent.txt.gz"\nrobot = [0, 0]\ntarget = [1, 1]\n'
             'optional = true\nrun = "end"\n```\nText.\n'
             '## Larger n\n```step\nparams = { n = 1000 }\nrun = "end"\n```\nMore.\n'
             '## Back home\n```step\nbuiltin = "arena"\n```\nHome.\n')
    run = lesson(steps, tmp_path)
    run.next()
    assert run.index == 1 and not run.available
    run.next()
    assert run.index == 2 and run.available and run.episode.world.grid.width == 40


def test_checking_a_lesson_reports_each_figure_that_differs_with_its_line(tmp_path):
    from game.engine.lessons.check import check_lesson

    (tmp_path / "open.txt").write_text("\n".join(" ".join("0" * 6) for _ in range(8)))
    text = '+++\ntitle = "test"\n+++\n' + SMALL.replace("{{moves = 3}}", "{{moves = 4}}")
    (tmp_path / "lesson.md").write_text(text)
    problems, notes = check_lesson(load_lesson(tmp_path / "lesson.md"))
    assert notes == []
    (problem,) = problems
    assert problem.step == 3 and problem.line == text.splitlines().index("## Move on") + 1
    assert "{{moves = 4}}: computed 3" in str(problem)
