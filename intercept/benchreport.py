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
