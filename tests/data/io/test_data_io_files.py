"""Image, depth PNG, YAML and JSON readers/writers: round trips, OpenCDA YAML tags, broken files, atomicity."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from bm2cp.data.io import (finite_array, read_depth_png, read_image, read_json, read_yaml, write_depth_png,
                           write_image, write_json, write_yaml)
from bm2cp.errors import DataFormatError


def _smooth_image(h: int = 24, w: int = 32) -> np.ndarray:
    yy, xx = np.mgrid[0:h, 0:w]
    return np.stack([xx * 255 // w, yy * 255 // h, (xx + yy) * 4 % 256], axis=-1).astype(np.uint8)


def test_png_round_trip_is_exact_and_jpg_close(tmp_path):
    img = _smooth_image()
    write_image(tmp_path / "a.png", img)
    np.testing.assert_array_equal(read_image(tmp_path / "a.png"), img)
    write_image(tmp_path / "a.jpg", img)
    back = read_image(tmp_path / "a.jpg")
    assert back.shape == img.shape and back.dtype == np.uint8
    assert np.abs(back.astype(int) - img).mean() < 4


def test_greyscale_and_rgba_become_rgb(tmp_path):
    Image.fromarray(np.full((4, 5), 77, np.uint8)).save(tmp_path / "g.png")
    Image.fromarray(np.full((4, 5, 4), 9, np.uint8), mode="RGBA").save(tmp_path / "r.png")
    assert read_image(tmp_path / "g.png").shape == (4, 5, 3) and read_image(tmp_path / "g.png")[0, 0, 2] == 77
    assert read_image(tmp_path / "r.png").shape == (4, 5, 3)


def test_corrupt_png_and_truncated_jpg(tmp_path):
    write_image(tmp_path / "a.png", _smooth_image(64, 64))
    raw = (tmp_path / "a.png").read_bytes()
    (tmp_path / "bad.png").write_bytes(raw[:40] + b"\x00" * 60 + raw[100:])
    with pytest.raises(DataFormatError, match="corrupt or truncated") as info:
        read_image(tmp_path / "bad.png")
    assert info.value.path == tmp_path / "bad.png"
    rng = np.random.default_rng(0)
    write_image(tmp_path / "a.jpg", rng.integers(0, 255, (64, 64, 3), dtype=np.uint8))
    raw = (tmp_path / "a.jpg").read_bytes()
    (tmp_path / "cut.jpg").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(DataFormatError, match="corrupt or truncated"):
        read_image(tmp_path / "cut.jpg")
    (tmp_path / "junk.png").write_bytes(b"not an image at all")
    with pytest.raises(DataFormatError):
        read_image(tmp_path / "junk.png")
    with pytest.raises(DataFormatError, match="not found"):
        read_image(tmp_path / "missing.png")


def test_write_image_refuses_wrong_arrays(tmp_path):
    with pytest.raises(ValueError):
        write_image(tmp_path / "a.png", np.zeros((4, 4), np.uint8))
    with pytest.raises(ValueError):
        write_image(tmp_path / "a.png", np.zeros((4, 4, 3), np.float32))
    with pytest.raises(ValueError):
        write_image(tmp_path / "a.bmp", np.zeros((4, 4, 3), np.uint8))
    assert not any(tmp_path.iterdir())


def test_depth_png_round_trip_and_none(tmp_path):
    depth = np.array([[0.0, 1.0, 2.5], [100.0, np.nan, -3.0], [np.inf, 255.99, 300.0]], np.float32)
    write_depth_png(tmp_path / "d.png", depth)
    with Image.open(tmp_path / "d.png") as im:
        assert im.mode.startswith("I")
        raw = np.asarray(im)
    assert raw[0, 1] == 256 and raw[1, 0] == 25600 and raw[2, 2] == 65535
    back = read_depth_png(tmp_path / "d.png")
    assert back.dtype == np.float32
    np.testing.assert_allclose(back[0], [0.0, 1.0, 2.5])
    assert back[1, 1] == 0 and back[1, 2] == 0 and back[2, 0] == 0  # non-finite and negative -> no surface
    np.testing.assert_allclose(back[2, 2], 65535 / 256)
    rng = np.random.default_rng(1)
    d = rng.uniform(0.5, 80, (8, 9)).astype(np.float32)
    write_depth_png(tmp_path / "r.png", d)
    np.testing.assert_allclose(read_depth_png(tmp_path / "r.png"), d, atol=0.5 / 256 + 1e-6)


def test_depth_png_rejects_colour_image(tmp_path):
    write_image(tmp_path / "c.png", _smooth_image())
    with pytest.raises(DataFormatError, match="16-bit"):
        read_depth_png(tmp_path / "c.png")


def test_yaml_opencda_tags_and_floats(tmp_path):
    text = """
