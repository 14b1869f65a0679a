"""YAML / JSON readers and value checks against hostile input: alias bombs, deep nesting, huge integers, errors
that must stay on one line, and image headers checked before decoding (issue #15)."""

from __future__ import annotations

import time

import numpy as np
import pytest

from bm2cp.data.io import finite_array, image_size, read_image, read_json, read_yaml, short_repr, write_image
from bm2cp.errors import DataFormatError

#: A "billion laughs": 9 levels of 9 aliases, 9**9 (~390 million) scalars once expanded, from 400 bytes.
BOMB = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]\n" for i in range(1, 9))


def _yaml_error(path, text: str | bytes) -> DataFormatError:
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(DataFormatError) as info:
        read_yaml(path)
    assert info.value.path == path
    assert "\n" not in str(info.value), str(info.value)
    return info.value


@pytest.mark.parametrize("tail", ["extent: *a8\n", "camera0:\n  intrinsic: *a8\n", "x: {<<: *a8}\n"])
def test_alias_bomb_is_refused_in_well_under_a_second(tmp_path, tail):
    start = time.perf_counter()
    err = _yaml_error(tmp_path / "bomb.yaml", BOMB + tail)
    assert time.perf_counter() - start < 1.0
    assert "alias bomb" in err.problem and "line " in err.problem and "under key a" in err.problem
    assert len(str(err)) < 400


def test_a_few_legitimate_aliases_are_fine(tmp_path):
    # PyYAML's dumper (OpenCDA's) writes an anchor when one list is referenced twice.
    (tmp_path / "ok.yaml").write_text("true_ego_pos: &id001 [1.0, 2.0, 0.0, 0.0, 90.0, 0.0]\n"
                                      "predicted_ego_pos: *id001\n")
    data = read_yaml(tmp_path / "ok.yaml")
    assert data["predicted_ego_pos"] == data["true_ego_pos"] == [1.0, 2.0, 0.0, 0.0, 90.0, 0.0]


def test_recursive_and_too_deep_values_are_refused(tmp_path):
    assert "contains it" in _yaml_error(tmp_path / "r.yaml", "a: &a [1, *a]\n").problem
    assert "deeper than" in _yaml_error(tmp_path / "d.yaml", "a: " + "[" * 200 + "]" * 200 + "\n").problem


@pytest.mark.parametrize("text,words", [
    ("ego_speed: [23.2\nlidar_pose: [1, 2]\n", ["line 2, column 11", "while parsing a flow sequence at line 1"]),
    ("camera0:\n\tcords: [1]\n", ["line 2, column 1", "cannot start any token"]),
    ("a: &x 1\nb: &x 2\n", ["line 2", "duplicate anchor"]),
    ("a: *nothing\n", ["line 1", "undefined alias"]),
    ("a: 1\n---\nb: 2\n", ["line 2", "another document"]),
    (b"a: \xff\xfe\n", ["at byte 3", "invalid leading UTF-8 octet"]),
    (b"a: 1\x00\n", ["at byte 4", "control characters"]),
    ("a: !!python/object/apply:os.system [ls]\n", ["line 1", "refusing unsafe tag"]),
    ("a: !!python/object/apply:numpy.dtype [[f8]]\n", ["line 1", "malformed numpy dtype"]),
    ("a: 2001-13-45\n", ["bad YAML value", "month"]),
    ("a: " + "7" * 5000 + "\n", ["bad YAML value"]),  # Python refuses int() of more than 4300 digits
])
def test_yaml_errors_are_one_line_with_line_and_column(tmp_path, text, words):
    err = _yaml_error(tmp_path / "e.yaml", text)
    for w in words:
        assert w in err.problem, err.problem


def test_finite_array_refuses_huge_integers_booleans_and_implausible_values(tmp_path):
    p = tmp_path / "f.yaml"
    with pytest.raises(DataFormatError, match="lidar_pose holds an integer of about 40[01] digits"):
        finite_array(p, [10**400 - 1, 0, 0, 0, 0, 0], (6,), "lidar_pose")
    with pytest.raises(DataFormatError, match="beyond float64"):
        finite_array(p, [2**1010, 0, 0], (3,), "v")  # between 1000 bits and float64's end: numpy's overflow
    with pytest.raises(DataFormatError, match="where a number is expected"):
        finite_array(p, [True, 0, 0], (3,), "v")
    with pytest.raises(DataFormatError, match=r"v holds -1e\+06, beyond the plausible range \+-1000"):
        finite_array(p, [1.0, -1e6, 0.0], (3,), "v", bound=1e3)
    np.testing.assert_array_equal(finite_array(p, [[1], [2], [3]], (3,), "v", bound=3.0), [1, 2, 3])
    with pytest.raises(DataFormatError, match="not a numeric array"):
        finite_array(p, [[1, 2], [3]], (3,), "v")


def test_finite_array_never_walks_or_prints_a_huge_value(tmp_path):
    level = [0.0] * 9
    for _ in range(9):  # 9**10 numbers if expanded; shared lists, as an alias bomb builds them
        level = [level] * 9
    start = time.perf_counter()
    with pytest.raises(DataFormatError, match=r"must have shape \(3,\)") as info:
        finite_array(tmp_path / "f.yaml", level, (3,), "vehicles[1].extent")
    assert time.perf_counter() - start < 0.1 and len(str(info.value)) < 300
    with pytest.raises(DataFormatError, match=r"got \(1000000,\)"):
        finite_array(tmp_path / "f.yaml", np.zeros(10**6), (3,), "v")
    assert len(short_repr(level)) < 200


def test_json_deep_nesting_and_long_integers(tmp_path):
    p = tmp_path / "j.json"
    p.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(DataFormatError, match="nested too deeply"):
        read_json(p)
    p.write_text("[" + "9" * 5000 + "]")
    with pytest.raises(DataFormatError, match="bad JSON") as info:
        read_json(p)
    assert "\n" not in str(info.value)


def test_image_size_is_read_from_the_header_and_checked_before_decoding(tmp_path):
    p = tmp_path / "c.png"
    write_image(p, np.zeros((384, 512, 3), np.uint8))
    assert image_size(p) == (384, 512)
    seen = []

    def refuse(hw):
        seen.append(hw)
        raise DataFormatError(p, "wrong size")

    with pytest.raises(DataFormatError, match="wrong size"):
        read_image(p, check_size=refuse)
    assert seen == [(384, 512)]
    p.write_bytes(b"\x89PNG\r\n\x1a\n garbage")
    with pytest.raises(DataFormatError, match="corrupt image header"):
        image_size(p)
    with pytest.raises(DataFormatError, match="not found"):
        image_size(tmp_path / "none.png")
