"""Bounded, pickle-free reading of NPZ files (a zip of ``.npy`` members, numpy's ``savez`` format).

``np.load`` decompresses a member before anything can look at its size, so a small file that declares
gigabytes (a zip bomb) costs that memory and time before it fails. :func:`read_npz` instead decides from
metadata alone, before decompressing any data:

1. the zip's end-of-central-directory record: at most :data:`MAX_MEMBERS` entries, a directory of at most
   :data:`MAX_DIRECTORY_BYTES` (zip format: PKWARE APPNOTE.TXT 4.3.16);
2. each wanted member's declared uncompressed size: all together at most ``max_bytes``, and each at most
   :data:`MAX_RATIO` times its compressed size (beyond :data:`RATIO_FLOOR`);
3. each member's ``.npy`` header (NEP 1, read with a bounded read): a plain dtype, non-negative dimensions,
   and header plus data exactly the declared size; the caller's ``check`` then sees every (dtype, shape);

and only then reads each member's data with a read of exactly the expected byte count (the zip CRC is
verified on the way). Object dtypes are refused, so nothing is ever unpickled. Every failure raises
:class:`~bm2cp.errors.DataFormatError` naming the file and the member.
"""

from __future__ import annotations

import ast
import io
import math
import struct
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from bm2cp.data.io.files import MAX_BYTES, open_regular
from bm2cp.errors import DataFormatError

# numpy's savez writes one entry per array; a reader that wants a dozen arrays has no use for more.
MAX_MEMBERS = 64
# A central-directory entry is 46 bytes plus the name and extra fields (APPNOTE 4.3.12): 64 KiB holds
# hundreds of them, while a forged directory of millions of entries would take seconds to parse.
MAX_DIRECTORY_BYTES = 1 << 16
# numpy pads headers to 64-byte multiples and its own reader refuses headers over 10,000 bytes.
MAX_NPY_HEADER_BYTES = 10_000
# Deflate reaches ~1032:1 only on constant data; the numeric arrays numpy writes compress far below 100:1.
# Small members may exceed it (an all-NaN column compresses ~1000:1), hence the floor.
MAX_RATIO = 100
RATIO_FLOOR = 1 << 24
_EOCD = struct.Struct("<4s4H2LH")  # end of central directory record, APPNOTE 4.3.16
_EOCD_SIGNATURE = b"PK\x05\x06"
_NPY_MAGIC = b"\x93NUMPY"
_NPY_LENGTH = {1: struct.Struct("<H"), 2: struct.Struct("<I"), 3: struct.Struct("<I")}  # NEP 1 versions


@dataclass(frozen=True, kw_only=True)
class NpyHeader:
    """What a member's ``.npy`` header declares: ``dtype``, ``shape`` and whether it is Fortran-ordered."""

    dtype: np.dtype
    shape: tuple[int, ...]
    fortran_order: bool


def _check_directory(path: Path, fh: io.BufferedReader) -> None:
    size = fh.seek(0, io.SEEK_END)
    tail_len = min(size, _EOCD.size + 0xFFFF)  # the record, then a comment of at most 65535 bytes
    fh.seek(size - tail_len)
    tail = fh.read(tail_len)
    at = tail.rfind(_EOCD_SIGNATURE)
    if at < 0 or len(tail) - at < _EOCD.size:
        return  # not a zip file: zipfile says so in its own words
    _, _, _, _, entries, directory_bytes, _, _ = _EOCD.unpack_from(tail, at)
    # 0xFFFF / 0xFFFFFFFF mean "see the zip64 record", which only archives of over 65535 entries or 2 GiB need.
    if entries > MAX_MEMBERS or directory_bytes > MAX_DIRECTORY_BYTES:
        raise DataFormatError(path, f"the zip directory declares {entries} entries in {directory_bytes} bytes "
                                    f"(at most {MAX_MEMBERS} entries, {MAX_DIRECTORY_BYTES} bytes expected)")


def _read_exactly(path: Path, fh: io.BufferedIOBase, count: int, what: str) -> bytes:
    data = fh.read(count)
    if len(data) != count:
        raise DataFormatError(path, f"{what} is truncated: {len(data)} of {count} bytes")
    return data


