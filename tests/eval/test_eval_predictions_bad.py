"""Hostile and careless predictions files: each is refused by `bm2cp score` with exit 2 and one line naming the
file, the array and the problem, in bounded time (issue 15: wrapping counts, duplicate ids, a zip bomb)."""

from __future__ import annotations

import bz2
import io
import struct
import time
import zipfile
import zlib

import numpy as np
import pytest

from bm2cp.cli import main
from bm2cp.eval.predictions import FramePredictions, save_predictions


def _frames(n: int = 5) -> list[FramePredictions]:
    rng = np.random.default_rng(0)
    frames = []
    for i in range(n):
        gt = np.column_stack([rng.uniform(-20, 20, (3, 2)), -np.ones(3), np.tile([4.0, 2.0, 1.5], (3, 1)),
                              rng.uniform(-3, 3, 3)])
        frames.append(FramePredictions(frame_id=f"test/scene/{i:06d}", pred_boxes=gt + 0.1,
                                       pred_scores=rng.uniform(0, 1, 3), gt_boxes=gt, num_elements=100.0))
    return frames


def _arrays(tmp_path) -> dict[str, np.ndarray]:
    save_predictions(tmp_path / "good.npz", _frames(), metadata={"model": "m"})
    with np.load(tmp_path / "good.npz") as npz:
        return {k: npz[k] for k in npz.files}


def _npy(array: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array, allow_pickle=False)
    return buffer.getvalue()


def _npy_header(descr: str, shape: tuple[int, ...]) -> bytes:
    """A version 1.0 ``.npy`` header (NEP 1) declaring any shape, padded to 64 bytes as numpy does."""
    text = repr({"descr": descr, "fortran_order": False, "shape": shape}).encode()
    text += b" " * (-(len(text) + 11) % 64) + b"\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(text)) + text


def _zip(path, members: dict[str, bytes | tuple[bytes, int, int]], *, method: int = zipfile.ZIP_DEFLATED) -> None:
    """Write a zip by hand (APPNOTE 4.3). A member is its uncompressed bytes, or (raw deflate stream, declared
    uncompressed size, CRC-32) to declare what the stream does not hold."""
    out, directory = bytearray(), bytearray()
    for name, member in members.items():
        if isinstance(member, tuple):
            stream, size, crc = member
        else:
            size, crc = len(member), zlib.crc32(member)
            if method == zipfile.ZIP_DEFLATED:
                packer = zlib.compressobj(6, zlib.DEFLATED, -15)
                stream = packer.compress(member) + packer.flush()
            elif method == zipfile.ZIP_BZIP2:
                stream = bz2.compress(member)
            else:
                stream = member
        raw = name.encode()
        fields = struct.pack("<5H3L2H", 20, 0, method, 0, 0, crc, len(stream), size, len(raw), 0)
        directory += b"PK\x01\x02" + struct.pack("<H", 20) + fields + struct.pack("<3H2L", 0, 0, 0, 0, len(out)) + raw
        out += b"PK\x03\x04" + fields + raw + stream
    eocd = struct.pack("<4s4H2LH", b"PK\x05\x06", 0, 0, len(members), len(members), len(directory), len(out), 0)
    path.write_bytes(bytes(out + directory + eocd))


def _members(arrays: dict[str, np.ndarray]) -> dict[str, bytes]:
    return {f"{k}.npy": _npy(v) for k, v in arrays.items()}


def _refused(capsys, path, *needles: str) -> str:
    """``bm2cp score path`` exits 2 with one line naming the file and every needle, and no traceback."""
    assert main(["score", str(path), "--out", str(path.with_suffix(".json"))]) == 2
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in captured.err + captured.out, captured.err
    assert err.startswith("bm2cp score: error: ") and path.name in err, err
    for needle in needles:
        assert needle in err, (needle, err)
    assert not path.with_suffix(".json").exists()
    return err


@pytest.mark.parametrize("counts", [
    np.array([2**62] * 4 + [15], dtype=np.int64),  # sums to 15 modulo 2**64: once gave AP 80.67 for 74.69
    np.array([2**64 - 1, 16, 0, 0, 0], dtype=np.uint64),  # the same wrap in uint64
    np.array([-1, 16, 0, 0, 0], dtype=np.int64),
    np.array([4, 4, 4, 4, 4], dtype=np.int64),
], ids=["int64-wrap", "uint64-wrap", "negative", "too-many"])
def test_counts_must_sum_exactly_without_overflow(tmp_path, capsys, counts):
    arrays = _arrays(tmp_path)
    np.savez(tmp_path / "counts.npz", **{**arrays, "pred_counts": counts})
    _refused(capsys, tmp_path / "counts.npz", "pred_counts")


def test_duplicate_frame_ids(tmp_path, capsys):
    arrays = _arrays(tmp_path)
    ids = arrays["frame_ids"].copy()
    ids[3] = ids[1]
    np.savez(tmp_path / "dup.npz", **{**arrays, "frame_ids": ids})
    _refused(capsys, tmp_path / "dup.npz", "frame_ids", "test/scene/000001", "more than once")


