"""PCD reader/writer: round trips, Open3D-style packed rgb, intensity rules, and every kind of broken file."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from bm2cp.data.io import normalise_intensity, read_pcd, write_pcd
from bm2cp.errors import DataFormatError


def _points(n: int = 200, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    pts = rng.uniform([-50, -50, -3, 0], [50, 50, 2, 1], size=(n, 4)).astype(np.float32)
    pts[0, 3], pts[1, 3] = 0.0, 1.0
    return pts


def _header(fields: str, sizes: str, types: str, n: int, data: str, counts: str | None = None) -> bytes:
    counts = counts or " ".join("1" for _ in fields.split())
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {sizes}\nTYPE {types}\nCOUNT {counts}\n"
            f"WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n").encode()


@pytest.mark.parametrize("encoding", ["ascii", "binary"])
@pytest.mark.parametrize("field", ["intensity", "rgb"])
def test_pcd_round_trip(tmp_path, encoding, field):
    pts = _points()
    write_pcd(tmp_path / "a.pcd", pts, encoding=encoding, intensity_field=field)
    text = (tmp_path / "a.pcd").read_bytes()
    assert f"FIELDS x y z {field}".encode() in text and f"DATA {encoding}".encode() in text
    back = read_pcd(tmp_path / "a.pcd")
    assert back.dtype == np.float32 and back.shape == pts.shape
    np.testing.assert_array_equal(back[:, :3], pts[:, :3])  # float32 coordinates are exact in both encodings
    tol = 0.5 / 255 + 1e-7 if field == "rgb" else 0.0
    np.testing.assert_allclose(back[:, 3], pts[:, 3], atol=tol)
    assert back[:, 3].min() >= 0 and back[:, 3].max() <= 1


def test_pcd_empty_cloud_round_trip(tmp_path):
    write_pcd(tmp_path / "e.pcd", np.zeros((0, 4), np.float32), encoding="binary")
    assert read_pcd(tmp_path / "e.pcd").shape == (0, 4)


def test_open3d_ascii_rgb_red_channel_is_intensity(tmp_path):
    # Open3D writes the colour as a float whose bits are 0x00RRGGBB, printed with %.10g (tiny denormals).
    colours = [(255, 255, 255), (51, 0, 7), (0, 200, 200)]
    lines = []
    for k, (r, g, b) in enumerate(colours):
        packed = struct.unpack("<f", struct.pack("<I", (r << 16) | (g << 8) | b))[0]
        lines.append(f"{k + 1.5:.10g} {-2.25:.10g} {0.5:.10g} {packed:.10g}")
    (tmp_path / "o3d.pcd").write_bytes(_header("x y z rgb", "4 4 4 4", "F F F F", 3, "ascii")
                                       + ("\n".join(lines) + "\n").encode())
    pts = read_pcd(tmp_path / "o3d.pcd")
    np.testing.assert_allclose(pts[:, 3], [1.0, 51 / 255, 0.0], atol=1e-7)
    np.testing.assert_allclose(pts[:, :3], [[1.5, -2.25, 0.5], [2.5, -2.25, 0.5], [3.5, -2.25, 0.5]])


def test_rgb_as_unsigned_integer_field(tmp_path):
    rec = np.array([(1.0, 2.0, 3.0, (128 << 16) | 5)], dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                                                              ("rgb", "<u4")])
    (tmp_path / "u.pcd").write_bytes(_header("x y z rgb", "4 4 4 4", "F F F U", 1, "binary") + rec.tobytes())
    np.testing.assert_allclose(read_pcd(tmp_path / "u.pcd")[0, 3], 128 / 255, atol=1e-7)


def test_field_i_and_dair_8bit_intensity(tmp_path):
    # DAIR-style binary with 0..255 intensities in a field named i, plus a padding field and a COUNT 2 field.
    n = 4
    dtype = [("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("i", "<f4"), ("_", "<u1"), ("ring", "<u2", (2,))]
    rec = np.zeros(n, dtype=dtype)
    rec["x"], rec["y"], rec["z"], rec["i"] = [1, 2, 3, 4], 0.5, -1.0, [0, 64, 128, 255]
    (tmp_path / "d.pcd").write_bytes(_header("x y z i _ ring", "4 4 4 4 1 2", "F F F F U U", n, "binary",
                                             counts="1 1 1 1 1 2") + rec.tobytes())
    pts = read_pcd(tmp_path / "d.pcd")
    np.testing.assert_allclose(pts[:, 3], np.array([0, 64, 128, 255]) / 256.0)
    np.testing.assert_allclose(pts[:, 0], [1, 2, 3, 4])


def test_normalise_intensity_rules():
    np.testing.assert_allclose(normalise_intensity(np.array([0.0, 0.5, 1.0])), [0.0, 0.5, 1.0])
    np.testing.assert_allclose(normalise_intensity(np.array([0.0, 128.0, 255.0])), [0.0, 0.5, 255 / 256])
    np.testing.assert_allclose(normalise_intensity(np.array([0.0, 32768.0, 65535.0])), [0.0, 0.5, 65535 / 65536])


def test_xyz_only_gets_zero_intensity(tmp_path):
    (tmp_path / "x.pcd").write_bytes(_header("x y z", "4 4 4", "F F F", 2, "ascii") + b"1 2 3\n4 5 6\n")
    pts = read_pcd(tmp_path / "x.pcd")
    np.testing.assert_array_equal(pts, [[1, 2, 3, 0], [4, 5, 6, 0]])


@pytest.mark.parametrize("encoding", ["ascii", "binary"])
def test_non_finite_points_dropped(tmp_path, encoding):
    pts = _points(10)
    pts[2, 0], pts[5, 1], pts[7, 3] = np.nan, np.inf, np.nan
    write_pcd(tmp_path / "n.pcd", pts, encoding=encoding, intensity_field="intensity")
    # the writer maps a NaN intensity to 0, so only the two bad coordinates go
    back = read_pcd(tmp_path / "n.pcd")
    assert len(back) == 8 and np.isfinite(back).all()
    text = _header("x y z intensity", "4 4 4 4", "F F F F", 3, "ascii") + b"1 2 3 0.5\nnan 1 1 0.1\n1 1 1 nan\n"
    (tmp_path / "t.pcd").write_bytes(text)
    np.testing.assert_array_equal(read_pcd(tmp_path / "t.pcd"), [[1, 2, 3, 0.5]])


def _expect(path, *words):
    with pytest.raises(DataFormatError) as info:
        read_pcd(path)
    assert info.value.path == path
    for w in words:
        assert w in info.value.problem, info.value.problem
    return info.value


def test_truncated_binary(tmp_path):
    write_pcd(tmp_path / "a.pcd", _points(50), encoding="binary")
    raw = (tmp_path / "a.pcd").read_bytes()
    (tmp_path / "a.pcd").write_bytes(raw[:-17])
    _expect(tmp_path / "a.pcd", "truncated")


def test_truncated_ascii(tmp_path):
    write_pcd(tmp_path / "a.pcd", _points(50), encoding="ascii")
    raw = (tmp_path / "a.pcd").read_bytes()
    (tmp_path / "a.pcd").write_bytes(raw[: len(raw) - 40])
    _expect(tmp_path / "a.pcd", "numbers", "truncated")


def test_garbage_and_bad_headers(tmp_path):
    p = tmp_path / "g.pcd"
    p.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(range(256)) * 4)
    _expect(p, "not a PCD")
    p.write_bytes(b"hello world\nthis is not a point cloud\n")
    _expect(p, "not a PCD")
    p.write_bytes(b"VERSION 0.7\nFIELDS x y z\n")  # header never ends
    _expect(p, "DATA")
    p.write_bytes(_header("x y z intensity", "4 4 4", "F F F F", 1, "ascii") + b"1 2 3 4\n")
    _expect(p, "FIELDS", "SIZE")
    p.write_bytes(_header("a b c", "4 4 4", "F F F", 1, "ascii") + b"1 2 3\n")
    _expect(p, "no 'x' field")
    p.write_bytes(_header("x y z", "4 4 3", "F F F", 1, "ascii") + b"1 2 3\n")
    _expect(p, "unsupported TYPE")
    p.write_bytes(_header("x y z", "4 4 4", "F F F", 1, "lzma") + b"1 2 3\n")
    _expect(p, "lzma")
    p.write_bytes(_header("x y z", "4 4 4", "F F F", 2, "ascii").replace(b"POINTS 2", b"POINTS 3") + b"1 2 3\n")
    _expect(p, "WIDTH")
    p.write_bytes(_header("x y z", "4 4 4", "F F F", 1, "ascii") + b"1 two 3\n")
    _expect(p, "not a number")
    p.write_bytes(_header("x y z", "4 4 4", "F F F", 1, "ascii").replace(b"WIDTH 1", b"WIDTH one") + b"1 2 3\n")
    _expect(p, "non-integer")


def test_binary_compressed_rejected_clearly(tmp_path):
    p = tmp_path / "c.pcd"
    p.write_bytes(_header("x y z", "4 4 4", "F F F", 1, "binary_compressed") + struct.pack("<II", 4, 12) + b"abcd")
    _expect(p, "binary_compressed", "not supported")


def test_missing_file_and_folder(tmp_path):
    _expect(tmp_path / "nope.pcd", "not found")
    _expect(tmp_path, "folder")


def test_atomic_write_leaves_no_temp_and_keeps_old_file(tmp_path):
    p = tmp_path / "k.pcd"
    write_pcd(p, _points(5), encoding="binary")
    before = p.read_bytes()
    with pytest.raises(ValueError):
        write_pcd(p, np.zeros((3, 2)), encoding="binary")
    assert p.read_bytes() == before
    assert sorted(x.name for x in tmp_path.iterdir()) == ["k.pcd"]


# ------------------------------------------------------------------ hostile headers and bodies (issue #15)
def _cloud(tmp_path, n: int = 40) -> tuple:
    """A valid binary x y z intensity cloud: (path, header bytes, body bytes)."""
    p = tmp_path / "f.pcd"
    write_pcd(p, _points(n), encoding="binary", intensity_field="intensity")
    raw = p.read_bytes()
    cut = raw.index(b"DATA binary\n") + len(b"DATA binary\n")
    return p, raw[:cut], raw[cut:]


def test_huge_count_is_a_clear_error(tmp_path):
    p, header, body = _cloud(tmp_path)
    p.write_bytes(header.replace(b"COUNT 1 1 1 1", b"COUNT 1 1 1 99999999999999999") + body)
    _expect(p, "COUNT", "99999999999999999")
    p.write_bytes(header.replace(b"COUNT 1 1 1 1", b"COUNT 1 1 1 0") + body)
    _expect(p, "COUNT")


def test_random_body_under_a_valid_header_is_refused(tmp_path):
    p, header, body = _cloud(tmp_path, 500)
    p.write_bytes(header + np.random.default_rng(0).bytes(len(body)))
    _expect(p, "beyond +-10000 m")


def test_implausible_coordinates_are_refused(tmp_path):
    pts = _points(20)
    pts[3, 0] = 3e38
    write_pcd(tmp_path / "a.pcd", pts, encoding="binary")
    err = _expect(tmp_path / "a.pcd", "1 of 20 points", "beyond +-10000 m", "3e+38")
    assert "\n" not in str(err)
    pts[3, 0] = 9999.0  # within the bound: kept
    write_pcd(tmp_path / "a.pcd", pts, encoding="ascii")
    assert read_pcd(tmp_path / "a.pcd")[3, 0] == 9999.0
    # Beyond float32 in ASCII or in a float64 field: refused as implausible, not dropped as infinite.
    (tmp_path / "b.pcd").write_bytes(_header("x y z", "4 4 4", "F F F", 2, "ascii") + b"1 2 3\n1e39 0 0\n")
    _expect(tmp_path / "b.pcd", "1 of 2 points", "1e+39")
    rec = np.array([(1.0, 2.0, 3.0), (1e300, 0.0, 0.0)], dtype=[("x", "<f8"), ("y", "<f8"), ("z", "<f8")])
    (tmp_path / "c.pcd").write_bytes(_header("x y z", "8 8 8", "F F F", 2, "binary") + rec.tobytes())
    _expect(tmp_path / "c.pcd", "1 of 2 points", "1e+300")


@pytest.mark.parametrize("encoding", ["binary", "ascii"])
def test_body_must_match_the_header_exactly(tmp_path, encoding):
    p = tmp_path / "h.pcd"
    write_pcd(p, _points(40), encoding=encoding)
    raw = p.read_bytes()
    p.write_bytes(raw.replace(b"WIDTH 40", b"WIDTH 20").replace(b"POINTS 40", b"POINTS 20"))  # trailing data
    _expect(p, "more than" if encoding == "binary" else "expected POINTS 20")
    p.write_bytes(raw + b"\0" * 16)  # one point's worth of bytes appended
    if encoding == "binary":
        _expect(p, "16 bytes more than POINTS 40")


def test_header_integers_must_be_plain_ascii(tmp_path):
    p, header, body = _cloud(tmp_path)
    p.write_bytes(header.replace(b"WIDTH 40", "WIDTH \u0664\u0660".encode()) + body)  # Arabic-Indic "40"
    _expect(p, "not ASCII")
    p.write_bytes(header.replace(b"WIDTH 40", b"WIDTH 4_0") + body)
    _expect(p, "non-integer")
    p.write_bytes(header.replace(b"WIDTH 40", b"WIDTH -40").replace(b"HEIGHT 1", b"HEIGHT -1") + body)
    _expect(p, "negative")
    p.write_bytes(header.replace(b"WIDTH 40\n", b"").replace(b"POINTS 40\n", b"") + body)
    _expect(p, "neither POINTS nor WIDTH")
