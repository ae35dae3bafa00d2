"""After ``pip install .`` the course works from any folder: the wheel carries the lessons, the
project's maps and the palette, and nothing looks for the course's shared maps under
site-packages. One wheel is built and installed into a fresh venv for the whole module; the
venv reuses the dependencies of the environment running the tests (a ``.pth`` file naming its
site-packages, after the venv's own), so nothing is downloaded. Reusing the system's instead
(``system_site_packages``) found no numpy when the tests ran in a venv made from a system
Python without it, as a new user's are."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
#: What a source distribution holds: the packages and the data folders, not tests nor .git.
SOURCES = ("setup.py", "pyproject.toml", "README.md", "planners", "game", "tui", "intercept",
           "assets", "lessons", "maps")
BOUND = 300  # seconds for any one command: building, installing, a lesson's check


def _run(command: list[str], cwd: Path, **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=BOUND,
                          env={**os.environ, "PYTHONPATH": "", **env})


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The bin folder of a venv with the built wheel installed."""
    pytest.importorskip("wheel", reason="building the wheel needs the 'wheel' package")
    root = tmp_path_factory.mktemp("install")
    source = root / "source"
    source.mkdir()
    for name in SOURCES:
        item = REPO / name
        if item.is_dir():
            shutil.copytree(item, source / name,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(item, source / name)
    built = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                  "-q", "-w", str(root / "dist"), str(source)], cwd=root)
    assert built.returncode == 0, built.stderr
    venv.EnvBuilder(with_pip=False).create(root / "venv")
    python = root / "venv" / "bin" / "python"
    wheel = next((root / "dist").glob("intercept-*.whl"))
    done = _run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps",
                 "--no-index", "-q", str(wheel)], cwd=root)
    assert done.returncode == 0, done.stderr
    _reuse_running_packages(python)  # after: pip would take this environment's copy for it
    return python.parent


def _reuse_running_packages(python: Path) -> None:
    """Let the venv of ``python`` import what this environment has installed (numpy, pygame, ...),
    its own site-packages first, so the wheel installed there is the ``intercept`` it runs."""
    ask = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    own = subprocess.run([str(python), "-c", ask], capture_output=True, text=True,
                         timeout=BOUND, check=True).stdout.strip()
    running = dict.fromkeys(sysconfig.get_paths()[key] for key in ("purelib", "platlib"))
    (Path(own) / "running_environment.pth").write_text("".join(f"{path}\n" for path in running))


def test_a_lesson_opens_and_checks_from_any_folder(installed: Path, tmp_path: Path) -> None:
    checked = _run([str(installed / "intercept"), "lesson", "1", "--check"], cwd=tmp_path)
    assert checked.returncode == 0, checked.stdout + checked.stderr
    assert "site-packages/intercept/lessons/01-astar.md" in checked.stdout
    assert "every figure as quoted" in checked.stdout


def test_every_front_end_finds_the_installed_lessons_and_maps(installed: Path,
                                                              tmp_path: Path) -> None:
    """``lesson``, ``tui --lesson`` and ``serve --lesson`` all open what find_lesson finds; a
    lesson on a project map (lesson 3's node-limit scene) builds its world from package data."""
    script = ("from intercept.lesson_files import find_lesson\n"
              "from game.engine.lessons.format import load_lesson\n"
              "from game.engine.lessons.run import LessonRun\n"
              "run = LessonRun(load_lesson(find_lesson('3')))\n"
              "print(run.lesson.path, run.scenario.world.grid.width)\n")
    opened = _run([str(installed / "python"), "-c", script], cwd=tmp_path)
    assert opened.returncode == 0, opened.stderr
    assert "site-packages/intercept/lessons/03-node-limit.md" in opened.stdout


def test_an_unknown_lesson_lists_the_course(installed: Path, tmp_path: Path) -> None:
    missing = _run([str(installed / "intercept"), "lesson", "99", "--check"], cwd=tmp_path)
    assert missing.returncode == 2
    assert "the course has lessons 1, 2, 3" in missing.stderr


def test_bench_without_maps_says_where_it_looked_and_what_to_pass(installed: Path,
                                                                  tmp_path: Path) -> None:
    bench = _run([str(installed / "intercept"), "bench", "--suite", "course"], cwd=tmp_path)
    assert bench.returncode == 2
    message = bench.stderr.strip()
    assert "--maps DIR" in message and "SCENES.md" in message
    assert "site-packages" not in message


def test_serve_finds_the_installed_lesson(installed: Path, tmp_path: Path) -> None:
    """``serve --lesson 1`` checks the lesson before it serves: it gets as far as the address."""
    with socket.socket() as probe:  # a free port for the moment
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen([str(installed / "intercept"), "serve", "--lesson", "1",
                               "--port", str(port)], cwd=tmp_path, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True,
                              env={**os.environ, "PYTHONPATH": ""})
    try:
        assert server.stdout is not None
        first = server.stdout.readline()
    finally:
        server.terminate()
        server.wait(timeout=BOUND)
    assert first.startswith("Serving Intercept on http://"), server.stderr.read()


def test_the_installed_game_carries_its_font_and_licence(installed: Path, tmp_path: Path) -> None:
    script = ("from importlib.resources import files\n"
              "print(all(files('assets').joinpath(name).is_file()"
              " for name in ('DejaVuSans.ttf', 'DejaVuSans-LICENSE.txt', 'palette.toml')))\n")
    found = _run([str(installed / "python"), "-c", script], cwd=tmp_path)
    assert found.returncode == 0, found.stderr
    assert found.stdout.strip() == "True"