def test_zip_bomb_is_refused_from_the_directory(tmp_path, capsys):
    # pred_boxes declares 4 GiB of zeros in 4 MB of deflate (16 MiB blocks, each ending in a full flush so
    # that the same bytes can be repeated). The CRC is left 0: a reader that decompresses spends the 4 GiB
    # before it can notice, one that reads the directory never gets there.
    rows = (2**32 - 200) // 56
    header = _npy_header("<f8", (rows, 7))
    packer = zlib.compressobj(9, zlib.DEFLATED, -15)
    head = packer.compress(header) + packer.flush(zlib.Z_FULL_FLUSH)
    block = packer.compress(bytes(1 << 24)) + packer.flush(zlib.Z_FULL_FLUSH)
    size = rows * 56
    stream = head + block * (size >> 24) + packer.compress(bytes(size % (1 << 24))) + packer.flush()
    members = _members(_arrays(tmp_path))
    members["pred_boxes.npy"] = (stream, len(header) + size, 0)
    _zip(tmp_path / "bomb.npz", members)
    start = time.perf_counter()
    _refused(capsys, tmp_path / "bomb.npz", "pred_boxes", "zip bomb")
    assert time.perf_counter() - start < 1.0


def test_header_that_disagrees_with_the_zip_entry(tmp_path, capsys):
    arrays = _arrays(tmp_path)
    members = _members(arrays)
    members["pred_scores.npy"] = _npy_header("<f8", (int("9" * 4000),)) + arrays["pred_scores"].tobytes()
    _zip(tmp_path / "hdr.npz", members)
    _refused(capsys, tmp_path / "hdr.npz", "pred_scores")
    members["pred_scores.npy"] = _npy(arrays["pred_scores"]).replace(b"(15,)", b"(99,)")
    _zip(tmp_path / "hdr2.npz", members)
    _refused(capsys, tmp_path / "hdr2.npz", "pred_scores", "data bytes")


def test_shapes_must_agree_between_arrays(tmp_path, capsys):
    arrays = _arrays(tmp_path)
    np.savez(tmp_path / "shape.npz", **{**arrays, "pred_scores": arrays["pred_scores"][:-1]})
    _refused(capsys, tmp_path / "shape.npz", "pred_scores", "pred_boxes")
    np.savez(tmp_path / "frames.npz", **{**arrays, "num_bytes": np.zeros(4)})
    _refused(capsys, tmp_path / "frames.npz", "num_bytes", "F = 4")


def test_other_compression_methods_and_crowded_zips(tmp_path, capsys):
    members = _members(_arrays(tmp_path))
    # bzip2 (method 12) inflates without an output bound in Python's zipfile; numpy never writes it.
    _zip(tmp_path / "bz2.npz", members, method=zipfile.ZIP_BZIP2)
    _refused(capsys, tmp_path / "bz2.npz", "compression method 12")
    _zip(tmp_path / "crowded.npz", {**members, **{f"pad{i}.npy": b"" for i in range(100)}})
    _refused(capsys, tmp_path / "crowded.npz", f"{len(members) + 100} entries")


@pytest.mark.parametrize("text, needle", [
    ('{"a": NaN}', "NaN"),  # once written to a --out .json: ValueError "Out of range float values"
    ('{"a": 1e400}', "overflows"),
    ('{"a": ' + "9" * 5000 + "}", "not valid JSON"),
    ("[" * 100_000 + "]" * 100_000, "not valid JSON"),
    ('{"a": ' + "[" * 500 + "]" * 500 + "}", "nests deeper"),  # loads, but writing it raised RecursionError
    ('{"a": "\\ud800"}', "not valid Unicode"),
    ("[1]", "JSON object"),
], ids=["nan", "inf", "huge-int", "recursion", "deep", "surrogate", "list"])
def test_metadata_must_be_standard_json(tmp_path, capsys, text, needle):
    arrays = _arrays(tmp_path)
    np.savez(tmp_path / "meta.npz", **{**arrays, "metadata": np.array(text)})
    _refused(capsys, tmp_path / "meta.npz", "metadata", needle)


def test_invalid_code_points_in_strings(tmp_path, capsys):
    # numpy raised SystemError turning a code point above U+10FFFF into str.
    arrays = _arrays(tmp_path)
    members = _members(arrays)
    raw = members["frame_ids.npy"]
    members["frame_ids.npy"] = raw[:-4] + b"\x00\x00\x11\x00"
    _zip(tmp_path / "ucs.npz", members)
    _refused(capsys, tmp_path / "ucs.npz", "frame_ids", "Unicode")


@pytest.mark.parametrize("column, value, needle", [
    (0, 3e38, "centre"), (4, 1e300, "size"), (6, 1e30, "yaw"), (3, -1.0, "negative"), (1, np.inf, "infinite"),
])
def test_implausible_boxes(tmp_path, capsys, column, value, needle):
    arrays = _arrays(tmp_path)
    boxes = arrays["gt_boxes"].copy()
    boxes[2, column] = value
    np.savez(tmp_path / "box.npz", **{**arrays, "gt_boxes": boxes})
    _refused(capsys, tmp_path / "box.npz", "gt_boxes", needle)


def test_score_out_is_a_folder(tmp_path, capsys):
    # Once an IsADirectoryError traceback after the whole scoring.
    save_predictions(tmp_path / "ok.npz", _frames())
    (tmp_path / "result.yaml").mkdir()
    assert main(["score", str(tmp_path / "ok.npz"), "--out", str(tmp_path / "result.yaml")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "result.yaml" in err and "folder" in err, err


@pytest.mark.parametrize("frame_id, metadata", [("a\ud800", {}), ("a\x00", {}), ("a", {"x": float("nan")})])
def test_writer_refuses_what_the_reader_would(tmp_path, frame_id, metadata):
    # A file the loader refuses (lone surrogate, NaN metadata) or reads back changed (NUL) is never written.
    frame = _frames(1)[0]
    frame.frame_id = frame_id
    with pytest.raises(ValueError):
        save_predictions(tmp_path / "w.npz", [frame], metadata=metadata)
    assert not (tmp_path / "w.npz").exists()
