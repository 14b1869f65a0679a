"""Value checks of the fields of DAIR-V2X-C JSON files, used by :mod:`bm2cp.data.dair`: frame and object ids,
bounded finite numbers, rotation matrices, relative paths, ``data_info.json`` records and the camera intrinsic
file.

Every check raises :class:`~bm2cp.errors.DataFormatError` naming the file, the key and the problem, and never
puts a whole value in the message (a value is described by :func:`describe`).
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any

import numpy as np

from bm2cp.data.camera_geometry import check_principal_point_central, check_skew
from bm2cp.data.io import finite_array, read_json, require_key
from bm2cp.errors import DataFormatError
from bm2cp.data.names import check_name

INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1
#: Coordinates and translations (metres). World frames on Earth use at most UTM eastings / northings (< 1e7 m),
#: so anything larger is corrupt, not a place.
MAX_COORD_M = 1e7
#: Box sizes (metres). The classes kept (Car / Van / Truck / Bus) are under 30 m long; 100 m leaves slack.
MAX_BOX_SIZE_M = 100.0
#: Yaw (radians). DAIR's ``rotation`` lies in [-pi, pi]; two turns either way tolerate other wrappings.
MAX_YAW_RAD = 4 * math.pi
#: ``cam_K`` entries (pixels). Real focal lengths and principal points are a few thousand pixels (DAIR ~2000).
MAX_PIXELS = 1e6
#: Image width / height (pixels), for the optional ``width`` / ``height`` keys of a camera_intrinsic file.
MAX_IMAGE_SIDE = 100_000
#: ``cam_D``: OpenCV's plumb_bob model (k1, k2, p1, p2, k3), the model DAIR's camera_intrinsic files declare.
CAM_D_LENGTH = 5
#: Distortion coefficients of real lenses are of order 1 (DAIR's |k1| ~ 0.5); 1e3 is far past any of them.
MAX_DISTORTION = 1e3
#: Rotation matrices: entries of R R^T - I within this (det checks alone pass sheared or NaN-producing input).
ROTATION_TOLERANCE = 1e-2
_DIGITS = re.compile(r"[0-9]+")  # ASCII only: str.isdigit() also accepts '²' and other scripts' digits
_SIGNED_DIGITS = re.compile(r"-?[0-9]+")
_INT64_DIGITS = 19


def describe(value: Any) -> str:
    """A short description of a JSON value for an error message (a 10 MB list is never printed)."""
    if isinstance(value, str):
        return repr(value[:40]) + ("..." if len(value) > 40 else "")
    if value is None or isinstance(value, bool):
        return "null" if value is None else str(value).lower()
    if isinstance(value, int):
        if value.bit_length() <= 64:
            return str(value)
        # str() refuses integers of more than 4300 digits (Python's int_max_str_digits); JSON never gives one.
        return f"an integer of {len(str(value))} digits" if value.bit_length() < 14_000 else "a huge integer"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return "a mapping" if isinstance(value, dict) else f"a {type(value).__name__}"


def frame_id(path: Path, value: Any, what: str) -> int:
    """A DAIR frame id: a non-negative integer or a string of ASCII digits (DAIR writes ``"015344"``) in int64."""
    if isinstance(value, bool) or not isinstance(value, (int, str)) or (
            isinstance(value, str) and not _DIGITS.fullmatch(value)):
        raise DataFormatError(path, f"{what} must be a non-negative integer or a string of digits, "
                                    f"got {describe(value)}")
    if isinstance(value, str) and len(value.lstrip("0")) > _INT64_DIGITS:
        raise DataFormatError(path, f"{what} does not fit int64, got {describe(value)}")
    n = int(value)
    if not 0 <= n <= INT64_MAX:
        raise DataFormatError(path, f"{what} must be from 0 to 2**63 - 1, got {describe(value)}")
    return n


def object_id(path: Path, obj: dict, position: int, offset: int, where: str) -> int:
    """A label's ``id`` / ``track_id`` / ``token`` (the first present) as an int64, else ``position + offset``.

    Integers and digit strings are taken as they are; any other string is a token, numbered by a stable 60-bit
    hash so equal tokens stay equal."""
    for key in ("id", "track_id", "token"):
        value = obj.get(key)
        if value is None:
            continue
        what = f"{where}.{key}"
        if isinstance(value, str) and not _SIGNED_DIGITS.fullmatch(value):
            return int(hashlib.sha1(value.encode("utf-8", "surrogatepass")).hexdigest()[:15], 16)
        if isinstance(value, bool) or not isinstance(value, (int, str)):
            raise DataFormatError(path, f"{what} must be an integer or a string, got {describe(value)}")
        if isinstance(value, str) and len(value.lstrip("-").lstrip("0")) > _INT64_DIGITS:
            raise DataFormatError(path, f"{what} does not fit int64, got {describe(value)}")
        n = int(value)
        if not INT64_MIN <= n <= INT64_MAX:
            raise DataFormatError(path, f"{what} does not fit int64, got {describe(value)}")
        return n
    return position + offset


def number(path: Path, value: Any, what: str, *, bound: float) -> float:
    """A finite JSON number or numeric string (DAIR's labels hold both) with ``|value| <= bound``."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise DataFormatError(path, f"{what} must be a number, got {describe(value)}")
    try:
        x = float(value)
    except (ValueError, OverflowError):
        raise DataFormatError(path, f"{what} must be a number, got {describe(value)}") from None
    if not math.isfinite(x):
        raise DataFormatError(path, f"{what} is not finite ({describe(value)})")
    if abs(x) > bound:
        raise DataFormatError(path, f"{what} = {x:.6g} is beyond the plausible range +-{bound:g}")
    return x


def rotation_matrix(path: Path, value: Any, what: str) -> np.ndarray:
    """A 3x3 proper rotation: orthonormal rows within :data:`ROTATION_TOLERANCE` and det = +1."""
    r = finite_array(path, value, (3, 3), what)
    if np.abs(r).max() > 1 + ROTATION_TOLERANCE or \
            np.abs(r @ r.T - np.eye(3)).max() > ROTATION_TOLERANCE:
        raise DataFormatError(path, f"{what} is not a rotation matrix (its rows are not orthonormal)")
    if np.linalg.det(r) < 0:
        raise DataFormatError(path, f"{what} is not a rotation matrix (det = {np.linalg.det(r):.3f}, a mirror)")
    return r


def relative_path(path: Path, value: Any, what: str) -> str:
    """A path string relative to the dataset root that stays inside it (DAIR: ``vehicle-side/velodyne/...``)."""
    if not isinstance(value, str) or not value:
        raise DataFormatError(path, f"{what} must be a path string, got {describe(value)}")
    p = PurePosixPath(value)
    # Control characters (NUL, newlines) are never in DAIR's names and would break the one-line error messages.
    if any(ord(c) < 32 for c in value) or p.is_absolute() or ".." in p.parts:
        raise DataFormatError(path, f"{what} = {describe(value)} must be a relative path inside the dataset")
    return value


#: Keys of a cooperative/data_info.json record the reader needs, and the optional ones it uses.
RECORD_PATH_KEYS = ("vehicle_pointcloud_path", "infrastructure_pointcloud_path", "cooperative_label_path")
OPTIONAL_PATH_KEYS = ("vehicle_image_path", "infrastructure_image_path")


def record_frame_id(path: Path, k: int, rec: Any) -> int:
    """The vehicle frame id (file name of ``vehicle_pointcloud_path``) of record ``k`` of ``data_info.json``,
    after checking every key of it the reader uses: paths, ``scenario``, ``system_error_offset``."""
    where = f"record {k}"
    for key in RECORD_PATH_KEYS:
        relative_path(path, require_key(path, rec, key, where), f"{where}.{key}")
    for key in OPTIONAL_PATH_KEYS:
        if rec.get(key) is not None:
            relative_path(path, rec[key], f"{where}.{key}")
    fid = frame_id(path, PurePosixPath(rec["vehicle_pointcloud_path"]).stem,
                   f"{where}: the vehicle frame id (file name of vehicle_pointcloud_path)")
    scenario = rec.get("scenario")
    if scenario is not None and not (isinstance(scenario, str) and scenario):
        raise DataFormatError(path, f"{where}.scenario must be a non-empty string, got {describe(scenario)}")
    if scenario is not None:
        check_name(path, scenario, f"{where}.scenario")  # it names pictures and files: never a path escape
    offset = rec.get("system_error_offset")
    if offset is not None:
        if not isinstance(offset, dict):
            raise DataFormatError(path, f"{where}.system_error_offset must be a mapping, got {describe(offset)}")
        for axis in ("delta_x", "delta_y"):
            if offset.get(axis) is not None:
                number(path, offset[axis], f"{where}.system_error_offset.{axis}", bound=MAX_COORD_M)
    return fid


@dataclass(frozen=True, kw_only=True)
class Intrinsic:
    """A camera_intrinsic file.

    Attributes:
        matrix: ``cam_K`` as 3x3 (pixels).
        distortion: ``cam_D``, the 5 plumb_bob coefficients, or None when absent.
        size: (height, width) from the optional ``height`` / ``width`` keys, or None.
    """

    matrix: np.ndarray
    distortion: np.ndarray | None
    size: tuple[int, int] | None

    def check_image(self, path: Path, shape: tuple[int, ...]) -> None:
        """DataFormatError (naming ``path``, the intrinsic file) when the intrinsics are not for an image of
        ``shape`` (H, W, ...): another declared size, or a principal point far from the image centre
        (:func:`bm2cp.data.camera_geometry.check_principal_point_central`)."""
        h, w = int(shape[0]), int(shape[1])
        if self.size is not None and self.size != (h, w):
            raise DataFormatError(path, f"width x height {self.size[1]}x{self.size[0]} differ from the image's "
                                        f"{w}x{h}")
        check_principal_point_central(path, self.matrix, (h, w), "cam_K")


def _image_side(path: Path, value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 < value <= MAX_IMAGE_SIDE:
        raise DataFormatError(path, f"{what} must be an integer from 1 to {MAX_IMAGE_SIDE}, got {describe(value)}")
    return value


def read_intrinsic(path: Path) -> Intrinsic:
    """A DAIR camera_intrinsic JSON: ``cam_K`` (9 numbers, positive focal lengths, last row 0 0 1), optional
    ``cam_D`` (a list of :data:`CAM_D_LENGTH` finite numbers) and optional ``width`` / ``height``."""
    calib = read_json(path)
    k = finite_array(path, require_key(path, calib, "cam_K"), (3, 3), "cam_K", bound=MAX_PIXELS)
    if k[0, 0] <= 0 or k[1, 1] <= 0:
        raise DataFormatError(path, "cam_K has a non-positive focal length")
    if not np.array_equal(k[2], [0.0, 0.0, 1.0]):
        raise DataFormatError(path, f"cam_K's last row must be 0 0 1, got {k[2].tolist()}")
    check_skew(path, k, "cam_K")
    dist = calib.get("cam_D")
    distortion = None
    if dist is not None:
        if not isinstance(dist, list) or len(dist) != CAM_D_LENGTH:
            raise DataFormatError(path, f"cam_D must be a list of {CAM_D_LENGTH} numbers (k1 k2 p1 p2 k3), "
                                        f"got {describe(dist)}")
        distortion = np.array([number(path, v, f"cam_D[{j}]", bound=MAX_DISTORTION) for j, v in enumerate(dist)])
    size = None
    if calib.get("width") is not None or calib.get("height") is not None:
        size = (_image_side(path, calib.get("height"), "height"), _image_side(path, calib.get("width"), "width"))
    return Intrinsic(matrix=k, distortion=distortion, size=size)
