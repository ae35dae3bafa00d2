"""Checking a student's planner against the paper's, step by step (lesson 11, and grading).

``check_planner("my_planner.py:MyPlanner")`` plays the student's planner (in a guarded worker
process: it is students' code) and ``limited-astar`` side by side on the same scenes, move by
move, and compares each search where it matters: the moment *Full* became true (after how many
expansions, and what OPEN and OUTER held then), the chosen node, the planned path, the move,
and at the end the moves to catch. Each scene reports the first place where the two differ.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from game.engine.episode import Episode
from game.engine.guard import Limits, planner_factory
from game.engine.overlay import SearchOverlay
from game.engine.session import build_episode
from intercept.lesson_files import HERE
from intercept.suites import COURSE_MAPS, SuiteError, course_scenes
from planners.errors import InterceptError
from planners.events import Event, FrontierChosen, OpenFull, PathPlanned
from planners.maps.scenario import Scenario, load_scenario
from planners.registry import create_planner

REFERENCE = "limited-astar"
#: One planning call of a submission: as long as the bench allows, in its own worker.
CHECK_LIMITS = Limits()
#: The course scenes a planner is checked on after the lesson's own small room.
COURSE_SCENES = ("map0", "map2", "map5")
#: The project's maps: installed beside this package, or maps/ of a clone.
PROJECT_MAPS = next((p for p in (HERE / "maps", HERE.parent / "maps") if p.is_dir()),
                    HERE / "maps")


@dataclass(frozen=True)
class CheckScene:
    name: str
    scenario: Scenario


@dataclass(frozen=True)
class SceneResult:
    """One scene: ``mismatch`` is the first difference (None: the same all the way), found in
    limited-astar's search number ``search`` (None: at a move it made without searching, or at
    the end)."""

    scene: str
    moves: int
    searches: int
    mismatch: str | None = None
    search: int | None = None

    @property
    def ok(self) -> bool:
        return self.mismatch is None


@dataclass
class CheckReport:
    """What ``check_planner`` found, scene by scene; ``notes`` say which scenes were skipped."""

    spec: str
    results: list[SceneResult] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return bool(self.results) and all(result.ok for result in self.results)

    def lines(self) -> list[str]:
        shown = []
        for result in self.results:
            verdict = ("same as limited-astar" if result.ok else f"differs: {result.mismatch}")
            shown.append(f"{self.spec}: {result.scene}: {verdict} (moves: {result.moves}, "
                         f"searches compared: {result.searches})")
        return shown + [f"{self.spec}: {note}" for note in self.notes]


@dataclass(frozen=True)
class Milestones:
    """What one search did at the points the paper defines."""

    expansions: int
    full_after: int | None = None
    open_at_full: frozenset = frozenset()
    outer_at_full: frozenset = frozenset()
    chosen: Any = None
    path: tuple = ()


def default_scenes(course_maps: Path | None = None) -> tuple[list[CheckScene], list[str]]:
    """The lesson's node-limit room (n = 6) and the course's map0, map2 and map5 (n = 300);
    the course maps are skipped, with a note, when they are absent."""
    room = load_scenario(PROJECT_MAPS / "node-limit.toml")
    scenes = [CheckScene("node-limit", room)]
    notes: list[str] = []
    try:
        for bench in course_scenes(course_maps, list(COURSE_SCENES)):
            scenario = Scenario(world=bench.world(), map_path=bench.map_path)
            scenes.append(CheckScene(bench.name, scenario.overridden(
                planner=REFERENCE, policy="minimax")))
    except SuiteError as error:
        where = course_maps or COURSE_MAPS
        notes.append(f"{', '.join(COURSE_SCENES)} skipped: {error} (looked in {where})")
    return scenes, notes


def check_planner(spec: str, scenes: Sequence[CheckScene] | None = None,
                  limits: Limits = CHECK_LIMITS) -> CheckReport:
    """Compare the planner ``spec`` (``file.py:Class``, or a registered name) with
    ``limited-astar`` on ``scenes`` (by default :func:`default_scenes`)."""
    report = CheckReport(spec)
    if scenes is None:
        scenes, report.notes = default_scenes()
    for scene in scenes:
        report.results.append(_check_scene(spec, scene, limits))
    return report


def _check_scene(spec: str, scene: CheckScene, limits: Limits) -> SceneResult:
    scenario = scene.scenario
    n = int(scenario.planner_params.get("n", 300))
    reference = build_episode(scenario, planner=create_planner(REFERENCE, n=n), rewindable=False)
    try:
        student_planner = planner_factory(limits, isolate=True)(spec, n=n)
    except InterceptError as error:
        return SceneResult(scene.name, 0, 0, f"cannot start it: {error}")
    student = build_episode(scenario, planner=student_planner, rewindable=False)
    searches = 0
    try:
        for move, (theirs, yours) in enumerate(_lockstep(reference, student), 1):
            assert theirs is not None, reference.ending  # the project's own planner
            number = searches + 1 if theirs.expansions > 0 else None
            if yours is None:
                assert student.ending is not None
                return SceneResult(scene.name, move - 1, searches,
                                   f"move {move}: your planner stopped: {student.ending.reason}",
                                   number)
            searches += theirs.expansions > 0
            found = _difference(theirs, yours)
            if found is not None:
                return SceneResult(scene.name, move - 1, searches, f"move {move}: {found}", number)
            if reference.robot != student.robot:
                return SceneResult(scene.name, move, searches,
                                   f"move {move}: limited-astar moves to {reference.robot}, "
                                   f"yours to {student.robot}", number)
        if reference.moves != student.moves or reference.ending != student.ending:
            return SceneResult(scene.name, reference.moves, searches,
                               f"limited-astar ends after {reference.moves} moves "
                               f"({_reason(reference)}), yours after {student.moves} "
                               f"({_reason(student)})")
        return SceneResult(scene.name, reference.moves, searches)
    finally:
        close = getattr(student_planner, "close", None)  # a worker process: end it now
        if close is not None:
            close()


def _lockstep(reference: Episode, student: Episode
              ) -> Iterator[tuple[Milestones | None, Milestones | None]]:
    """Each move's search milestones of both episodes (None: that planner failed), until
    either episode ends."""
    while not reference.finished and not student.finished:
        yield _play(reference), _play(student)


def _play(episode: Episode) -> Milestones | None:
    """Play one move, recording where its search passed the paper's milestones."""
    pending = episode.begin(record=True)
    events = pending.step(None)
    expansions = pending.expansions
    episode.commit()
    if pending.error is not None:
        return None
    return _milestones(events, expansions)


