"""Lesson files: Markdown a teacher writes, read into the steps a :class:`LessonRun` plays.

A lesson is one Markdown file: TOML front matter between ``+++`` lines (``title``), an optional
introduction, then one ``## `` heading per step. A step's settings are a fenced block marked
``step`` holding TOML (world, how far to run, highlights, a question); everything else under the
heading is its narration. TOML keeps the syntax one that teachers can look up, and errors name
the file and line. The full syntax, with an example, is in lessons/README.md.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from game.engine.lessons.figures import MarkerError, Quantity, markers
from planners import events
from planners.errors import InterceptError
from planners.maps.files import MAX_BYTES, read_limited
from planners.maps.grid import Cell

#: Short names a lesson may use for the kinds of search event in ``run = "next KIND"``; any
#: other event class of planners.events works by its class name (``run = "next OuterAdded"``).
EVENT_KINDS: dict[str, type] = {
    "started": events.SearchStarted,
    "opened": events.NodeOpened,
    "expanded": events.NodeExpanded,
    "outer": events.OuterAdded,
    "full": events.OpenFull,
    "frontier": events.FrontierChosen,
    "path": events.PathPlanned,
    "learned": events.HeuristicUpdated,
    "coarse": events.CoarsePath,
}
WORLD_KEYS = ("scenario", "map", "builtin", "robot", "target", "planner", "params", "policy",
              "seed", "max_moves", "clock", "play")
STEP_KEYS = (*WORLD_KEYS, "optional", "run", "pause", "highlight", "question")
QUESTION_KEYS = ("ask", "choices", "answer", "number", "cell", "tolerance", "hint", "explain",
                 "why")
PLAY_KINDS = ("evade", "race")
_STEP_BLOCK = re.compile(r"^```step[ \t]*\n(.*?)^```[ \t]*$\n?", re.DOTALL | re.MULTILINE)
#: Narration shown only once the step's run has reached its point (what the run's end shows).
_AFTER_BLOCK = re.compile(r"^```after[ \t]*\n(.*?)^```[ \t]*$\n?", re.DOTALL | re.MULTILINE)


class LessonError(InterceptError):
    """A lesson file that cannot be used; the message names the file, the line and the fix."""


@dataclass(frozen=True)
class RunPoint:
    """How far a step runs the episode: ``next KIND`` (up to and including the next search
    event of that kind), ``expansions K`` (K nodes expanded in the current search, with the
    children they generated), ``move N`` (N moves played in all) or ``end`` (until caught or
    the move limit)."""

    kind: str
    event: type | None = None
    count: int = 0

    @classmethod
    def parse(cls, text: str) -> RunPoint:
        words = text.split()
        if words == ["end"]:
            return cls("end")
        if len(words) == 2 and words[0] == "next":
            event = EVENT_KINDS.get(words[1]) or _event_class(words[1])
            if event is None:
                raise LessonError(f"unknown event kind {words[1]!r}; use one of "
                                  f"{', '.join(EVENT_KINDS)} or an event class name")
            return cls("next", event=event)
        if len(words) == 2 and words[0] in ("expansions", "move") and words[1].isdigit():
            return cls(words[0], count=int(words[1]))
        raise LessonError(f"run = {text!r}: use \"next KIND\", \"expansions K\", \"move N\" "
                          "or \"end\"")


def _event_class(name: str) -> type | None:
    found = getattr(events, name, None)
    return found if isinstance(found, type) else None


@dataclass(frozen=True)
class Question:
    """A checked question. ``kind`` is "choice" (``answer`` is the right choice's text),
    "number" (``answer`` is a quantity, or a literal, within ``tolerance``) or "cell"
    (``answer`` is a place such as ``frontier``, or a set such as ``outer`` meaning any of its
    cells, within ``tolerance`` cells). ``explain`` says why the right answer is right; ``why``
    (choices only) says for each choice why it is right or wrong, ``hint`` what to look at."""

    ask: str
    kind: str
    answer: str
    choices: tuple[str, ...] = ()
    tolerance: float = 0.0
    hint: str = ""
    explain: str = ""
    why: tuple[str, ...] = ()

    def texts(self) -> list[str]:
        """Everything of the question a learner may read, for checking its figures."""
        return [self.ask, self.hint, self.explain, *self.why]


@dataclass(frozen=True)
class WorldSettings:
    """What a step changes in the world; an empty one keeps the previous step's episode."""

    scenario: str | None = None
    map: str | None = None
    builtin: str | None = None
    robot: Cell | None = None
    target: Cell | None = None
    planner: str | None = None
    params: dict[str, Any] = field(default_factory=dict)
    policy: str | None = None
    seed: int | None = None
    max_moves: int | None = None
    clock: str | None = None
    play: str | None = None

    @property
    def empty(self) -> bool:
        return self == WorldSettings()

    @property
    def loads(self) -> bool:
        """Whether the step loads a world of its own (not only changes the previous one)."""
        return self.scenario is not None or self.map is not None or self.builtin is not None


@dataclass(frozen=True)
class Step:
    title: str
    narration: str
    line: int
    world: WorldSettings = field(default_factory=WorldSettings)
    optional: bool = False  # a world that may be absent (course maps): skip the step
    run: RunPoint | None = None
    pause: bool = False  # wait for the learner (or teacher) to start the run
    highlight: tuple[Cell | str, ...] = ()
    question: Question | None = None
    after: str = ""  # narration shown once the run has reached its point


@dataclass(frozen=True)
class Lesson:
    title: str
    intro: str
    steps: tuple[Step, ...]
    path: Path | None = None
    objectives: tuple[str, ...] = ()  # the front matter's, for the handout

    @property
    def base(self) -> Path:
        """The folder paths in the lesson are relative to."""
        return self.path.parent if self.path is not None else Path.cwd()


def load_lesson(path: str | Path) -> Lesson:
    """A lesson file, read as the maps are (a regular file, at most MAX_BYTES), so a folder,
    a device or a binary file is one line."""
    path = Path(path)
    try:
        text = read_limited(path, MAX_BYTES, LessonError).decode("utf-8")
    except UnicodeDecodeError:
        raise LessonError(f"{path}: cannot read: not UTF-8 text") from None
    return parse_lesson(text, path)


def parse_lesson(text: str, path: Path | None = None) -> Lesson:
    source = str(path) if path is not None else "<lesson>"
    meta, body, body_line = _front_matter(text, source)
    title = meta.get("title")
    if not isinstance(title, str) or not title.strip():
        raise LessonError(f"{source}:1: the front matter needs title = \"...\"")
    sections = re.split(r"^## ", body, flags=re.MULTILINE)
    intro = re.sub(r"^# .*\n", "", sections[0].lstrip(), count=1).strip()
    _check_markers(intro, source, body_line)
    steps = []
    line = body_line + sections[0].count("\n")
    for section in sections[1:]:
        steps.append(_step(section, source, line))
        line += section.count("\n")
    if not steps:
        raise LessonError(f"{source}: a lesson needs at least one '## ' step heading")
    objectives = meta.get("objectives", [])
    if not isinstance(objectives, list) or not all(isinstance(o, str) for o in objectives):
        raise LessonError(f"{source}:1: objectives must be a list of texts")
    return Lesson(title.strip(), intro, tuple(steps), path, tuple(objectives))


def _front_matter(text: str, source: str) -> tuple[dict[str, Any], str, int]:
    match = re.match(r"\+\+\+[ \t]*\n(.*?)^\+\+\+[ \t]*\n", text, re.DOTALL | re.MULTILINE)
    if match is None:
        raise LessonError(f"{source}:1: a lesson starts with front matter between '+++' lines")
    try:
        meta = tomllib.loads(match[1])
    except tomllib.TOMLDecodeError as error:
        raise LessonError(f"{source}: front matter is not valid TOML: {error}") from None
    return meta, text[match.end():], match[0].count("\n") + 1


def _step(section: str, source: str, line: int) -> Step:
    heading, _, rest = section.partition("\n")
    where = f"{source}:{line}"
    blocks = list(_STEP_BLOCK.finditer(rest))
    if len(blocks) > 1:
        raise LessonError(f"{where}: step {heading.strip()!r} has more than one ```step block")
    settings: dict[str, Any] = {}
    if blocks:
        block_line = line + 1 + rest[:blocks[0].start()].count("\n") + 1
        try:
            settings = tomllib.loads(blocks[0][1])
        except tomllib.TOMLDecodeError as error:
            raise LessonError(f"{source}:{block_line}: step block is not valid TOML: "
                              f"{error}") from None
        rest = rest[:blocks[0].start()] + rest[blocks[0].end():]
    afters = list(_AFTER_BLOCK.finditer(rest))
    if len(afters) > 1:
        raise LessonError(f"{where}: step {heading.strip()!r} has more than one ```after block")
    after = afters[0][1].strip() if afters else ""
    if afters:
        rest = rest[:afters[0].start()] + rest[afters[0].end():]
    narration = rest.strip()
    _check_markers(narration + "\n" + after, source, line)
    try:
        return replace(_build_step(heading.strip(), narration, line, settings), after=after)
    except (InterceptError, TypeError, ValueError) as error:  # a value of the wrong type or
        # text in the step's TOML (float("a"), iterating a number) is the lesson's mistake too
        raise LessonError(f"{where}: step {heading.strip()!r}: {error}") from None


def _check_markers(text: str, source: str, line: int) -> None:
    try:
        markers(text)
    except MarkerError as error:
        raise LessonError(f"{source}:{line}: {error}") from None


def _build_step(title: str, narration: str, line: int, settings: dict[str, Any]) -> Step:
    unknown = sorted(set(settings) - set(STEP_KEYS))
    if unknown:
        raise LessonError(f"unknown key {unknown[0]!r}; a step takes {', '.join(STEP_KEYS)}")
    world = WorldSettings(
        scenario=_text(settings, "scenario"), map=_text(settings, "map"),
        builtin=_text(settings, "builtin"),
        robot=_cell(settings.get("robot"), "robot"), target=_cell(settings.get("target"), "target"),
        planner=_text(settings, "planner"), params=dict(settings.get("params", {})),
        policy=_text(settings, "policy"), seed=settings.get("seed"),
        max_moves=settings.get("max_moves"), clock=_text(settings, "clock"),
        play=_text(settings, "play"),
    )
    if sum(key in settings for key in ("scenario", "map", "builtin")) > 1:
        raise LessonError("give one of scenario, map and builtin")
    if world.map is not None and (world.robot is None or world.target is None):
        raise LessonError("a map needs robot = [x, y] and target = [x, y]")
    if world.planner is not None and ".py:" in world.planner:
        raise LessonError(f"planner = {world.planner!r} would run code from a file: a lesson "
                          "names registered planners only (intercept planners lists them)")
    if world.clock is not None and world.clock not in ("logical", "realtime"):
        raise LessonError(f"clock must be logical or realtime, got {world.clock!r}")
    if world.play is not None and world.play not in PLAY_KINDS:
        raise LessonError(f"play must be one of {', '.join(PLAY_KINDS)}, got {world.play!r}")
    run = RunPoint.parse(str(settings["run"])) if "run" in settings else None
    if world.play is not None and run is not None and run.kind in ("next", "expansions"):
        raise LessonError("a step the learner plays runs to \"move N\" or \"end\"")
    highlight = tuple(_highlight(item) for item in settings.get("highlight", []))
    question = _question(settings["question"]) if "question" in settings else None
    return Step(title, narration, line, world, bool(settings.get("optional", False)), run,
                bool(settings.get("pause", False)), highlight, question)


def _text(settings: dict[str, Any], key: str) -> str | None:
    value = settings.get(key)
    if value is not None and not isinstance(value, str):
        raise LessonError(f"{key} must be text in quotes, got {value!r}")
    return value


def _cell(value: Any, key: str) -> Cell | None:
    if value is None:
        return None
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        raise LessonError(f"{key} must be [x, y] with whole numbers, got {value!r}")
    return (value[0], value[1])


def _highlight(item: Any) -> Cell | str:
    if isinstance(item, str):
        return item
    cell = _cell(item, "highlight")
    assert cell is not None
    return cell


def _question(table: Any) -> Question:
    if not isinstance(table, dict):
        raise LessonError("question must be a [question] table")
    unknown = sorted(set(table) - set(QUESTION_KEYS))
    if unknown:
        raise LessonError(f"question has unknown key {unknown[0]!r}")
    ask = table.get("ask")
    if not isinstance(ask, str) or not ask.strip():
        raise LessonError("question needs ask = \"...\"")
    given = [key for key in ("choices", "number", "cell") if key in table]
    if len(given) != 1:
        raise LessonError("question needs exactly one of choices, number and cell")
    common = {"tolerance": float(table.get("tolerance", 0)), "hint": str(table.get("hint", "")),
              "explain": str(table.get("explain", ""))}
    for text in (ask, common["hint"], common["explain"]):
        markers(text)  # a malformed figure is reported with the step's line
    why = tuple(str(w) for w in table.get("why", ()))
    for text in why:
        markers(text)
    if given == ["choices"]:
        choices = tuple(str(c) for c in table["choices"])
        answer = str(table.get("answer", ""))
        if answer not in choices:
            raise LessonError(f"answer {answer!r} must be one of the choices")
        if why and len(why) != len(choices):
            raise LessonError(f"why needs one reason per choice ({len(choices)}), got {len(why)}")
        return Question(ask, "choice", answer, choices, why=why, **common)
    if why:
        raise LessonError("why (one reason per choice) is for choice questions")
    kind = given[0]
    answer = str(table[kind])
    Quantity.parse(answer)  # a quantity (or a literal number) the runner can evaluate
    return Question(ask, kind, answer, **common)
