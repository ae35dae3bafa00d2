import gzip

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planners.maps.atomic import SaveError
from planners.maps.files import MapError, parse_course, parse_movingai, read_map, write_map
from planners.maps.scenario import format_inline_map, parse_inline_map

maps = arrays(bool, st.tuples(st.integers(1, 12), st.integers(1, 12)))


@settings(max_examples=40, deadline=None)
@given(blocked=maps, name=st.sampled_from(["m.txt", "m.txt.gz", "m.map", "m.png", "m.map.gz"]))
def test_every_format_reads_back_what_it_wrote(tmp_path_factory, blocked, name):
    path = tmp_path_factory.mktemp("maps") / name
    write_map(blocked, path)
    assert np.array_equal(read_map(path), blocked)


@settings(max_examples=40, deadline=None)
@given(blocked=maps)
def test_inline_maps_read_back(blocked):
    assert np.array_equal(parse_inline_map(format_inline_map(blocked)), blocked)


def test_course_text_is_line_x_column_y():
    blocked = parse_course(b"0 1 1\n0 0 0\n")
    assert blocked.shape == (2, 3)
    assert blocked[0, 1] and blocked[0, 2] and not blocked[1, 2]


def test_course_text_accepts_wide_spacing_crlf_and_float_spellings():
    assert parse_course(b"  0  1\r\n  1  0\r\n").tolist() == [[False, True], [True, False]]
    assert parse_course(b"0.0 1.000\n1e0 0\n").tolist() == [[False, True], [True, False]]


@pytest.mark.parametrize("content", [b"0 1 \n 1 0\n", b"0 1\n1  0\n", b"0 1\n1 0", b"0 1\n\n1 0\n"])
def test_irregular_layouts_read_the_same(content):
    assert parse_course(content).tolist() == [[False, True], [True, False]]


def test_gzip_is_detected_by_content(tmp_path):
    path = tmp_path / "map.txt"
    path.write_bytes(gzip.compress(b"0 0\n0 1\n"))
    assert read_map(path)[1, 1]


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"0 1\n1 0 1\n", "bad.txt:2: row has 3 values, expected 2 like line 1"),
        (b"0 2\n", "bad.txt:1: value '2' is not 0 or 1"),
        (b"0 1\n0 x\n", "bad.txt:2: 'x' is not a number"),
        (b"", "bad.txt: empty file"),
        (b"\n  \n", "bad.txt: empty file"),
    ],
)
def test_bad_course_files_name_file_line_and_problem(tmp_path, content, message):
    path = tmp_path / "bad.txt"
    path.write_bytes(content)
    with pytest.raises(MapError) as caught:
        read_map(path)
    assert str(caught.value) == f"{tmp_path}/{message}"


def test_unknown_format_and_missing_file(tmp_path):
    with pytest.raises(MapError, match="unknown map format '.xyz'"):
        read_map(tmp_path / "m.xyz")
    with pytest.raises(MapError, match="no such file"):
        read_map(tmp_path / "absent.txt")


def test_movingai_first_line_is_y0_and_terrain_codes():
    text = "type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n"
    blocked = parse_movingai(text)
    assert blocked.shape == (3, 2)
    assert blocked[:, 0].tolist() == [False, True, True]
    assert blocked[:, 1].tolist() == [False, False, True]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("type octile\nheight 2\nwidth 3\nmap\n...\n", "header says 2 rows, the file has 1"),
        ("type octile\nheight 1\nwidth 3\nmap\n..\n", "m.map:5: row has 2 cells, header says 3"),
        ("type octile\nheight 1\nwidth 2\nmap\n.x\n", "m.map:5: unknown terrain 'x'"),
        ("type octile\nwidth 2\nmap\n..\n", "header has no 'height' line"),
        ("height 1\nwidth 1\n", "no 'map' line"),
    ],
)
def test_bad_movingai_files(text, message):
    with pytest.raises(MapError, match=message):
        parse_movingai(text, "m.map")


def test_png_dark_is_obstacle_and_bottom_row_is_y0(tmp_path):
    from PIL import Image

    pixels = np.full((2, 3), 255, dtype=np.uint8)  # 2 rows (y) by 3 columns (x)
    pixels[1, 0] = 0  # bottom-left pixel
    Image.fromarray(pixels).save(tmp_path / "m.png")
    blocked = read_map(tmp_path / "m.png")
    assert blocked.shape == (3, 2) and blocked[0, 0] and blocked.sum() == 1


def test_a_failed_save_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "m.txt"
    write_map(np.zeros((2, 2), dtype=bool), path)
    before = path.read_bytes()

    def broken(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("planners.maps.atomic.os.replace", broken)
    with pytest.raises(SaveError, match="No space left"):
        write_map(np.ones((2, 2), dtype=bool), path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["m.txt"]


SIZES = {"map0": (6, 4), "map1": (1825, 2332), "map2": (8, 10), "map3": (473, 436),
         "map4": (6, 7), "map5": (42, 70), "map6": (35, 37)}


@pytest.mark.parametrize("name", sorted(SIZES))
def test_course_maps_have_their_documented_sizes(course_grid, name):
    assert course_grid(name).shape == SIZES[name]


def test_moving_ai_sample_maps_read(movingai_maps):
    for path in sorted(movingai_maps.glob("*.map")):
        blocked = read_map(path)
        assert blocked.ndim == 2 and 0 < blocked.mean() < 1
