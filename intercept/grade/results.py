"""The class's results as tables: one row per student and scene, the reference moves of each
scene, and the leaderboard under a scoring rule. Pure: reads the stored rows, computes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from intercept.grade.jobs import EpisodeJob
from intercept.grade.paper_check import CheckJob
from intercept.grade.scoring import Scoring
from intercept.grade.submissions import Submission


@dataclass(frozen=True)
class Standing:
    student: str
    score: float
    caught: int
    scenes: int
    mean_ratio: float | None  # moves / optimum over caught scenes with a known optimum
    worst_p95_ms: float
    lost_moves: int
    problem: str  # why it could not run at all, or the first load error


@dataclass
class ClassResults:
    submissions: list[Submission]
    scene_names: list[str]
    optima: dict[str, int | None]
    cells: dict[tuple[str, str], dict[str, Any]]  # (student, scene) -> stored row
    checked: bool = False  # the paper check was asked for (--check-paper)
    checks: dict[str, dict[str, Any]] = field(default_factory=dict)  # student -> its row

    @classmethod
    def of(cls, submissions: list[Submission], scene_names: list[str],
           oracle: dict[str, dict[str, Any]], jobs: list[EpisodeJob],
           stored: dict[str, dict[str, Any]], checks: Sequence[CheckJob] = ()) -> ClassResults:
        cells = {(job.student, job.scene): stored[job.key] for job in jobs if job.key in stored}
        optima = {name: oracle.get(name, {}).get("optimum") for name in scene_names}
        checked = {job.student: stored[job.key] for job in checks if job.key in stored}
        return cls(submissions, scene_names, optima, cells, bool(checks), checked)

    def reference(self, scene: str) -> int | None:
        if self.optima.get(scene) is not None:
            return self.optima[scene]
        caught = [row["moves"] for (_, name), row in self.cells.items()
                  if name == scene and row.get("caught")]
        return min(caught) if caught else None

    def ratio(self, student: str, scene: str) -> float | None:
        row, optimum = self.cells.get((student, scene)), self.optima.get(scene)
        if row is None or not row.get("caught") or not optimum:
            return None
        return row["moves"] / optimum

    def standings(self, scoring: Scoring) -> list[Standing]:
        references = {scene: self.reference(scene) for scene in self.scene_names}
        board = []
        for submission in self.submissions:
            student = submission.student
            rows = [self.cells.get((student, scene)) for scene in self.scene_names]
            points = [scoring.scene_points(row, references[scene])
                      for row, scene in zip(rows, self.scene_names, strict=True)]
            ratios = [r for r in (self.ratio(student, s) for s in self.scene_names) if r]
            played = [row for row in rows if row is not None]
            load = next((row["reason"] for row in played if row.get("kind") == "load"), "")
            board.append(Standing(
                student=student,
                score=sum(points) / len(points) if points else 0.0,
                caught=sum(1 for row in played if row.get("caught")),
                scenes=len(self.scene_names),
                mean_ratio=sum(ratios) / len(ratios) if ratios else None,
                worst_p95_ms=max((float(row.get("ms_p95") or 0) for row in played), default=0),
                lost_moves=sum(int(row.get("lost_moves") or 0) for row in played),
                problem=submission.problem or load,
            ))
        return sorted(board, key=lambda s: (-s.score, s.student))

    def missing(self) -> int:
        runnable = [s for s in self.submissions if not s.problem]
        return len(runnable) * len(self.scene_names) - len(self.cells)
