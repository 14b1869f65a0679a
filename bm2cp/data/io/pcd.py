"""PCD point clouds: a header parser and reader in numpy (no PCD library) and an atomic writer.

PCD (``read_pcd``): header parsed and validated here in numpy (no PCD library); ``DATA ascii`` and
``DATA binary`` are read; ``binary_compressed`` (LZF) is rejected with a clear error, because LZF
decompression is a sequential byte loop that cannot be vectorised in numpy (convert such files with
``pcl_convert_pcd_ascii_binary`` first). Intensity comes from the first of these fields:

- ``intensity`` or ``i``: the value itself, see :func:`normalise_intensity` for the [0, 1] rule;
- ``rgb`` / ``rgba``: Open3D (OPV2V) packs colours into a float whose bits are ``0x00RRGGBB``; OpenCDA writes
  the intensity into the red channel, so intensity = R / 255 (what OpenCOOD reads as ``colors[:, 0]``);
- none of them: intensity 0.

Points with a NaN or infinite coordinate or intensity are dropped. The body must match the header exactly
(a binary body of ``POINTS x`` point size bytes, an ASCII body of ``POINTS x`` columns numbers), and every
finite coordinate must lie within :data:`MAX_POINT_COORD_M`.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from bm2cp.data.io.files import atomic_write_bytes, read_bytes
from bm2cp.errors import DataFormatError

_PCD_KEYS = ("VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA")
_PCD_TYPES = {("F", 4): "f4", ("F", 8): "f8", ("I", 1): "i1", ("I", 2): "i2", ("I", 4): "i4", ("I", 8): "i8",
              ("U", 1): "u1", ("U", 2): "u2", ("U", 4): "u4", ("U", 8): "u8"}
_MAX_HEADER_BYTES = 1 << 16
#: Largest COUNT of one field: the longest descriptors PCL stores in a field are far shorter (VFH 308, ESF 640).
_MAX_COUNT = 4096
#: Most points a PCD header may declare: 2**24, over a hundred times a 128-channel sweep (~130k points);
#: checked before the body is parsed, with the file's size bounded before it is read (files.MAX_BYTES).
MAX_POINTS = 1 << 24
_HEADER_INT = re.compile(r"-?[0-9]{1,19}")  # ASCII digits only; int() would also take '1_0' or other scripts
#: Largest plausible |coordinate| of a point (metres, in the sensor frame). Automotive LiDARs reach a few
#: hundred metres (Velodyne / Hesai datasheets: <= 250 m; CARLA's OPV2V LiDAR 120 m); 1e4 m leaves ample room
#: and still catches garbage bytes read as floats (e.g. 3e38).
MAX_POINT_COORD_M = 1e4
# The part of the vehicle a LiDAR at the roof sees of itself never carries information.
EGO_CAR_BOX = (-1.95, 2.95, -1.1, 1.1)


def normalise_intensity(values: np.ndarray) -> np.ndarray:
    """Map raw LiDAR intensities to [0, 1].

    Rule (one for all datasets): values already within [0, 1] are kept (OPV2V, our writer); if the largest
    finite value exceeds 1 the data is taken as 8-bit reflectivity (DAIR-V2X, Velodyne/Hesai drivers) and
    divided by 256, as the DAIR-V2X baselines do; if it exceeds 256 as 16-bit and divided by 65536. The result
    is clipped to [0, 1] so a few out-of-range returns cannot leave the interval.
    """
    v = np.asarray(values, dtype=np.float32)
    finite = v[np.isfinite(v)]
    peak = float(finite.max()) if finite.size else 0.0
    if peak > 256.0:
        v = v / np.float32(65536.0)
    elif peak > 1.0:
        v = v / np.float32(256.0)
    return np.clip(v, 0.0, 1.0)


def _parse_pcd_header(path: Path, raw: bytes) -> tuple[dict[str, list[str]], int]:
    """Header keywords -> value tokens, and the byte offset where the data starts."""
    header: dict[str, list[str]] = {}
    pos = 0
    while True:
        end = raw.find(b"\n", pos)
        if end < 0 or end > _MAX_HEADER_BYTES:
            raise DataFormatError(path, "not a PCD file: no DATA line in the header")
        try:
            line = raw[pos:end].decode("ascii").strip()
        except UnicodeDecodeError:
            raise DataFormatError(path, "not a PCD file: the header is not ASCII text") from None
        pos = end + 1
        if not line or line.startswith("#"):
            continue
        key, *values = line.split()
        if key not in _PCD_KEYS:
            raise DataFormatError(path, f"not a PCD file: unknown header line {line[:60]!r}")
        if key in header:
            raise DataFormatError(path, f"PCD header repeats {key}")
        header[key] = values
        if key == "DATA":
            return header, pos


def _pcd_layout(path: Path, header: dict[str, list[str]]) -> tuple[np.dtype, int, str]:
    """Validated (structured dtype of one point, number of points, data encoding) of a PCD header."""
    for key in ("FIELDS", "SIZE", "TYPE", "DATA"):
        if key not in header:
            raise DataFormatError(path, f"PCD header has no {key} line")
    fields, sizes, types = header["FIELDS"], header["SIZE"], header["TYPE"]
    counts = header.get("COUNT", ["1"] * len(fields))
    if not fields or not (len(fields) == len(sizes) == len(types) == len(counts)):
        raise DataFormatError(path, f"PCD header has {len(fields)} FIELDS but {len(sizes)} SIZE, "
                                    f"{len(types)} TYPE and {len(counts)} COUNT entries")
    try:
        sizes_i = [_header_int(s) for s in sizes]
        counts_i = [_header_int(c) for c in counts]
        width = _header_int(header["WIDTH"][0]) if "WIDTH" in header else None
        height = _header_int(header.get("HEIGHT", ["1"])[0])
        points = _header_int(header["POINTS"][0]) if "POINTS" in header else (width or 0) * height
    except (ValueError, IndexError):
        raise DataFormatError(path, "PCD header has a non-integer SIZE, COUNT, WIDTH, HEIGHT or POINTS") from None
    if "POINTS" not in header and width is None:
        raise DataFormatError(path, "PCD header has neither POINTS nor WIDTH")
    if points < 0 or height < 0 or (width is not None and width < 0):
        raise DataFormatError(path, "PCD header has a negative POINTS, WIDTH or HEIGHT")
    if points > MAX_POINTS:
        raise DataFormatError(path, f"PCD header declares {points} POINTS, more than the {MAX_POINTS} a sweep "
                                    "may hold")
    bad = next((c for c in counts_i if not 1 <= c <= _MAX_COUNT), None)
    if bad is not None:
        raise DataFormatError(path, f"PCD header COUNT must be between 1 and {_MAX_COUNT}, got {bad}")
    if width is not None and width * height != points:
        raise DataFormatError(path, f"PCD header WIDTH x HEIGHT = {width} x {height} != POINTS {points}")
    for name in ("x", "y", "z"):
        if name not in fields:
            raise DataFormatError(path, f"PCD has no '{name}' field (fields: {' '.join(fields)[:80]})")
    descr = []
    seen: set[str] = set()
    for k, (name, size, kind, count) in enumerate(zip(fields, sizes_i, types, counts_i)):
        code = _PCD_TYPES.get((kind.upper(), size))
        if code is None:
            raise DataFormatError(path, f"PCD field {name[:40]!r} has unsupported TYPE {kind[:8]} SIZE {size}")
        unique = name if name not in seen and name != "_" else f"_pad{k}"
        seen.add(unique)
        descr.append((unique, "<" + code, (count,)) if count > 1 else (unique, "<" + code))
    encoding = header["DATA"][0].lower() if header["DATA"] else ""
    if encoding not in ("ascii", "binary", "binary_compressed"):
        raise DataFormatError(path, f"PCD DATA {encoding[:40]!r} is not ascii, binary or binary_compressed")
    try:
        dtype = np.dtype(descr)
    except (TypeError, ValueError):
        raise DataFormatError(path, "PCD header describes a point layout numpy cannot hold") from None
    return dtype, points, encoding


def _header_int(token: str) -> int:
    if not _HEADER_INT.fullmatch(token):
        raise ValueError(token)
    return int(token)


def _ascii_records(path: Path, body: bytes, dtype: np.dtype, points: int) -> np.ndarray:
    ncols = sum(int(np.prod(dtype[n].shape)) if dtype[n].shape else 1 for n in dtype.names)
    try:
        text = body.decode("ascii")
    except UnicodeDecodeError:
        raise DataFormatError(path, "ASCII PCD data holds non-ASCII bytes") from None
    try:
        # numpy's C parser is the fast path; the slower token path below only runs to explain a failure.
        flat = np.fromstring(text, dtype=np.float64, sep=" ")
    except ValueError:
        flat = None
    if flat is None or flat.size != points * ncols:
        tokens = text.split()
        if len(tokens) != points * ncols:
            raise DataFormatError(path, f"ASCII PCD data has {len(tokens)} numbers, expected POINTS {points} x "
                                        f"{ncols} columns = {points * ncols} (truncated or wrong counts)")
        try:
            flat = np.array(tokens, dtype=np.float64)
        except ValueError:
            raise DataFormatError(path, "ASCII PCD data holds a token that is not a number") from None
    table = flat.reshape(points, ncols)
    out = np.zeros(points, dtype=dtype)
    col = 0
    for name in dtype.names:
        width = int(np.prod(dtype[name].shape)) if dtype[name].shape else 1
        base = dtype[name].base
        values = table[:, col:col + width].reshape((points,) + dtype[name].shape)
        if base.kind == "f":
            with np.errstate(over="ignore"):  # beyond float32 -> inf: a non-finite value, dropped with its point
                out[name] = values
        else:
            # Integers stay exact through float64 up to 2**53; non-finite ones are garbage.
            if not np.isfinite(values).all():
                raise DataFormatError(path, f"ASCII PCD integer field {name!r} holds a non-finite value")
            out[name] = values.astype(base)
        col += width
    return out


def _wide_xyz(dtype: np.dtype) -> np.dtype:
    """``dtype`` with float ``x``, ``y``, ``z`` widened to float64: an ASCII coordinate beyond float32 stays finite
    and is refused as implausible instead of being dropped as infinite."""
    return np.dtype([(n, np.dtype(("<f8", dtype[n].shape)) if n in ("x", "y", "z") and dtype[n].base.kind == "f"
                      else dtype[n]) for n in dtype.names])


def _decode_intensity(records: np.ndarray) -> np.ndarray:
    names = records.dtype.names
    for name in ("intensity", "i"):
        if name in names:
            return normalise_intensity(records[name].astype(np.float64))
    for name in ("rgb", "rgba"):
        if name in names:
            raw = np.ascontiguousarray(records[name])
            packed = raw.view(np.uint32) if raw.dtype.itemsize == 4 else raw.astype(np.uint32)
            return ((packed >> 16) & 0xFF).astype(np.float32) / np.float32(255.0)
    return np.zeros(len(records), dtype=np.float32)


def read_pcd(path: str | Path) -> np.ndarray:
    """Read a PCD file -> (N, 4) float32 ``x, y, z, intensity`` in the file's frame, intensity in [0, 1].

    Non-finite points are dropped. Raises DataFormatError on a missing, garbage, truncated or inconsistent file.
    """
    path = Path(path)
    raw = read_bytes(path, "pcd")
    header, offset = _parse_pcd_header(path, raw)
    dtype, points, encoding = _pcd_layout(path, header)
    body = raw[offset:]
    if encoding == "binary_compressed":
        raise DataFormatError(path, "PCD DATA binary_compressed (LZF) is not supported; convert it to binary "
                                    "or ascii first (e.g. pcl_convert_pcd_ascii_binary IN OUT 1)")
    if encoding == "binary":
        need = points * dtype.itemsize
        if len(body) < need:
            raise DataFormatError(path, f"binary PCD data is truncated: {len(body)} bytes for POINTS {points} "
                                        f"x {dtype.itemsize} bytes = {need}")
        if len(body) > need:
            raise DataFormatError(path, f"binary PCD data has {len(body) - need} bytes more than POINTS {points} "
                                        f"x {dtype.itemsize} bytes = {need} (POINTS / WIDTH too small?)")
        records = np.frombuffer(body, dtype=dtype, count=points)
    else:
        records = _ascii_records(path, body, _wide_xyz(dtype), points)
    cols = []  # x, y, z in float64 (or the file's integers): nothing overflows here
    with np.errstate(invalid="ignore"):  # signalling NaNs in a float32 body raise the flag when widened
        for name in ("x", "y", "z"):
            col = records[name]
            cols.append((col if col.ndim == 1 else col[:, 0]).astype(np.float64))
        intensity = _decode_intensity(records)
    keep = np.isfinite(intensity)
    for col in cols:
        keep &= np.isfinite(col)
    whole = bool(keep.all())  # the usual case: no masking, no copies
    far = np.zeros(points, dtype=bool)
    for col in cols:
        reach = np.abs(col if whole else np.where(keep, col, 0.0))
        if reach.max(initial=0.0) > MAX_POINT_COORD_M:
            far |= reach > MAX_POINT_COORD_M
    if far.any():
        worst = max(float(np.abs(np.where(far, c, 0.0)).max()) for c in cols)
        raise DataFormatError(path, f"{int(far.sum())} of {int(keep.sum())} points lie beyond "
                                    f"+-{MAX_POINT_COORD_M:g} m (largest |coordinate| {worst:.3g}): corrupt data, "
                                    "or not metres")
    out = np.empty((points if whole else int(keep.sum()), 4), dtype=np.float32)
    for k, col in enumerate(cols + [intensity]):
        out[:, k] = col if whole else col[keep]
    return out


def write_pcd(path: str | Path, points: np.ndarray, *, encoding: str = "ascii",
              intensity_field: str = "intensity", intensity_scale: float = 1.0) -> None:
    """Write (N, >=4) points ``x, y, z, intensity`` (intensity in [0, 1]) as a PCD file, atomically.

    ``encoding``: ``ascii`` (what Open3D writes for OPV2V) or ``binary``. ``intensity_field``: ``intensity``
    (float32 ``intensity * intensity_scale``; DAIR-V2X stores 8-bit reflectivity, i.e. scale 256) or ``rgb``
    (Open3D's packed float colour with the intensity in every channel, R = round(255 i)).
    """
    path = Path(path)
    pts = np.asarray(points)
    if pts.ndim != 2 or pts.shape[1] < 4:
        raise ValueError(f"write_pcd needs (N, 4) points x, y, z, intensity, got shape {pts.shape}")
    if encoding not in ("ascii", "binary"):
        raise ValueError(f"PCD encoding must be 'ascii' or 'binary', got {encoding!r}")
    if intensity_field not in ("intensity", "rgb"):
        raise ValueError(f"intensity_field must be 'intensity' or 'rgb', got {intensity_field!r}")
    n = len(pts)
    rec = np.empty(n, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), (intensity_field, "<f4")])
    rec["x"], rec["y"], rec["z"] = pts[:, 0], pts[:, 1], pts[:, 2]
    inten = np.clip(np.nan_to_num(pts[:, 3].astype(np.float64), nan=0.0), 0.0, 1.0)
    if intensity_field == "rgb":
        c = np.round(inten * 255.0).astype(np.uint32)
        rec["rgb"] = ((c << 16) | (c << 8) | c).view(np.float32)
    else:
        rec["intensity"] = inten * float(intensity_scale)
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
              f"FIELDS x y z {intensity_field}\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
              f"WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {encoding}\n")
    if encoding == "binary":
        body = rec.tobytes()
    else:
        # One formatting call over all values (C loop); 9 significant digits round-trip any float32.
        flat = rec.view(np.float32).reshape(n, 4).astype(np.float64).ravel().tolist()
        body = (("%.9g %.9g %.9g %.9g\n" * n) % tuple(flat)).encode("ascii")
    atomic_write_bytes(path, header.encode("ascii") + body)

