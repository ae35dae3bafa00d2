"""What the seed paper reports for a course scene, read from the course's SCENES.md.

A lesson that sets the paper's figure beside the project's quotes ``{{paper_moves = 645}}``:
the figure is looked up in the listing beside the step's map file (by the map's name and the
two starts), so a lesson cannot misquote the paper, and a world that is not a course scene
has no paper figure.
"""

from __future__ import annotations

import re

from planners.maps.scenario import Scenario

_ROW = re.compile(r"^\|\s*(?P<scene>\w+)\s*\|\s*(?P<map>\w+)\s*\|\s*\((?P<robot>\d+,\s*\d+)\)\s*\|"
                  r"\s*\((?P<target>\d+,\s*\d+)\)\s*\|\s*(?P<paper>[^|]*?)\s*\|\s*$")


def paper_moves(scenario: Scenario) -> int | str | None:
    """The paper's moves to catch on this scenario's course scene ("not reported" if the paper
    gives none), or None when the world is not a scene of the course listing."""
    path = scenario.map_path
    if path is None or not (path.parent / "SCENES.md").is_file():
        return None
    world = scenario.world
    starts = (f"{world.robot[0]},{world.robot[1]}", f"{world.target[0]},{world.target[1]}")
    name = path.name.split(".")[0]
    for line in (path.parent / "SCENES.md").read_text(encoding="utf-8").splitlines():
        row = _ROW.match(line)
        if row is None or row["map"] != name:
            continue
        if (row["robot"].replace(" ", ""), row["target"].replace(" ", "")) == starts:
            paper = row["paper"]
            return int(paper) if paper.isdigit() else paper
    return None
