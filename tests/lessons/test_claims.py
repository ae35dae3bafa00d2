"""Every claim a lesson makes is a checked quantity: the kinds of figure a teacher needs to
state what happens on a scene (each search's expansions, whether the node limit ever bound,
the cells visited and learned, moves at several n) are recomputed by ``--check``, which fails
on a lesson edited to state a false one."""

from __future__ import annotations

from pathlib import Path

import pytest

from game.engine.lessons.check import check_lesson
from game.engine.lessons.format import parse_lesson

REPO = Path(__file__).resolve().parents[2]
#: Lesson 3's scene (the paper's n = 6 picture): small, so each run takes a moment.
CLAIMS = '''+++
title = "Claims"
+++

## The paper's n on its own picture

```step
scenario = "{scenario}"
run = "end"
```

With n = 6 each search drains OPEN: the searches expand {{{{search_expansions = {expansions}}}}}
nodes, {{{{total_expansions = 60}}}} in all over {{{{searches = 7}}}} searches, and the limit
binds in {{{{full_searches = 7}}}} of them. With n = 100000 it {{{{full_searches n=100000 = {never}}}}}
binds. Moves at several n: {{{{catch n=6,10,100 = {several}}}}}. The robot stood on
{{{{run_visited = 15}}}} cells and learned nothing ({{{{run_learned = 0}}}}).
'''
TRUE = {"expansions": "9, 9, 9, 9, 8, 8, 8", "never": "0", "several": "15, 11, 10"}


def _check(tmp_path: Path, **changes: str) -> list[str]:
    path = tmp_path / "claims.md"
    scenario = (REPO / "maps" / "node-limit.toml").as_posix()
    path.write_text(CLAIMS.format(scenario=scenario, **{**TRUE, **changes}), encoding="utf-8")
    problems, _ = check_lesson(parse_lesson(path.read_text(encoding="utf-8"), path))
    return [problem.text for problem in problems]


def test_true_claims_pass(tmp_path):
    assert _check(tmp_path) == []


@pytest.mark.parametrize(("change", "quoted"), [
    ({"expansions": "6, 6, 6, 6, 6, 6, 6"}, "search_expansions = 6, 6"),  # "up to n expansions"
    ({"several": "15, 15, 15"}, "catch n=6,10,100"),
])
def test_a_false_figure_fails_the_check(tmp_path, change, quoted):
    problems = _check(tmp_path, **change)
    assert len(problems) == 1 and quoted in problems[0]


def test_a_false_never_binds_fails_the_check(tmp_path):
    """"With n = 100000 it never binds" is true; the same sentence about n = 6 is not."""
    path = tmp_path / "claims.md"
    text = CLAIMS.format(scenario=(REPO / "maps" / "node-limit.toml").as_posix(), **TRUE)
    path.write_text(text.replace("full_searches n=100000", "full_searches n=6"), encoding="utf-8")
    problems, _ = check_lesson(parse_lesson(path.read_text(encoding="utf-8"), path))
    assert [p.text for p in problems] == ["quotes {{full_searches n=6 = 0}}: computed 7"]


def test_a_learner_who_skips_the_evade_step_has_no_score_to_give():
    """Lesson 8 asks for the learner's own score: skipping the play step is not "0 moves"."""
    from game.engine.lessons.format import load_lesson
    from game.engine.lessons.run import LessonRun

    run = LessonRun(load_lesson(REPO / "lessons" / "08-play.md"))
    assert run.play_mode == "evade"
    run.next()  # skip the evade step without playing
    verdict = run.answer("0")
    assert not verdict.correct and "play the step before this one to its end" in verdict.text
    assert run.index == 1
