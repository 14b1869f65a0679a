"""Value checks of the fields of OPV2V / V2XSet frame YAMLs, used by :mod:`bm2cp.data.opv2v`: vehicles (id,
box numbers, class), CARLA poses, and the camera image size against its intrinsics. Each check raises
:class:`~bm2cp.errors.DataFormatError` naming the file, the key and the problem, with a bounded description of
the value; the bounds below say why they are plausible.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from bm2cp.data.camera_geometry import check_proper_rotation, check_skew
from bm2cp.data.io import finite_array, require_key, short_repr
from bm2cp.data.types import VEHICLE_CLASSES
from bm2cp.errors import DataFormatError
from bm2cp.geometry.poses import carla_to_matrix

INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1
#: Positions and translations (metres, CARLA world): CARLA towns span a few km; 100 km is corrupt, not a place.
MAX_POSITION_M = 1e5
#: Angles (degrees): CARLA rotations lie in [-180, 180] (or [0, 360)); two turns either way allow any wrapping.
MAX_ANGLE_DEG = 720.0
#: Box half sizes (``extent``, metres): the longest road vehicles (road trains) are under 50 m, i.e. 25 m half.
MAX_HALF_EXTENT_M = 25.0
#: ``ego_speed`` (km/h in OPV2V): no road vehicle reaches 1000 km/h.
MAX_SPEED_KMH = 1000.0
#: Camera intrinsic entries (pixels): real focal lengths and principal points are at most a few thousand.
MAX_INTRINSIC_PX = 1e6
#: Rigid transforms: rows of the rotation orthonormal within this (a sheared or singular matrix is not a pose).
ROTATION_TOLERANCE = 1e-3
#: CARLA cameras (so OPV2V / V2XSet) have the principal point at (W/2, H/2); 1 px allows the (W-1)/2 convention.
PRINCIPAL_POINT_TOLERANCE_PX = 1.0


def carla_pose(path: Path, value: object, what: str) -> np.ndarray:
    """A CARLA ``[x, y, z, roll, yaw, pitch]`` (metres, degrees) checked finite and plausible -> 4x4 matrix."""
    pose6 = finite_array(path, value, (6,), what)
    if np.abs(pose6[:3]).max() > MAX_POSITION_M:
        raise DataFormatError(path, f"{what} position {short_repr(pose6[:3].tolist())} is beyond the plausible "
                                    f"+-{MAX_POSITION_M:g} m")
    if np.abs(pose6[3:]).max() > MAX_ANGLE_DEG:
        raise DataFormatError(path, f"{what} angles {short_repr(pose6[3:].tolist())} are beyond the plausible "
                                    f"+-{MAX_ANGLE_DEG:g} degrees")
    return carla_to_matrix(pose6)


def vehicle_id(path: Path, vid: object) -> int:
    """A vehicle id key: an integer (or a string of ASCII digits) that fits int64."""
    if isinstance(vid, str) and re.fullmatch(r"-?[0-9]{1,19}", vid):
        value = int(vid)
    elif isinstance(vid, int) and not isinstance(vid, bool):
        value = vid
    else:
        raise DataFormatError(path, f"vehicle id {short_repr(vid)} is not an integer")
    if not INT64_MIN <= value <= INT64_MAX:
        digits = f"{value.bit_length()} bits" if value.bit_length() > 200 else str(value)
        raise DataFormatError(path, f"vehicles: id {digits} does not fit a 64-bit integer")
    return value


def vehicle_fields(path: Path, vid: object, veh: object) -> tuple[int, np.ndarray, str]:
    """One entry of ``vehicles``: (id, the 12 numbers ``location, center, angle, extent``, class name).

    ``type`` is optional (older OPV2V releases lack it, then ``Car``); a string outside VEHICLE_CLASSES is a
    ``Car`` too, anything but a string is an error. Extents (half sizes) must be > 0.
    """
    ident = vehicle_id(path, vid)
    where = f"vehicles[{ident}]"
    bounds = {"location": MAX_POSITION_M, "center": MAX_POSITION_M, "angle": MAX_ANGLE_DEG,
              "extent": MAX_HALF_EXTENT_M}
    row = np.concatenate([finite_array(path, require_key(path, veh, k, where), (3,), f"{where}.{k}", bound=bound)
                          for k, bound in bounds.items()])
    if (row[9:12] <= 0).any():
        raise DataFormatError(path, f"{where}.extent {short_repr(row[9:12].tolist())}: half sizes must be > 0 "
                                    "(a box of zero or negative size)")
    cls = veh.get("type", "Car")  # type: ignore[union-attr]  # a mapping: require_key checked it
    if not isinstance(cls, str):
        raise DataFormatError(path, f"{where}.type must be a class name (a string), got {short_repr(cls)}")
    return ident, row, cls if cls in VEHICLE_CLASSES else "Car"


def pinhole_intrinsic(path: Path, value: object, what: str) -> np.ndarray:
    """A 3x3 pinhole matrix [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with positive focal lengths."""
    k = finite_array(path, value, (3, 3), what, bound=MAX_INTRINSIC_PX)
    if k[0, 0] <= 0 or k[1, 1] <= 0:
        raise DataFormatError(path, f"{what} has a non-positive focal length")
    if k[1, 0] != 0 or not np.array_equal(k[2], [0.0, 0.0, 1.0]):
        raise DataFormatError(path, f"{what} is not a pinhole matrix (its lower rows must read [0, fy, cy], "
                                    "[0, 0, 1])")
    check_skew(path, k, what)
    return k


def rigid_transform(path: Path, value: object, what: str) -> np.ndarray:
    """A 4x4 proper rotation (det +1, not a mirror) + translation (within :data:`MAX_POSITION_M`), last row
    [0, 0, 0, 1]."""
    m = finite_array(path, value, (4, 4), what, bound=MAX_POSITION_M)
    r = m[:3, :3]
    if not np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]) or np.abs(r @ r.T - np.eye(3)).max() > ROTATION_TOLERANCE:
        raise DataFormatError(path, f"{what} is not a rigid transform (rotation rows not orthonormal, or last row "
                                    "not [0, 0, 0, 1])")
    check_proper_rotation(path, r, what)
    return m


def check_principal_point(image_path: Path, yaml_path: Path, key: str, intrinsic: np.ndarray,
                          hw: tuple[int, int]) -> None:
    """Refuse an image whose (H, W) does not put the principal point of ``key``'s intrinsic at its centre, as
    CARLA's camera model does (K = [[f, 0, W/2], [0, f, H/2], [0, 0, 1]]): e.g. a resized image kept with the
    original intrinsics."""
    h, w = hw
    cx, cy = float(intrinsic[0, 2]), float(intrinsic[1, 2])
    if abs(cx - w / 2) > PRINCIPAL_POINT_TOLERANCE_PX or abs(cy - h / 2) > PRINCIPAL_POINT_TOLERANCE_PX:
        raise DataFormatError(image_path, f"image is {w}x{h} but {key}.intrinsic in {yaml_path.name} puts the "
                                          f"principal point at ({cx:g}, {cy:g}), the centre of a "
                                          f"{2 * cx:g}x{2 * cy:g} image")
