"""Reading pictures back in the tests (Pillow, the project's one image library)."""

from pathlib import Path

import numpy as np
from PIL import Image, ImageSequence


def read_frames(path: Path) -> np.ndarray:
    """Every frame of a GIF as RGB: (frames, height, width, 3)."""
    with Image.open(path) as image:
        return np.stack([np.asarray(frame.convert("RGB")) for frame in ImageSequence.Iterator(image)])


def read_image(path: Path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))
