"""Robust readers and atomic writers of the files the datasets are made of: PCD, PNG/JPG, depth PNG, YAML, JSON.

Every reader raises :class:`~bm2cp.errors.DataFormatError` naming the file and the problem (missing, truncated,
garbage, wrong shape, non-finite); every writer writes to a temporary file in the target folder and renames
it, so a crash never leaves a half-written file under the final name and an existing file is never lost.

PCD (``read_pcd``): header parsed and validated here in numpy (no PCD library); ``DATA ascii`` and
``DATA binary`` are read; ``binary_compressed`` (LZF) is rejected with a clear error, because LZF
decompression is a sequential byte loop that cannot be vectorised in numpy (convert such files with
``pcl_convert_pcd_ascii_binary`` first). Intensity comes from the first of these fields:

- ``intensity`` or ``i``: the value itself, see :func:`normalise_intensity` for the [0, 1] rule;
- ``rgb`` / ``rgba``: Open3D (OPV2V) packs colours into a float whose bits are ``0x00RRGGBB``; OpenCDA writes
  the intensity into the red channel, so intensity = R / 255 (what OpenCOOD reads as ``colors[:, 0]``);
- none of them: intensity 0.

Points with a NaN or infinite coordinate or intensity are dropped.
"""

from __future__ import annotations

import io
import json
import os
import re
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from PIL import Image, UnidentifiedImageError

from bm2cp.errors import DataFormatError

_PCD_KEYS = ("VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA")
_PCD_TYPES = {("F", 4): "f4", ("F", 8): "f8", ("I", 1): "i1", ("I", 2): "i2", ("I", 4): "i4", ("I", 8): "i8",
              ("U", 1): "u1", ("U", 2): "u2", ("U", 4): "u4", ("U", 8): "u8"}
_MAX_HEADER_BYTES = 1 << 16
# The part of the vehicle a LiDAR at the roof sees of itself never carries information.
EGO_CAR_BOX = (-1.95, 2.95, -1.1, 1.1)


# --------------------------------------------------------------------------------------------- atomic writes
def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and an atomic rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def _read_bytes(path: Path) -> bytes:
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise DataFormatError(path, "file not found") from None
    except IsADirectoryError:
        raise DataFormatError(path, "is a folder, expected a file") from None
    except OSError as exc:
        raise DataFormatError(path, f"cannot read: {exc.strerror or exc}") from None


# ------------------------------------------------------------------------------------------------------ PCD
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
        sizes_i = [int(s) for s in sizes]
        counts_i = [int(c) for c in counts]
        width = int(header.get("WIDTH", ["-1"])[0])
        height = int(header.get("HEIGHT", ["1"])[0])
        points = int(header["POINTS"][0]) if "POINTS" in header else width * height
    except (ValueError, IndexError):
        raise DataFormatError(path, "PCD header has a non-integer SIZE, COUNT, WIDTH, HEIGHT or POINTS") from None
    if points < 0 or any(c < 1 for c in counts_i):
        raise DataFormatError(path, "PCD header has a negative POINTS or a COUNT below 1")
    if width >= 0 and width * height != points:
        raise DataFormatError(path, f"PCD header WIDTH x HEIGHT = {width} x {height} != POINTS {points}")
    for name in ("x", "y", "z"):
        if name not in fields:
            raise DataFormatError(path, f"PCD has no '{name}' field (fields: {' '.join(fields)})")
    descr = []
    seen: set[str] = set()
    for k, (name, size, kind, count) in enumerate(zip(fields, sizes_i, types, counts_i)):
        code = _PCD_TYPES.get((kind.upper(), size))
        if code is None:
            raise DataFormatError(path, f"PCD field {name!r} has unsupported TYPE {kind} SIZE {size}")
        unique = name if name not in seen and name != "_" else f"_pad{k}"
        seen.add(unique)
        descr.append((unique, "<" + code, (count,)) if count > 1 else (unique, "<" + code))
    encoding = header["DATA"][0].lower() if header["DATA"] else ""
    if encoding not in ("ascii", "binary", "binary_compressed"):
        raise DataFormatError(path, f"PCD DATA {encoding!r} is not ascii, binary or binary_compressed")
    return np.dtype(descr), points, encoding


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
            out[name] = values
        else:
            # Integers stay exact through float64 up to 2**53; non-finite ones are garbage.
            if not np.isfinite(values).all():
                raise DataFormatError(path, f"ASCII PCD integer field {name!r} holds a non-finite value")
            out[name] = values.astype(base)
        col += width
    return out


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
    raw = _read_bytes(path)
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
        records = np.frombuffer(body, dtype=dtype, count=points)
    else:
        records = _ascii_records(path, body, dtype, points)
    out = np.empty((points, 4), dtype=np.float32)
    for k, name in enumerate(("x", "y", "z")):
        col = records[name]
        out[:, k] = col if col.ndim == 1 else col[:, 0]
    out[:, 3] = _decode_intensity(records)
    with np.errstate(invalid="ignore"):
        keep = np.isfinite(out).all(axis=1)
    return out if keep.all() else out[keep]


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


