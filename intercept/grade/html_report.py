"""The static HTML report: the rules, the leaderboard, three plots (per-scene moves against the
optimum, the distribution of moves / optimum, planning time per move) and every row. One file,
pictures inline, nothing fetched: it opens from a USB stick."""

from __future__ import annotations

import base64
import html
import io
from pathlib import Path

import numpy as np

from intercept.grade.paper_check import verdict
from intercept.grade.report import ratio_text
from intercept.grade.results import ClassResults, Standing
from intercept.grade.scoring import Scoring
from intercept.grade.settings import Settings
from planners.maps.atomic import write_atomically


def _png(figure: object) -> str:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=90)  # type: ignore[attr-defined]
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def figures(results: ClassResults) -> list[tuple[str, str]]:
    """(caption, base64 PNG) for each plot."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenes = results.scene_names
    caught = {scene: [row["moves"] for (_, s), row in results.cells.items()
                      if s == scene and row.get("caught")] for scene in scenes}
    pictures = []
    figure, axes = plt.subplots(figsize=(max(6, len(scenes) * 0.6), 4))
    for index, scene in enumerate(scenes):
        axes.scatter([index] * len(caught[scene]), caught[scene], s=10, alpha=0.5, color="C0")
        if results.optima.get(scene):
            axes.scatter([index], [results.optima[scene]], marker="_", s=400, color="C3")
    axes.set_xticks(range(len(scenes)), scenes, rotation=60, fontsize=7)
    axes.set_yscale("log")
    axes.set_ylabel("moves to catch")
    axes.set_title("students' moves (dots) against the optimum (red bars)")
    figure.tight_layout()
    pictures.append(("Moves per scene against the optimum", _png(figure)))
    plt.close(figure)

    ratios = [r for s in results.submissions for scene in scenes
              if (r := results.ratio(s.student, scene)) is not None]
    figure, axes = plt.subplots(figsize=(6, 3.5))
    axes.hist(ratios or [1.0], bins=30, color="C0")
    axes.set_xlabel("moves / optimum (caught episodes with a known optimum)")
    axes.set_ylabel("episodes")
    figure.tight_layout()
    pictures.append(("Distribution of moves / optimum", _png(figure)))
    plt.close(figure)

    p95 = [max(float(row.get("ms_p95") or 0), 1e-3) for row in results.cells.values()
           if row.get("kind") == "played"]
    peak = [max(float(row.get("ms_max") or 0), 1e-3) for row in results.cells.values()
            if row.get("kind") == "played"]
    figure, axes = plt.subplots(figsize=(6, 3.5))
    values = (p95 + peak) or [1e-3]
    bins = np.logspace(np.log10(min(values)), np.log10(max(values) * 1.01), 30)
    axes.hist([p95 or [1e-3], peak or [1e-3]], bins=bins, label=["p95", "max"], log=True)
    axes.set_xscale("log")
    axes.set_xlabel("planning ms per move (per episode)")
    axes.set_ylabel("episodes")
    axes.legend()
    figure.tight_layout()
    pictures.append(("Planning time per move", _png(figure)))
    plt.close(figure)
    return pictures


def write_html(path: Path, results: ClassResults, board: list[Standing], scoring: Scoring,
               settings: Settings) -> None:
    e = html.escape
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>Grades</title>",
             "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
             "td,th{border:1px solid #bbb;padding:2px 6px;font-size:13px}</style></head><body>",
             "<h1>Leaderboard</h1>", f"<p>Settings: {e(settings.describe())}.</p>",
             f"<p>Scoring: {e(scoring.rules())}</p>",
             "<table><tr><th>rank</th><th>student</th><th>score</th><th>caught</th>"
             "<th>mean moves/optimum</th><th>worst p95 ms</th><th>target moves lost</th>"
             "<th>problem</th>" + ("<th>paper check</th>" if results.checked else "") + "</tr>"]
    for rank, s in enumerate(board, 1):
        check = (f"<td>{e(verdict(results.checks.get(s.student))[:400])}</td>"
                 if results.checked else "")
        parts.append(f"<tr><td>{rank}</td><td>{e(s.student)}</td><td>{s.score:.1f}</td>"
                     f"<td>{s.caught}/{s.scenes}</td><td>{ratio_text(s.mean_ratio)}</td>"
                     f"<td>{s.worst_p95_ms:.1f}</td><td>{s.lost_moves}</td>"
                     f"<td>{e(s.problem[:200])}</td>{check}</tr>")
    parts.append("</table>")
    for caption, data in figures(results):
        parts.append(f"<h2>{e(caption)}</h2><img alt='{e(caption)}' "
                     f"src='data:image/png;base64,{data}'>")
    parts.append("<h2>Every episode</h2><table><tr><th>student</th><th>scene</th><th>caught"
                 "</th><th>moves</th><th>optimum</th><th>ratio</th><th>p95 ms</th><th>max ms"
                 "</th><th>lost</th><th>how it ended</th></tr>")
    for (student, scene), row in sorted(results.cells.items()):
        optimum = results.optima.get(scene)
        parts.append(f"<tr><td>{e(student)}</td><td>{e(scene)}</td>"
                     f"<td>{'yes' if row.get('caught') else 'no'}</td><td>{row.get('moves')}</td>"
                     f"<td>{'' if optimum is None else optimum}</td>"
                     f"<td>{ratio_text(results.ratio(student, scene))}</td>"
                     f"<td>{row.get('ms_p95', '')}</td><td>{row.get('ms_max', '')}</td>"
                     f"<td>{row.get('lost_moves', '')}</td><td>{e(str(row.get('reason')))}</td>"
                     "</tr>")
    parts.append("</table></body></html>")
    write_atomically(path, "\n".join(parts).encode("utf-8"))
