"""The pure parts of the desktop front end load without pygame, so they stay testable alone."""

import subprocess
import sys


def test_viewport_session_and_scores_do_not_import_pygame():
    code = (
        "import sys, game.desktop.viewport, game.desktop.session, game.engine.scores; "
        "sys.exit('pygame' in sys.modules)"
    )
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0