def _parse_header(path: Path, key: str, fh: io.BufferedIOBase) -> tuple[NpyHeader, int]:
    """A member's header, read with bounded reads, and its length in bytes."""
    magic = _read_exactly(path, fh, len(_NPY_MAGIC) + 2, f"{key}: the .npy header")
    if magic[:-2] != _NPY_MAGIC or magic[-2] not in _NPY_LENGTH:
        raise DataFormatError(path, f"{key}: not a .npy array (magic {magic[:8]!r})")
    length_format = _NPY_LENGTH[magic[-2]]
    (length,) = length_format.unpack(_read_exactly(path, fh, length_format.size, f"{key}: the .npy header"))
    if length > MAX_NPY_HEADER_BYTES:
        raise DataFormatError(path, f"{key}: .npy header of {length} bytes (at most {MAX_NPY_HEADER_BYTES})")
    raw = _read_exactly(path, fh, length, f"{key}: the .npy header")
    try:
        d = ast.literal_eval(raw.decode("utf-8" if magic[-2] == 3 else "latin-1"))
        if not isinstance(d, dict) or set(d) != {"descr", "fortran_order", "shape"}:
            raise ValueError("expected the keys descr, fortran_order, shape")
        shape, fortran = d["shape"], d["fortran_order"]
        if not (isinstance(shape, tuple) and all(type(n) is int and n >= 0 for n in shape)):
            raise ValueError(f"shape {str(shape)[:60]} is not a tuple of non-negative integers")
        if type(fortran) is not bool:
            raise ValueError("fortran_order is not a bool")
        dtype = np.lib.format.descr_to_dtype(d["descr"])
    except (ValueError, TypeError, SyntaxError, OverflowError, MemoryError, RecursionError,
            UnicodeDecodeError) as exc:
        raise DataFormatError(path, f"{key}: unreadable .npy header ({str(exc)[:120]})") from None
    if dtype.hasobject or dtype.fields is not None or dtype.subdtype is not None:
        # Object arrays are stored pickled; loading one would run arbitrary code.
        raise DataFormatError(path, f"{key}: dtype {str(dtype)[:60]} (Python objects or records) is not a plain "
                                    "numeric or string array; this reader never unpickles")
    return NpyHeader(dtype=dtype, shape=shape, fortran_order=fortran), len(magic) + length_format.size + length


def shape_text(shape: tuple[int, ...]) -> str:
    """``shape (3, 7)``; a forged header's dimensions of thousands of digits are never printed."""
    if len(shape) > 8 or any(n.bit_length() > 64 for n in shape):
        return f"a shape of {len(shape)} dimensions beyond int64"
    return f"shape {shape}"


def _unicode_ok(data: bytes, dtype: np.dtype) -> bool:
    # numpy crashes (SystemError) turning a code point above U+10FFFF into str; lone surrogates cannot be
    # written out as UTF-8. Both are garbage in a file numpy wrote.
    codes = np.frombuffer(data, dtype=np.dtype(np.uint32).newbyteorder(dtype.byteorder))
    return bool(((codes < 0xD800) | ((codes > 0xDFFF) & (codes < 0x110000))).all())


def _data(path: Path, key: str, fh: io.BufferedIOBase, header: NpyHeader, count: int) -> np.ndarray:
    data = _read_exactly(path, fh, count, key)
    if header.dtype.kind == "U" and not _unicode_ok(data, header.dtype):
        raise DataFormatError(path, f"{key}: strings hold invalid Unicode code points")
    if header.dtype.itemsize == 0:
        return np.zeros(header.shape, dtype=header.dtype)
    flat = np.frombuffer(data, dtype=header.dtype)
    return flat.reshape(header.shape, order="F" if header.fortran_order else "C")


