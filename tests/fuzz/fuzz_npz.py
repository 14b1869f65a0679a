"""Fuzz target of the predictions file reader (bm2cp.eval.predictions, an NPZ) followed by scoring, as
`bm2cp score` does: arrays replaced by ones of other dtypes, shapes or values, members dropped or repeated,
``.npy`` headers and the metadata JSON edited, zip directory fields patched, bytes flipped."""

from __future__ import annotations

import io
import math
import random
import struct
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from bm2cp.eval.evaluator import evaluate_frames
from bm2cp.eval.predictions import FramePredictions, PredictionSet, load_predictions, save_predictions
from fuzz_core import NASTY_NUMBERS, Target, mutate_bytes, mutate_text

_FLOATS = (math.nan, math.inf, -math.inf, 1e300, -1e300, 3e38, 1e5 + 1, -0.0, 5e-324, -1.0)
_INTS = (-1, 2**62, 2**63 - 1, -2**63, 10**6)
_DTYPES = ("i1", "u1", "i4", "u8", "f2", "f4", ">f8", ">i8", "?", "c8", "U5", "S5", "M8[s]", "V8")
_HEADER_WORDS = ("'<f8'", "'|O'", "'<U5'", "'|V8'", "[('a', '<f8')]", "True", "False", "None", "()", "(1,)",
                 "(-1,)", "'shape'", "'descr'", "{", "}", "(", ")", ",", "1 +", "\\x00")
_JSON_WORDS = ("NaN", "Infinity", "1e400", "null", "[]", "{}", '"\\ud800"', "[" * 50, "]", "{", '"', ":", ",")


def frames(rng: np.random.Generator, n: int) -> list[FramePredictions]:
    """``n`` frames of a few boxes near the ego, some without detections or communication figures."""
    out = []
    for i in range(n):
        m, k = int(rng.integers(0, 4)), int(rng.integers(0, 4))
        gt = np.column_stack([rng.uniform(-40, 40, (m, 2)), rng.uniform(-2, 0, m), rng.uniform(1, 5, (m, 3)),
                              rng.uniform(-3.1, 3.1, m)])
        pred = np.column_stack([rng.uniform(-40, 40, (k, 2)), rng.uniform(-2, 0, k), rng.uniform(1, 5, (k, 3)),
                                rng.uniform(-3.1, 3.1, k)])
        out.append(FramePredictions(frame_id=f"test/2021_08_18_19_48_05/{i:06d}", pred_boxes=pred,
                                    pred_scores=rng.uniform(0, 1, k), gt_boxes=gt,
                                    num_elements=None if i % 3 == 0 else float(1000 * i),
                                    num_bytes=None if i % 3 == 0 else float(4000 * i),
                                    num_nonzero=float(100 * i) if i % 2 else None))
    return out


def _seeds(work: Path) -> list[bytes]:
    rng = np.random.default_rng(0)
    seeds = []
    for n in (6, 1, 0):
        save_predictions(work / "seed.npz", frames(rng, n), metadata={"model": "bm2cp", "split": "test", "n": n})
        seeds.append((work / "seed.npz").read_bytes())
    members = _unzip(seeds[0])  # a file written before num_nonzero existed
    seeds.append(_zip([(name, data) for name, data in members if name != "num_nonzero.npy"], zipfile.ZIP_DEFLATED))
    return seeds


def _unzip(data: bytes) -> list[tuple[str, bytes]]:
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        return [(info.filename, zf.read(info)) for info in zf.infolist()]


def _zip(members: list[tuple[str, bytes]], method: int) -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=method) as zf:
        for name, data in members:
            zf.writestr(zipfile.ZipInfo(name), data, compress_type=method)
    return buffer.getvalue()


def _npy(array: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array, allow_pickle=array.dtype.hasobject)
    return buffer.getvalue()


def _nasty_array(a: np.ndarray, rng: random.Random) -> np.ndarray:
    op = rng.randrange(6)
    if op <= 1 and a.size:  # values
        a = a.copy()
        flat = a.reshape(-1)
        i = rng.randrange(flat.size)
        if a.dtype.kind == "f":
            flat[i] = rng.choice(_FLOATS)
        elif a.dtype.kind in "iu":
            if rng.random() < 0.5 and flat.size >= 2:  # counts that wrap around and still sum to the rows
                step = np.array(2**62 if flat.size >= 4 else 2**63, dtype=np.uint64).astype(a.dtype)
                for j in range(4 if flat.size >= 4 else 2):
                    flat[j] = flat[j] + step
            else:
                flat[i] = np.array(rng.choice(_INTS)).astype(a.dtype)
        elif a.dtype.kind == "U":
            flat[i] = rng.choice([flat[0], "", "x" * 300, "\U0010ffff", "\ud800", "a\x00b", flat[-1]])
        return a
    if op == 2:  # dtype
        try:
            return a.astype(rng.choice(_DTYPES))
        except (TypeError, ValueError, OverflowError):
            return a
    if op == 3:  # shape
        shapes = [lambda x: x[:-1], lambda x: np.concatenate([x, x[:1]]), lambda x: x.reshape(-1),
                  lambda x: x[..., None], lambda x: x.T, lambda x: x[0] if x.size else x.reshape(-1),
                  lambda x: np.zeros((0,) + x.shape[1:], x.dtype), lambda x: np.zeros((len(x), 6))]
        try:
            return rng.choice(shapes)(a) if a.ndim else np.array([a, a])
        except (IndexError, ValueError):
            return a
    if op == 4:
        return np.array([a.reshape(-1).tolist()], dtype=object).reshape(-1)[:1]  # pickled objects
    return np.array(rng.choice(["test", 1, 1.5, True]))  # a scalar of any kind


