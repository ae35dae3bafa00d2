"""The terminal app stays on the UI-free engine: no pygame, no desktop game."""

import subprocess
import sys


def test_the_tui_never_loads_pygame_or_the_desktop_game() -> None:
    code = (
        "import sys, tui.app, tui.serve, tui.command\n"
        "bad = [m for m in sys.modules if m == 'pygame' or m.startswith(('pygame.', 'game.desktop'))]\n"
        "print(','.join(bad))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == ""
