"""Every desktop test runs headless: SDL's dummy video and audio drivers, chosen before pygame
opens anything."""

import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