def _edit_header(data: bytes, rng: random.Random) -> bytes:
    length = struct.unpack("<H", data[8:10])[0]
    header = mutate_text(data[10:10 + length].decode("latin-1"), rng, words=_HEADER_WORDS,
                         numbers=NASTY_NUMBERS + ("10**4000",)).encode("latin-1", "replace")
    new_length = len(header) if rng.random() < 0.8 else length
    return data[:8] + struct.pack("<H", min(new_length, 0xFFFF)) + header + data[10 + length:]


# (offset, width) of the fields worth patching: flags, method, CRC, sizes (APPNOTE 4.3.7, 4.3.12, 4.3.16).
_ZIP_FIELDS = {b"PK\x01\x02": ((8, 2), (10, 2), (16, 4), (20, 4), (24, 4)),
               b"PK\x03\x04": ((6, 2), (8, 2), (18, 4), (22, 4)),
               b"PK\x05\x06": ((8, 2), (10, 2), (12, 4), (16, 4))}


def _patch_directory(data: bytes, rng: random.Random) -> bytes:
    """Patch a size, method or flag of a central directory or local header entry, or the end record."""
    spots = [(at, off, width) for sig, fields in _ZIP_FIELDS.items() for at in _find_all(data, sig)
             for off, width in fields]
    if not spots:
        return data
    at, off, width = rng.choice(spots)
    value = rng.choice([0, 1, 12, 14, 99, 0xFFFF, 0xFFFFFFFF, 2**31, rng.getrandbits(32)]) % (1 << (8 * width))
    out = bytearray(data)
    out[at + off:at + off + width] = value.to_bytes(width, "little")
    return bytes(out)


def _find_all(data: bytes, needle: bytes) -> list[int]:
    found, at = [], data.find(needle)
    while at >= 0:
        found.append(at)
        at = data.find(needle, at + 1)
    return found


def _mutate_npz(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    members = _unzip(seed)
    for _ in range(rng.randint(1, 3)):
        i = rng.randrange(len(members))
        name, data = members[i]
        op = rng.randrange(10)
        if op <= 4:
            try:  # our own seed's arrays (an earlier edit may have broken this one)
                array = np.load(io.BytesIO(data), allow_pickle=True)
            except Exception:  # noqa: BLE001
                continue
            members[i] = (name, _npy(_nasty_array(array, rng)))
        elif op == 5:
            members[i] = (name, _edit_header(data, rng))
        elif op == 6:
            del members[i]
            if not members:
                members.append(("frame_ids.npy", _npy(np.zeros(0, "<U1"))))
        elif op == 7:
            members.insert(rng.randrange(len(members) + 1), rng.choice([(name, data), ("extra.npy", data)]))
        elif op == 8:
            meta = next((j for j, (n, _) in enumerate(members) if n == "metadata.npy"), None)
            try:
                text = str(np.load(io.BytesIO(members[meta][1]), allow_pickle=True)) if meta is not None else None
            except Exception:  # noqa: BLE001
                text = None
            if text is not None:
                members[meta] = ("metadata.npy", _npy(np.array(mutate_text(text, rng, words=_JSON_WORDS))))
        else:
            members[i] = (rng.choice(["pred_boxes.npy", "frame_ids", "a/../b.npy", "gt_counts.npy"]), data)
    out = _zip(members, rng.choice([zipfile.ZIP_DEFLATED, zipfile.ZIP_STORED]))
    if rng.random() < 0.3:
        out = _patch_directory(out, rng)
    if rng.random() < 0.15:
        out = mutate_bytes(out, rng, pool)
    return out


def check_prediction_set(value: Any) -> None:
    """AssertionError unless ``value`` is (PredictionSet, EvalResult) of consistent, finite frames."""
    predictions, result = value
    assert isinstance(predictions, PredictionSet) and isinstance(predictions.metadata, dict)
    ids = [f.frame_id for f in predictions.frames]
    assert len(set(ids)) == len(ids) and all(isinstance(i, str) for i in ids), "frame ids not unique strings"
    for f in predictions.frames:
        assert f.pred_boxes.shape == (len(f.pred_scores), 7) and f.gt_boxes.ndim == 2 and f.gt_boxes.shape[1] == 7
        for a in (f.pred_boxes, f.pred_scores, f.gt_boxes):
            assert a.dtype == np.float64 and np.isfinite(a).all(), f"frame {f.frame_id!r}: non-finite values"
        for c in (f.num_elements, f.num_bytes, f.num_nonzero):
            assert c is None or (math.isfinite(c) and c >= 0), f"frame {f.frame_id!r}: communication {c}"
    for t, ap in result.ap.items():
        assert math.isnan(ap) or 0.0 <= ap <= 1.0, f"AP@{t} = {ap}"


def predictions_target(work: Path) -> Target:
    path = work / "fuzz.npz"

    def parse(data: bytes) -> tuple[PredictionSet, Any]:
        path.write_bytes(data)
        predictions = load_predictions(path)
        return predictions, evaluate_frames(predictions.frames, iou_thresholds=(0.5,))

    return Target(name="predictions-npz", seeds=_seeds(work), mutate=_mutate_npz, parse=parse,
                  check=check_prediction_set, names_file=path.name)
