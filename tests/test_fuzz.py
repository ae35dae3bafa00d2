"""The fuzz suite: mutated files in every map format and scenarios, random course text, random
PNG images of every pixel mode and random command lines. Each input is read right or refused
with one line; nothing else is raised (see tests/fuzz_inputs.py; benchmarks/robustness.py
counts the same over many more inputs for the README).
"""

from __future__ import annotations

import tempfile
from io import BytesIO
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from intercept.cli import main
from planners.maps.course_text import _parse_course_slowly, parse_course
from planners.maps.files import MapError, parse_png
from tests import fuzz_inputs

FAST = settings(max_examples=150, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture])
edits = st.lists(st.tuples(st.integers(0, 5), st.integers(0, 1 << 16), st.integers(0, 1 << 16)),
                 min_size=1, max_size=6)


@pytest.fixture(scope="module")
def folder() -> Path:
    with tempfile.TemporaryDirectory() as name:
        path = Path(name)
        fuzz_inputs.write_seed_files(path)
        yield path


@pytest.mark.parametrize("name", sorted(fuzz_inputs.SEEDS))
def test_the_seed_files_read(folder: Path, name: str) -> None:
    assert fuzz_inputs.outcome(
        lambda: fuzz_inputs.read_file(folder, name, fuzz_inputs.SEEDS[name])) == "read"


@pytest.mark.parametrize("name", sorted(fuzz_inputs.SEEDS))
@FAST
@given(changes=edits)
def test_mutated_files_are_read_or_refused_in_one_line(folder: Path, name: str,
                                                        changes: list) -> None:
    data = fuzz_inputs.mutate(fuzz_inputs.SEEDS[name], changes)
    result = fuzz_inputs.outcome(lambda: fuzz_inputs.read_file(folder, "fuzzed-" + name, data))
    assert result in ("read", "refused")


course_bytes = st.lists(st.sampled_from([b"0", b"1", b" ", b"\t", b"\r", b"\n", b"\r\n", b"00",
                                          b"0.0", b"1e0", b",", b"2", b"x"]), max_size=60)


@settings(max_examples=400, deadline=None)
@given(pieces=course_bytes)
def test_the_fast_course_reader_agrees_with_the_careful_one(pieces: list[bytes]) -> None:
    data = b"".join(pieces)
    try:
        careful = _parse_course_slowly(data, "<map>")
    except MapError:
        careful = None
    try:
        fast = parse_course(data, "<map>")
    except MapError:
        fast = None
    assert (fast is None) == (careful is None)
    if fast is not None:
        assert np.array_equal(fast, careful)


@settings(max_examples=100, deadline=None)
@given(
    width=st.integers(1, 7), height=st.integers(1, 7), seed=st.integers(0, 2**32 - 1),
    mode=st.sampled_from(["1", "L", "LA", "P", "RGB", "RGBA", "I;16", "I"]),
)
def test_png_images_of_every_mode_read_as_drawn(width: int, height: int, seed: int,
                                                mode: str) -> None:
    blocked = np.random.default_rng(seed).random((width, height)) < 0.5
    grey = np.where(blocked.T[::-1], 0, 255).astype(np.uint8)
    if mode in ("I;16", "I"):
        image = Image.fromarray(grey.astype(np.uint16) * 257)
    elif mode in ("LA", "RGBA"):
        image = Image.fromarray(grey).convert(mode)  # opaque: alpha 255 everywhere
    else:
        image = Image.fromarray(grey).convert(mode)
    out = BytesIO()
    image.save(out, format="PNG")
    assert np.array_equal(parse_png(out.getvalue()), blocked)


@settings(max_examples=120, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(picks=st.lists(st.integers(0, 1000), max_size=9))
def test_random_command_lines_end_with_a_status_not_a_traceback(
    folder: Path, capsys: pytest.CaptureFixture[str], picks: list[int]
) -> None:
    argv = fuzz_inputs.command_line(picks, folder)
    if not argv:
        return
    code = main(argv)
    captured = capsys.readouterr()
    assert code in (0, 2)
    if code == 2:
        (line,) = captured.err.strip().splitlines()
        assert line.startswith(f"intercept {argv[0]}: error: ")
