"""The built-in narration, as Markdown both front ends show: what the chosen planner does
(its summary, docstring and parameters) and how to read the picture, in the palette's colour
words (the terminal's narration pane, the desktop's panel with I)."""

from __future__ import annotations

from game.engine.layers import Layer
from game.engine.palette import palette
from planners.registry import PlannerInfo, planner_parameters


def planner_explanation(planner: PlannerInfo) -> str:
    """What ``planner`` does and how to read the picture; its keys (s, m, b) are the same
    in both front ends."""
    def plain(text: str) -> str:  # "A*" and "RTAA*" must not start emphasis
        return text.replace("*", r"\*")

    doc = plain(planner.doc)
    word = {layer: look.word for layer, look in palette().looks.items()}
    params = ", ".join(f"`{p.name}` = {p.default}" for p in planner_parameters(planner))
    return "\n\n".join(part for part in (
        f"# {planner.name}",
        f"**{plain(planner.summary)}**" if planner.summary else "",
        doc,
        f"Parameters (their defaults): {params}." if params else "",
        "## Reading the picture",
        "Before every move the robot searches towards the target. "
        f"{word[Layer.OPEN].capitalize()} cells are **OPEN** (generated, waiting to be "
        f"expanded), {word[Layer.EXPANDED]} cells are "
        f"**EXPANDED**, {word[Layer.OUTER]} cells are **OUTER** (generated after the node limit "
        f"was reached). The {word[Layer.FRONTIER]} cell is the chosen frontier node and the "
        f"{word[Layer.PATH]} line the path the robot will follow. Press `s` to reveal one search "
        "event, `m` for a whole move, `b` to go back.",
    ) if part)
