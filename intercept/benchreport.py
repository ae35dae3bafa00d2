"""The bench's table: one row per (scene, planner), as Markdown and CSV. Nothing here prints."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass

from intercept.benchrun import EpisodeResult, OracleSummary
from intercept.suites import BenchScene

#: (CSV / Markdown header, Row attribute)
COLUMNS: tuple[tuple[str, str], ...] = (
    ("scene", "scene"),
    ("planner", "planner"),
    ("caught", "caught"),
    ("moves", "moves"),
    ("paper moves", "paper_moves"),
    ("optimum", "optimum"),
    ("moves/optimum", "ratio"),
    ("ms/move mean", "ms_mean"),
    ("ms/move p95", "ms_p95"),
    ("ms/move max", "ms_max"),
    ("expansions/move", "expansions"),
    ("peak RSS delta MB", "peak_rss_mb"),
    ("ending", "reason"),
)


@dataclass(frozen=True)
class Row:
    """Cells as text, ready for any table; blank where a value is not known."""

    scene: str
    planner: str
    caught: str
    moves: str
    paper_moves: str
    optimum: str
    ratio: str
    ms_mean: str
    ms_p95: str
    ms_max: str
    expansions: str
    peak_rss_mb: str
    reason: str

    def cells(self) -> list[str]:
        return [getattr(self, attribute) for _, attribute in COLUMNS]


def build_rows(
    scenes: list[BenchScene],
    results: list[EpisodeResult],
    optima: dict[str, OracleSummary],
) -> list[Row]:
    """Rows in result order, with each scene's paper figure and the oracle's optimum."""
    by_name = {scene.name: scene for scene in scenes}
    rows = []
    for result in results:
        paper = by_name[result.scene].paper_moves
        oracle = optima.get(result.scene)
        optimum = oracle.optimum if oracle is not None else None
        ratio = f"{result.moves / optimum:.2f}" if result.caught and optimum else ""
        rows.append(Row(
            scene=result.scene,
            planner=result.planner,
            caught="yes" if result.caught else "no",
            moves=str(result.moves),
            paper_moves="" if paper is None else str(paper),
            optimum="" if optimum is None else str(optimum),
            ratio=ratio,
            ms_mean=f"{result.ms_mean:.3f}",
            ms_p95=f"{result.ms_p95:.3f}",
            ms_max=f"{result.ms_max:.3f}",
            expansions=f"{result.expansions_mean:.1f}",
            peak_rss_mb=f"{result.peak_rss_mb:.1f}",
            reason=result.reason,
        ))
    return rows


@dataclass(frozen=True)
class Summary:
    """One planner over a suite: how often it met the optimum and how far off it was at worst."""

    planner: str
    scenes: int  # scenes with a proven optimum
    equal: int
    worst_ratio: float | None  # None when it missed a catch or no scene had an optimum
    not_caught: int

    def line(self) -> str:
        worst = "-" if self.worst_ratio is None else f"{self.worst_ratio:.3f}"
        return (f"| {self.planner} | {self.scenes} | {self.equal} | {worst} "
                f"| {self.not_caught} |")


def summaries(results: list[EpisodeResult], optima: dict[str, OracleSummary]) -> list[Summary]:
    """Per planner, in order of first appearance, over the scenes the oracle solved."""
    by_planner: dict[str, list[tuple[EpisodeResult, int]]] = {}
    for result in results:
        oracle = optima.get(result.scene)
        solved = by_planner.setdefault(result.planner, [])
        if oracle is not None and oracle.optimum:
            solved.append((result, oracle.optimum))
    out = []
    for planner, solved in by_planner.items():
        missed = sum(not result.caught for result, _ in solved)
        ratios = [result.moves / optimum for result, optimum in solved if result.caught]
        out.append(Summary(
            planner, len(solved), sum(result.moves == optimum for result, optimum in solved
                                      if result.caught),
            max(ratios) if ratios and not missed else None, missed,
        ))
    return out


def summary_markdown(items: list[Summary]) -> str:
    lines = ["| planner | scenes with an optimum | equal to the optimum | worst moves/optimum "
             "| not caught |", "|---|---|---|---|---|"]
    return "\n".join(lines + [item.line() for item in items]) + "\n"


def headers() -> list[str]:
    return [header for header, _ in COLUMNS]


def markdown(rows: list[Row]) -> str:
    lines = ["| " + " | ".join(headers()) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(row.cells()) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def csv_text(rows: list[Row]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(headers())
    writer.writerows(row.cells() for row in rows)
    return out.getvalue()