def _check_entry(path: Path, key: str, info: zipfile.ZipInfo) -> None:
    if info.compress_type not in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED) or info.flag_bits & 0x1:
        # numpy writes stored or deflated members; other methods decompress without an output bound.
        raise DataFormatError(path, f"{key}: zip compression method {info.compress_type}"
                                    f"{' (encrypted)' if info.flag_bits & 0x1 else ''} is not stored or deflate")
    if info.file_size > max(RATIO_FLOOR, MAX_RATIO * info.compress_size):
        raise DataFormatError(path, f"{key}: {info.compress_size} compressed bytes declare {info.file_size} "
                                    f"uncompressed (over {MAX_RATIO}:1, a zip bomb?)")


def _read_members(path: Path, zf: zipfile.ZipFile, required: list[str], optional: list[str], max_bytes: int,
                  check: Callable[[dict[str, NpyHeader]], None] | None) -> dict[str, np.ndarray]:
    infos = zf.infolist()
    names = [info.filename for info in infos]
    if len(set(names)) != len(names):
        twice = next(n for n in names if names.count(n) > 1)
        raise DataFormatError(path, f"the zip holds two members named {twice[:60]!r}")
    members = {n[:-4]: info for n, info in zip(names, infos) if n.endswith(".npy")}
    missing = [k for k in required if k not in members]
    if missing:
        raise DataFormatError(path, f"missing keys {', '.join(missing)}")
    wanted = {k: members[k] for k in required + [k for k in optional if k in members]}
    for key, info in wanted.items():
        _check_entry(path, key, info)
    total = sum(info.file_size for info in wanted.values())
    if total > max_bytes:
        largest = max(wanted, key=lambda k: wanted[k].file_size)
        raise DataFormatError(path, f"the arrays declare {total} bytes uncompressed, {largest} alone "
                                    f"{wanted[largest].file_size} (at most {max_bytes} in all)")
    headers: dict[str, NpyHeader] = {}
    sizes: dict[str, int] = {}
    streams = {}
    try:
        for key, info in wanted.items():
            streams[key] = zf.open(info)
            headers[key], header_len = _parse_header(path, key, streams[key])
            sizes[key] = math.prod(headers[key].shape) * headers[key].dtype.itemsize  # Python ints: no overflow
            if header_len + sizes[key] != info.file_size:
                raise DataFormatError(path, f"{key}: header declares {headers[key].dtype.str[:20]} "
                                            f"{shape_text(headers[key].shape)}, not the "
                                            f"{info.file_size - header_len} data bytes of the zip entry")
        if check is not None:
            check(headers)
        return {key: _data(path, key, streams[key], headers[key], sizes[key]) for key in wanted}
    finally:
        for stream in streams.values():
            stream.close()


def read_npz(path: str | Path, *, required: Iterable[str], optional: Iterable[str] = (), max_bytes: int,
             check: Callable[[dict[str, NpyHeader]], None] | None = None) -> dict[str, np.ndarray]:
    """Arrays ``required`` (all present) and ``optional`` (when present) of NPZ file ``path``, read in bounded
    time and memory (see the module docstring); other members are never decompressed.

    ``max_bytes`` bounds the arrays' total uncompressed size; ``check(headers)`` may raise on dtypes and shapes
    before any data is decompressed. The arrays are read-only views of the bytes read. Raises DataFormatError.
    """
    path = Path(path)
    if not path.exists() and not path.is_symlink():
        raise DataFormatError(path, "file not found")
    opened = open_regular(path, "npz", max_bytes=max(MAX_BYTES["npz"], max_bytes))  # closed by _read_opened
    return _read_opened(path, opened, required, optional, max_bytes, check)


def _read_opened(path: Path, opened, required: Iterable[str], optional: Iterable[str], max_bytes: int,
                 check: Callable[[dict[str, NpyHeader]], None] | None) -> dict[str, np.ndarray]:
    try:
        with opened as fh:
            _check_directory(path, fh)
            fh.seek(0)
            with zipfile.ZipFile(fh) as zf:
                return _read_members(path, zf, list(required), list(optional), max_bytes, check)
    except DataFormatError:
        raise
    except (OSError, EOFError, ValueError, RuntimeError, NotImplementedError, zipfile.BadZipFile,
            zipfile.LargeZipFile, zlib.error, struct.error) as exc:
        raise DataFormatError(path, f"corrupt or truncated NPZ file ({type(exc).__name__}: "
                                    f"{str(exc)[:120]})") from None