lidar_pose: !!python/tuple [1.0, 2.0, 3.0, 0.0, 90.0, 0.0]
ego_speed: !!python/object/apply:numpy.core.multiarray.scalar
- !!python/object/apply:numpy.dtype
  args: [f8, false, true]
  state: !!python/tuple [3, <, null, null, null, -1, -1, 0]
- !!binary |
  AAAAAAAAJEA=
small: 1e-05
big: 3E+2
name: "000069"
"""
    (tmp_path / "a.yaml").write_text(text)
    data = read_yaml(tmp_path / "a.yaml")
    assert data["lidar_pose"] == [1.0, 2.0, 3.0, 0.0, 90.0, 0.0]
    assert data["ego_speed"] == 10.0
    assert data["small"] == 1e-05 and isinstance(data["small"], float) and data["big"] == 300.0
    assert data["name"] == "000069"


def test_yaml_refuses_unsafe_tags_and_bad_files(tmp_path):
    p = tmp_path / "x.yaml"
    p.write_text("a: !!python/object/apply:os.system ['echo pwned']\n")
    with pytest.raises(DataFormatError, match="unsafe"):
        read_yaml(p)
    p.write_text("a: !!python/name:builtins.eval\n")
    with pytest.raises(DataFormatError, match="unsafe"):
        read_yaml(p)
    p.write_text("a: [1, 2\nb: 3\n")
    with pytest.raises(DataFormatError, match="bad YAML"):
        read_yaml(p)
    p.write_text("- 1\n- 2\n")
    with pytest.raises(DataFormatError, match="mapping"):
        read_yaml(p)
    p.write_text("")
    with pytest.raises(DataFormatError, match="mapping"):
        read_yaml(p)
    p.write_bytes(b"a: \xff\xfe\x00bad")
    with pytest.raises(DataFormatError):
        read_yaml(p)


def test_yaml_and_json_round_trip_with_numpy(tmp_path):
    data = {"m": np.eye(3), "v": np.float32(1.5), "i": np.int64(7), "t": (1, 2), "nested": {5: [np.arange(2)]}}
    write_yaml(tmp_path / "a.yaml", data)
    back = read_yaml(tmp_path / "a.yaml")
    assert back == {"m": np.eye(3).tolist(), "v": 1.5, "i": 7, "t": [1, 2], "nested": {5: [[0, 1]]}}
    write_json(tmp_path / "a.json", {"m": np.eye(2), "x": [np.float64(0.25)]})
    assert read_json(tmp_path / "a.json") == {"m": [[1.0, 0.0], [0.0, 1.0]], "x": [0.25]}


def test_json_errors_and_atomic_refusal(tmp_path):
    p = tmp_path / "a.json"
    p.write_text('{"a": [1, 2,')
    with pytest.raises(DataFormatError, match="bad JSON"):
        read_json(p)
    write_json(p, {"ok": 1})
    with pytest.raises(ValueError):
        write_json(p, {"bad": float("nan")})
    assert read_json(p) == {"ok": 1}  # the old file survives a failed write
    assert sorted(x.name for x in tmp_path.iterdir()) == ["a.json"]


def test_finite_array_checks(tmp_path):
    np.testing.assert_array_equal(finite_array(tmp_path, [[1], [2], [3]], (3,), "t"), [1, 2, 3])
    with pytest.raises(DataFormatError, match="shape"):
        finite_array(tmp_path, [[1, 2], [3, 4]], (3, 3), "intrinsic")
    with pytest.raises(DataFormatError, match="non-finite"):
        finite_array(tmp_path, [1, float("inf"), 3], (3,), "t")
    with pytest.raises(DataFormatError, match="numeric"):
        finite_array(tmp_path, [[1, 2], [3]], (3,), "t")
    with pytest.raises(DataFormatError, match="missing"):
        finite_array(tmp_path, None, (3,), "t")
