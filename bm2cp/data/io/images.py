"""RGB images (PNG/JPG) and 16-bit depth PNGs: decoding checked up front, atomic writes.

An image's size is read from its header and bounded (:data:`MAX_IMAGE_SIDE`, :data:`MAX_IMAGE_PIXELS`) before
anything is decoded, so a small file whose header claims 12000 x 12000 pixels costs no decode and no memory.
"""

from __future__ import annotations

import io
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from bm2cp.data.io.files import atomic_write_bytes, open_regular, read_bytes
from bm2cp.errors import DataFormatError


#: Checks an image's (H, W), read from its header before decoding; raises DataFormatError on a mismatch.
SizeCheck = Callable[[tuple[int, int]], None]
_IMAGE_ERRORS = (UnidentifiedImageError, OSError, SyntaxError, ValueError, Image.DecompressionBombError)
#: Largest width or height of an image that is decoded (8K video is 7680 wide).
MAX_IMAGE_SIDE = 8192
#: Most pixels of an image that is decoded: 2**25, four times a 4K frame (an RGB decode of it takes 100 MB).
MAX_IMAGE_PIXELS = 1 << 25


def _check_header_size(path: Path, img: Image.Image) -> None:
    h, w = img.height, img.width
    if max(h, w) > MAX_IMAGE_SIDE or h * w > MAX_IMAGE_PIXELS:
        raise DataFormatError(path, f"the image header claims {w} x {h} pixels, more than a camera image may "
                                    f"hold (sides <= {MAX_IMAGE_SIDE}, <= {MAX_IMAGE_PIXELS} pixels)")


def _why(exc: BaseException) -> str:
    return " ".join(str(exc).split())[:200]  # one line, bounded


def _open_image(path: Path, check_size: SizeCheck | None = None) -> Image.Image:
    data = read_bytes(path, "image")
    try:
        with warnings.catch_warnings():  # PIL warns of large headers; _check_header_size refuses them itself
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            img = Image.open(io.BytesIO(data))
    except _IMAGE_ERRORS as exc:
        raise DataFormatError(path, f"corrupt or truncated image: {_why(exc)}") from None
    _check_header_size(path, img)
    if check_size is not None:
        check_size((img.height, img.width))  # before decoding: a wrong size costs no decode
    try:
        img.load()  # decode now: a truncated or corrupt file fails here, not later in a worker
        return img
    except _IMAGE_ERRORS as exc:
        raise DataFormatError(path, f"corrupt or truncated image: {_why(exc)}") from None


def image_size(path: str | Path) -> tuple[int, int]:
    """(H, W) of a PNG/JPG from its header alone (only the first bytes are read, nothing is decoded)."""
    path = Path(path)
    with open_regular(path, "image") as fh:
        try:
            with Image.open(fh) as img:
                return img.height, img.width
        except _IMAGE_ERRORS as exc:
            raise DataFormatError(path, f"corrupt image header: {_why(exc)}") from None


def read_image(path: str | Path, *, check_size: SizeCheck | None = None) -> np.ndarray:
    """Read a PNG/JPG -> (H, W, 3) uint8 RGB (greyscale and RGBA are converted). ``check_size`` is called with
    the (H, W) of the header before decoding (e.g. to compare it with the camera's intrinsics)."""
    path = Path(path)
    img = _open_image(path, check_size)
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

