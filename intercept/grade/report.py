"""The leaderboard as Markdown and CSV, every (student, scene) row as CSV, and one feedback
file per student: what a teaching assistant hands out. Files are written atomically."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from intercept.grade.paper_check import feedback_lines, verdict
from intercept.grade.results import ClassResults, Standing
from intercept.grade.scoring import Scoring
from intercept.grade.settings import Settings
from planners.maps.atomic import write_atomically

ROW_FIELDS = ("student", "scene", "caught", "moves", "optimum", "ratio", "ms_p95", "ms_max",
              "lost_moves", "reason")


def ratio_text(value: float | None) -> str:
    return "" if value is None else f"{value:.3f}"


def leaderboard_markdown(results: ClassResults, board: list[Standing], scoring: Scoring,
                         settings: Settings) -> str:
    check = " paper check |" if results.checked else ""
    lines = ["# Leaderboard", "", f"Settings: {settings.describe()}.", "",
             f"Scoring: {scoring.rules()}", "",
             "| rank | student | score | caught | mean moves/optimum | worst p95 ms | "
             f"target moves lost to slow planning | problem |{check}",
             "|---|---|---|---|---|---|---|---|" + ("---|" if check else "")]
    for rank, s in enumerate(board, 1):
        verdict_cell = (f" {_cell(verdict(results.checks.get(s.student)), 240)} |"
                        if results.checked else "")
        lines.append(f"| {rank} | {s.student} | {s.score:.1f} | {s.caught}/{s.scenes} | "
                     f"{ratio_text(s.mean_ratio)} | {s.worst_p95_ms:.1f} | {s.lost_moves} | "
                     f"{_cell(s.problem)} |{verdict_cell}")
    missing = results.missing()
    if missing:
        lines += ["", f"{missing} episodes have no result yet (run the command again)."]
    return "\n".join(lines) + "\n"


def _cell(text: str, limit: int = 120) -> str:
    return text.replace("|", "/")[:limit]


def rows_csv(results: ClassResults) -> str:
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(ROW_FIELDS)
    for submission in results.submissions:
        for scene in results.scene_names:
            row = results.cells.get((submission.student, scene))
            if row is None:
                writer.writerow([submission.student, scene, "", "", results.optima.get(scene),
                                 "", "", "", "", submission.problem or "not run yet"])
                continue
            writer.writerow([submission.student, scene, row.get("caught"), row.get("moves"),
                             results.optima.get(scene),
                             ratio_text(results.ratio(submission.student, scene)),
                             row.get("ms_p95", ""), row.get("ms_max", ""),
                             row.get("lost_moves", ""), row.get("reason")])
    return out.getvalue()


def leaderboard_csv(results: ClassResults, board: list[Standing]) -> str:
    out = io.StringIO()
    writer = csv.writer(out)
    check = ("paper_check",) if results.checked else ()
    writer.writerow(("rank", "student", "score", "caught", "scenes", "mean_ratio",
                     "worst_p95_ms", "lost_moves", "problem", *check))
    for rank, s in enumerate(board, 1):
        said = (verdict(results.checks.get(s.student)),) if results.checked else ()
        writer.writerow((rank, s.student, f"{s.score:.2f}", s.caught, s.scenes,
                         ratio_text(s.mean_ratio), f"{s.worst_p95_ms:.2f}", s.lost_moves,
                         s.problem, *said))
    return out.getvalue()


def feedback(results: ClassResults, standing: Standing, rank: int, scoring: Scoring,
             settings: Settings) -> str:
    """One student's file: their score and rank, every scene, and what to fix."""
    student = standing.student
    lines = [f"# Feedback for {student}", "",
             f"Score {standing.score:.1f} (rank {rank} of {len(results.submissions)}), caught "
             f"{standing.caught} of {standing.scenes} scenes.", "",
             f"Settings: {settings.describe()}.", "", f"Scoring: {scoring.rules()}", ""]
    if standing.problem:
        lines += [f"**Could not be run:** {standing.problem}", ""]
    if results.checked:
        row = results.checks.get(student)
        lines += (feedback_lines(row) if row is not None else
                  ["## Your planner beside the paper's (limited-astar)", "",
                   "not checked: " + (standing.problem or "no result yet (run again)"), ""])
    lines += ["| scene | caught | moves | optimum | moves/optimum | p95 ms | max ms | "
              "target moves lost | how it ended |", "|---|---|---|---|---|---|---|---|---|"]
    first_fault = None
    for scene in results.scene_names:
        row = results.cells.get((student, scene))
        if row is None:
            lines.append(f"| {scene} | | | | | | | | not run |")
            continue
        optimum = results.optima.get(scene)
        lines.append(f"| {scene} | {'yes' if row.get('caught') else 'no'} | {row.get('moves')} | "
                     f"{'' if optimum is None else optimum} | "
                     f"{ratio_text(results.ratio(student, scene))} | {row.get('ms_p95', '')} | "
                     f"{row.get('ms_max', '')} | {row.get('lost_moves', '')} | "
                     f"{str(row.get('reason')).replace('|', '/')} |")
        if first_fault is None and not row.get("caught"):
            first_fault = (scene, row)
    if first_fault is not None:
        scene, row = first_fault
        lines += ["", f"## First scene not caught: {scene}", "", str(row.get("reason")), ""]
        if row.get("traceback"):
            lines += ["Traceback (the end):", "", "```", row["traceback"].rstrip(), "```", ""]
        if row.get("stderr"):
            lines += ["What it printed (the end):", "", "```", row["stderr"].rstrip(), "```"]
    return "\n".join(lines) + "\n"


def write_reports(out: Path, results: ClassResults, scoring: Scoring,
                  settings: Settings) -> list[Standing]:
    """leaderboard.md, leaderboard.csv, results.csv and feedback/STUDENT.md under ``out``."""
    board = results.standings(scoring)
    files = {
        "leaderboard.md": leaderboard_markdown(results, board, scoring, settings),
        "leaderboard.csv": leaderboard_csv(results, board),
        "results.csv": rows_csv(results),
    }
    for rank, standing in enumerate(board, 1):
        files[f"feedback/{standing.student}.md"] = feedback(results, standing, rank, scoring,
                                                            settings)
    for name, text in files.items():
        path = out / name
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomically(path, text.encode("utf-8"))
    return board