# --------------------------------------------------------------------------------------------------- images
def _open_image(path: Path) -> Image.Image:
    data = _read_bytes(path)
    try:
        img = Image.open(io.BytesIO(data))
        img.load()  # decode now: a truncated or corrupt file fails here, not later in a worker
        return img
    except (UnidentifiedImageError, OSError, SyntaxError, ValueError, Image.DecompressionBombError) as exc:
        raise DataFormatError(path, f"corrupt or truncated image: {exc}") from None


def read_image(path: str | Path) -> np.ndarray:
    """Read a PNG/JPG -> (H, W, 3) uint8 RGB (greyscale and RGBA are converted)."""
    path = Path(path)
    img = _open_image(path)
    return np.asarray(img.convert("RGB"), dtype=np.uint8).copy()


def _encode_image(path: Path, img: Image.Image) -> bytes:
    fmt = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG"}.get(path.suffix.lower())
    if fmt is None:
        raise ValueError(f"{path}: image files must end in .png, .jpg or .jpeg")
    buf = io.BytesIO()
    img.save(buf, format=fmt, **({"quality": 95} if fmt == "JPEG" else {"compress_level": 1}))
    return buf.getvalue()


def write_image(path: str | Path, image: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 RGB image as PNG or JPG (by suffix), atomically."""
    path = Path(path)
    arr = np.asarray(image)
    if arr.ndim != 3 or arr.shape[2] != 3 or arr.dtype != np.uint8:
        raise ValueError(f"write_image needs (H, W, 3) uint8, got {arr.shape} {arr.dtype}")
    atomic_write_bytes(path, _encode_image(path, Image.fromarray(arr, mode="RGB")))


#: Depth PNG scale: uint16 value = metres * 256 (KITTI depth convention), so the range is [0, 255.996] m.
DEPTH_SCALE = 256.0


def read_depth_png(path: str | Path) -> np.ndarray:
    """Read a 16-bit depth PNG -> (H, W) float32 metres (value / 256; 0 = no surface)."""
    path = Path(path)
    img = _open_image(path)
    if img.mode not in ("I;16", "I;16B", "I;16L", "I"):
        raise DataFormatError(path, f"depth PNG must be 16-bit greyscale, got mode {img.mode}")
    arr = np.asarray(img).astype(np.float32)
    if arr.ndim != 2:
        raise DataFormatError(path, f"depth PNG must be one channel, got shape {arr.shape}")
    if arr.min(initial=0) < 0 or arr.max(initial=0) > 65535:
        raise DataFormatError(path, "depth PNG values outside uint16")
    return arr / np.float32(DEPTH_SCALE)


def write_depth_png(path: str | Path, depth: np.ndarray) -> None:
    """Write (H, W) metres as a uint16 PNG of depth * 256, atomically. Non-finite or <= 0 -> 0 (none); depth
    beyond 255.996 m saturates at 65535."""
    path = Path(path)
    d = np.asarray(depth, dtype=np.float64)
    if d.ndim != 2:
        raise ValueError(f"write_depth_png needs an (H, W) array, got shape {d.shape}")
    d = np.where(np.isfinite(d) & (d > 0), d, 0.0)
    q = np.clip(np.round(d * DEPTH_SCALE), 0, 65535).astype(np.uint16)
    atomic_write_bytes(path, _encode_image(path, Image.fromarray(q)))


# ------------------------------------------------------------------------------------------------ YAML/JSON
_YAML_BASE = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class _DatasetYamlLoader(_YAML_BASE):  # type: ignore[misc, valid-type]
    """Safe loader that also understands what OpenCDA's (unsafe) dumper leaves in OPV2V YAMLs.

    ``!!python/tuple`` becomes a list; numpy scalars (``!!python/object/apply:numpy...scalar`` with a dtype
    and raw bytes) are decoded from their bytes without importing or calling anything; every other
    ``!!python/...`` tag is an error. Floats written without a dot (``1e-05``) are read as floats, which
    YAML 1.1 resolvers otherwise read as strings.
    """


def _construct_python(loader: yaml.SafeLoader, suffix: str, node: yaml.Node) -> Any:
    if suffix == "tuple":
        return loader.construct_sequence(node, deep=True)
    if suffix.startswith("object/apply:numpy") and suffix.endswith(".dtype"):
        args = loader.construct_mapping(node, deep=True).get("args") if isinstance(node, yaml.MappingNode) \
            else loader.construct_sequence(node, deep=True)
        return np.dtype(str(args[0]))
    if suffix.startswith("object/apply:numpy") and suffix.endswith("multiarray.scalar"):
        args = loader.construct_sequence(node, deep=True) if isinstance(node, yaml.SequenceNode) \
            else loader.construct_mapping(node, deep=True).get("args")
        if not (isinstance(args, list) and len(args) == 2 and isinstance(args[0], np.dtype)
                and isinstance(args[1], (bytes, str))):
            raise yaml.constructor.ConstructorError(None, None, "malformed numpy scalar", node.start_mark)
        raw = args[1].encode("latin-1") if isinstance(args[1], str) else args[1]
        return np.frombuffer(raw, dtype=args[0], count=1)[0].item()
    raise yaml.constructor.ConstructorError(None, None, f"refusing unsafe tag !!python/{suffix}", node.start_mark)


_DatasetYamlLoader.add_multi_constructor("tag:yaml.org,2002:python/", _construct_python)
_DatasetYamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+\.[0-9_]*
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def read_yaml(path: str | Path) -> dict:
    """Read a YAML mapping safely (see :class:`_DatasetYamlLoader`); an empty or non-mapping file is an error."""
    path = Path(path)
    text = _read_bytes(path)
    try:
        data = yaml.load(text, Loader=_DatasetYamlLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise DataFormatError(path, f"bad YAML{where}: {getattr(exc, 'problem', None) or exc}") from None
    except (ValueError, TypeError) as exc:
        raise DataFormatError(path, f"bad YAML value: {exc}") from None
    if not isinstance(data, dict):
        raise DataFormatError(path, f"YAML must hold a mapping, got {type(data).__name__}")
    return data


def read_json(path: str | Path) -> Any:
    """Read a JSON file (any top-level type)."""
    path = Path(path)
    text = _read_bytes(path)
    try:
        return json.loads(text)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataFormatError(path, f"bad JSON: {exc}") from None


def to_plain(data: Any) -> Any:
    """numpy arrays / scalars / tuples / paths -> plain Python lists, numbers and strings, recursively."""
    if isinstance(data, dict):
        return {(k.item() if isinstance(k, np.generic) else k): to_plain(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [to_plain(v) for v in data]
    if isinstance(data, np.ndarray):
        return data.tolist()
    if isinstance(data, np.generic):
        return data.item()
    if isinstance(data, Path):
        return str(data)
    return data


def write_yaml(path: str | Path, data: dict) -> None:
    """Write a mapping as block YAML (numpy values converted), atomically."""
    text = yaml.dump(to_plain(data), Dumper=_YAML_DUMPER, sort_keys=False, default_flow_style=None, width=120)
    atomic_write_bytes(Path(path), text.encode("utf-8"))


def write_json(path: str | Path, data: Any, *, indent: int | None = 2) -> None:
    """Write JSON (numpy values converted; NaN/inf refused), atomically."""
    text = json.dumps(to_plain(data), indent=indent, allow_nan=False)
    atomic_write_bytes(Path(path), text.encode("utf-8"))


# ------------------------------------------------------------------------------------------ value checking
def finite_array(path: str | Path, value: Any, shape: tuple[int, ...], what: str) -> np.ndarray:
    """``value`` as a float64 array of ``shape`` (any nesting with the right number of elements, e.g. DAIR's
    3x1 translations or 9-number ``cam_K``), all finite; otherwise DataFormatError naming ``what``."""
    if value is None:
        raise DataFormatError(path, f"{what} is missing")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise DataFormatError(path, f"{what} is not a numeric array: {str(value)[:80]}") from None
    if arr.size != int(np.prod(shape)):
        raise DataFormatError(path, f"{what} must have shape {shape}, got {arr.shape}")
    if not np.isfinite(arr).all():
        raise DataFormatError(path, f"{what} holds a non-finite value")
    return arr.reshape(shape)


def require_key(path: str | Path, data: Any, key: str, where: str = "") -> Any:
    """``data[key]`` or a DataFormatError saying which key is missing (``where`` names the enclosing part)."""
    if not isinstance(data, dict):
        raise DataFormatError(path, f"{where or 'file'} must be a mapping, got {type(data).__name__}")
    if key not in data:
        raise DataFormatError(path, f"missing key '{key}'" + (f" in {where}" if where else ""))
    return data[key]
