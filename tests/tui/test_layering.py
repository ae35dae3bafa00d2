"""The terminal app stays on the UI-free engine: no pygame, no desktop game."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_tui_never_loads_pygame_or_the_desktop_game() -> None:
    code = (
        "import sys, tui.app, tui.serve, tui.command\n"
        "bad = [m for m in sys.modules\n"
        "       if m == 'pygame' or m.startswith(('pygame.', 'game.desktop'))]\n"
        "print(','.join(bad))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True, cwd=ROOT)
    assert result.stdout.strip() == ""
