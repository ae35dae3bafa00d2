import json
import subprocess
import sys
from pathlib import Path

import pytest

from intercept.cli import main

ROOT = Path(__file__).resolve().parents[1]


def write_map(tmp_path: Path) -> Path:
    path = tmp_path / "m.txt"
    path.write_text("0 0 0 0\n0 0 0 0\n0 0 1 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n")
    return path


def test_run_json_has_the_documented_keys(tmp_path, capsys):
    code = main(["run", "--map", str(write_map(tmp_path)), "--robot", "0,2", "--target", "5,3",
                 "--planner", "limited-astar", "--n", "300", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0
    assert {"caught", "moves", "reason", "ms_mean", "ms_max", "expansions_mean"} <= set(result)
    assert result["caught"] is True and result["moves"] > 0


def test_run_plot_writes_a_png(tmp_path, capsys):
    out = tmp_path / "plot.png"
    assert main(["run", "--map", str(write_map(tmp_path)), "--robot", "0,2", "--target", "5,3",
                 "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--map", "absent.txt", "--robot", "0,0", "--target", "1,1"], "absent.txt: no such file"),
        (["--map", "{map}", "--robot", "0,0", "--target", "2,2"], "target start (2, 2) is on an obstacle"),
        (["--map", "{map}", "--robot", "0,0", "--target", "9,9"], "outside the 6x4 map"),
        (["--map", "{map}", "--robot", "0,0", "--target", "1,1", "--planner", "nope"], "unknown planner"),
        (["--map", "{map}", "--robot", "0,0"], "--map needs --robot X,Y and --target X,Y"),
    ],
)
def test_bad_input_is_one_line_without_traceback(tmp_path, args, message):
    args = [a.replace("{map}", str(write_map(tmp_path))) for a in args]
    result = subprocess.run([sys.executable, "-m", "intercept", "run", *args], cwd=tmp_path,
                            capture_output=True, text=True, env={"PYTHONPATH": str(ROOT)})
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in result.stderr


def test_course_scene_by_the_cli(course_maps, capsys):
    assert main(["run", "--map", str(course_maps / "map4.txt.gz"), "--robot", "0,0",
                 "--target", "5,6", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["moves"] == 9


def test_a_bug_keeps_its_traceback_and_debug_shows_a_planners(tmp_path):
    """Only the project's own errors are one line; a failing planner's traceback needs --debug."""
    plugin = tmp_path / "broken.py"
    plugin.write_text("from planners.protocol import Planner\n"
                      "class Broken(Planner):\n"
                      "    def plan(self, robot, target, emit):\n"
                      "        yield\n"
                      "        return 1 / 0\n")
    args = [sys.executable, "-m", "intercept", "run", "--map", str(write_map(tmp_path)),
            "--robot", "0,2", "--target", "5,3", "--planner", f"{plugin}:Broken"]
    quiet = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True,
                           env={"PYTHONPATH": str(ROOT)})
    assert "ZeroDivisionError" in quiet.stdout and "Traceback" not in quiet.stderr
    loud = subprocess.run([*args, "--debug"], cwd=tmp_path, capture_output=True, text=True,
                          env={"PYTHONPATH": str(ROOT)})
    assert "Traceback" in loud.stderr and "return 1 / 0" in loud.stderr


def test_an_internal_error_is_not_dressed_up_as_bad_input(monkeypatch, tmp_path):
    def bug(args):
        raise KeyError("a bug in Intercept")

    monkeypatch.setattr("intercept.run.run", bug)
    with pytest.raises(KeyError):
        main(["run", "--map", str(write_map(tmp_path)), "--robot", "0,2", "--target", "5,3"])
