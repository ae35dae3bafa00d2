"""The paper check as part of grading (``intercept grade --check-paper``): each submission's
planner compared search by search with limited-astar (intercept.planner_check, lesson 11),
run like an episode: in the submission's batch child, its planner in a guarded worker, its
result stored under the submission's content hash and the check's settings, so a rerun checks
only what changed.

What is not a Planner class built with the skeleton's node limit ``n`` (a course-style
function, a class without ``n``, a file that does not load) is not checked, and says why.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np

from game.engine.guard import Limits, planner_info
from intercept.grade.settings import Settings
from intercept.options import OptionError
from intercept.planner_check import CheckScene, check_planner, default_scenes
from planners.errors import InterceptError

SKELETON_SHAPE = ("a Planner class with lesson 11's skeleton's node limit n (as a subclass "
                  "of planners.paper_skeleton.PaperPlannerSkeleton is)")


def check_scenes(names: str | None) -> tuple[list[CheckScene], list[str]]:
    """The check's scenes (all of ``intercept check``'s, or the comma-separated ``names``),
    without the paths of their maps, and notes on scenes skipped."""
    scenes, notes = default_scenes()
    if names:
        wanted = [name.strip() for name in names.split(",") if name.strip()]
        known = {scene.name: scene for scene in scenes}
        unknown = [name for name in wanted if name not in known]
        if unknown:
            skipped = "".join(f" ({note})" for note in notes)
            raise OptionError(f"--check-paper: no check scene {', '.join(unknown)}; the check "
                              f"has {', '.join(known)}{skipped}")
        scenes = [known[name] for name in wanted]
    return [replace(s, scenario=replace(s.scenario, map_path=None)) for s in scenes], notes


@dataclass(frozen=True)
class CheckJob:
    """One submission's paper check, a job of its batch like an episode."""

    student: str
    submission: str  # content hash
    entry: str
    files: tuple[tuple[str, bytes], ...]
    scenes: tuple[CheckScene, ...]
    settings: Settings
    scene_digest: str = ""  # the check needs no scene grid of the grader's

    @property
    def key(self) -> str:
        return f"check-{self.submission}-{self.digest()}"

    def digest(self) -> str:
        """The check's settings: its scenes' contents and the worker's limits."""
        text = json.dumps([[scene.name, _scene_digest(scene)] for scene in self.scenes]
                          + [self.settings.move_seconds, self.settings.memory_mb])
        return hashlib.sha256(text.encode()).hexdigest()[:12]

    @property
    def budget_seconds(self) -> float:
        return len(self.scenes) * self.settings.episode_seconds

    def row(self, result: dict[str, Any]) -> dict[str, Any]:
        return {"key": self.key, "student": self.student, "submission": self.submission,
                "settings": self.digest(), **result}

    def child_request(self, spec: str, grid: np.ndarray | None) -> tuple[Any, ...]:
        return ("check", spec, list(self.scenes), self.settings)

    def lost(self, reason: str, stderr: str) -> dict[str, Any]:
        return {"kind": "check", "ok": False, "not_checked": f"stopped: {reason}",
                "scenes": [], "stderr": stderr}


def plan_checks(submissions: list[Any], scenes: list[CheckScene],
                settings: Settings) -> list[CheckJob]:
    """A check per submission that can run at all."""
    return [CheckJob(s.student, s.digest, s.entry, s.files, tuple(scenes), settings)
            for s in submissions if not s.problem]


def _scene_digest(scene: CheckScene) -> str:
    scenario = scene.scenario
    world = scenario.world
    digest = hashlib.sha256(np.ascontiguousarray(world.grid.blocked).tobytes())
    digest.update(json.dumps([world.grid.blocked.shape, world.robot, world.target,
                              sorted(scenario.planner_params.items()), scenario.target_policy,
                              scenario.clock, scenario.max_moves]).encode())
    return digest.hexdigest()[:16]


def check_submission(spec: str, scenes: list[CheckScene], settings: Settings) -> dict[str, Any]:
    """In the batch child: the check's result as plain values. The planner is looked at and
    run only in guarded workers."""
    limits = Limits(settings.move_seconds, settings.memory_mb)
    try:
        info = planner_info(spec, limits)
    except InterceptError as error:
        return _not_checked(f"it does not load: {error}")
    if "n" not in {parameter.name for parameter in info.parameters}:
        return _not_checked(f"{info.summary or info.name} is not {SKELETON_SHAPE}")
    report = check_planner(spec, scenes, limits)
    return {"kind": "check", "ok": report.ok, "not_checked": "",
            "scenes": [asdict(result) for result in report.results]}


def _not_checked(why: str) -> dict[str, Any]:
    return {"kind": "check", "ok": False, "not_checked": why, "scenes": []}


def first_mismatch(row: dict[str, Any]) -> dict[str, Any] | None:
    return next((scene for scene in row.get("scenes", []) if scene.get("mismatch")), None)


def verdict(row: dict[str, Any] | None) -> str:
    """The check in a few words, for a leaderboard cell."""
    if row is None:
        return ""
    if row.get("not_checked"):
        return f"not checked: {row['not_checked']}"
    found = first_mismatch(row)
    if found is None:
        count = len(row.get("scenes", []))
        return f"same as limited-astar ({count} scene{'s' if count != 1 else ''})"
    return f"differs: {found['scene']}, {_where(found)}: {found['mismatch']}"


def feedback_lines(row: dict[str, Any]) -> list[str]:
    """The feedback file's section on the check: every scene, then the first difference."""
    lines = ["## Your planner beside the paper's (limited-astar), search by search", ""]
    if row.get("not_checked"):
        return [*lines, f"not checked: {row['not_checked']}", ""]
    for scene in row.get("scenes", []):
        said = "same as limited-astar" if not scene.get("mismatch") else "differs"
        lines.append(f"- {scene['scene']}: {said} (moves: {scene['moves']}, searches "
                     f"compared: {scene['searches']})")
    found = first_mismatch(row)
    if found is not None:
        lines += ["", f"First difference: scene {found['scene']}, {_where(found)}: "
                  f"{found['mismatch']}"]
    return [*lines, ""]


def _where(scene: dict[str, Any]) -> str:
    """Where the first difference is: limited-astar's search number, or what else."""
    if scene.get("search") is not None:
        return f"search {scene['search']}"
    mismatch = str(scene.get("mismatch"))
    if mismatch.startswith("cannot start"):
        return "before the first search"
    if mismatch.startswith("move"):
        return "a move limited-astar made without searching"
    return "the episode's end"