def _milestones(events: list[Event], expansions: int) -> Milestones:
    overlay = SearchOverlay()
    found: dict[str, Any] = {}
    for event in events:
        overlay.apply(event)
        if isinstance(event, OpenFull) and "full_after" not in found:
            found.update(full_after=event.expanded, open_at_full=frozenset(overlay.open),
                         outer_at_full=frozenset(overlay.outer))
        elif isinstance(event, FrontierChosen):
            found["chosen"] = event.cell
        elif isinstance(event, PathPlanned):
            found["path"] = event.cells
    return Milestones(expansions, **found)


def _difference(theirs: Milestones, yours: Milestones) -> str | None:
    """The first milestone where the searches differ, said in a sentence."""
    if (theirs.expansions == 0) != (yours.expansions == 0):
        who = "limited-astar searches" if theirs.expansions else "you search"
        return f"{who} here, the other follows its path"
    if theirs.full_after != yours.full_after:
        return (f"Full became true after {_count(theirs.full_after)} in limited-astar, after "
                f"{_count(yours.full_after)} in yours")
    for name in ("open_at_full", "outer_at_full"):
        mine, ref = getattr(yours, name), getattr(theirs, name)
        if mine != ref:
            label = name.split("_")[0].upper()
            return (f"{label} when Full became true: limited-astar has {len(ref)} cells, yours "
                    f"{len(mine)}{_sample(ref - mine, 'only in limited-astar')}"
                    f"{_sample(mine - ref, 'only in yours')}")
    if theirs.chosen != yours.chosen:
        return f"the chosen node: limited-astar {theirs.chosen}, yours {yours.chosen}"
    if theirs.path != yours.path:
        return (f"the path: limited-astar {len(theirs.path) - 1} steps to {theirs.chosen}, "
                f"yours {len(yours.path) - 1}")
    if theirs.expansions != yours.expansions:
        return f"expansions: limited-astar {theirs.expansions}, yours {yours.expansions}"
    return None


def _count(expanded: int | None) -> str:
    return "never" if expanded is None else f"{expanded} expansions"


def _sample(cells: frozenset, label: str) -> str:
    if not cells:
        return ""
    shown = ", ".join(f"({x}, {y})" for x, y in sorted(cells)[:3])
    return f"; {label}: {shown}" + (" ..." if len(cells) > 3 else "")


def _reason(episode: Episode) -> str:
    return episode.ending.reason if episode.ending is not None else "not ended"
