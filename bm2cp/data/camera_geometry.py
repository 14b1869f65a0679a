"""Plausibility of a camera's calibration, shared by the OPV2V and DAIR-V2X readers and ``check-dataset``:
what an intrinsic matrix and a camera extrinsic must satisfy to describe a real pinhole camera and its image.

- Skew: ``K[0, 1]`` of a real camera is 0 (square pixel grid); a few per cent of the focal length already
  means axes ~85 degrees apart. Beyond :data:`MAX_SKEW_RATIO` of ``fx`` the matrix is corrupt.
- Principal point: the optical axis meets the image near its centre; calibrated cameras of both datasets lie
  within a few per cent of it. A principal point farther than :data:`PRINCIPAL_POINT_BAND` of the image side
  from the centre means the intrinsics are for another image size (an image resized by 0.6 or 4 and kept
  with its original ``K``), or are not this camera's.
- Extrinsic rotation: a proper rotation (det +1); det -1 is a mirror, which no rigid mount produces.
Each check raises :class:`~bm2cp.errors.DataFormatError` naming the file it was given.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from bm2cp.errors import DataFormatError

#: Largest |skew| accepted, as a fraction of the focal length ``fx``.
MAX_SKEW_RATIO = 0.1
#: Largest distance of the principal point from the image centre, as a fraction of the image side.
PRINCIPAL_POINT_BAND = 0.2


def check_skew(path: Path, k: np.ndarray, what: str) -> None:
    """Refuse a pinhole matrix whose skew ``K[0, 1]`` exceeds :data:`MAX_SKEW_RATIO` of ``fx``."""
    skew, fx = float(k[0, 1]), float(k[0, 0])
    if abs(skew) > MAX_SKEW_RATIO * fx:
        raise DataFormatError(path, f"{what} has a skew of {skew:g} px for a focal length of {fx:g} px (more than "
                                    f"{MAX_SKEW_RATIO:g} of it): not a real camera")


def check_principal_point_central(path: Path, k: np.ndarray, hw: tuple[int, int], what: str) -> None:
    """Refuse intrinsics whose principal point lies farther than :data:`PRINCIPAL_POINT_BAND` of the image side
    from the centre of an image of ``hw`` (height, width) pixels."""
    h, w = int(hw[0]), int(hw[1])
    cx, cy = float(k[0, 2]), float(k[1, 2])
    if abs(cx - w / 2) > PRINCIPAL_POINT_BAND * w or abs(cy - h / 2) > PRINCIPAL_POINT_BAND * h:
        where = "outside" if not (0 <= cx <= w and 0 <= cy <= h) else "far from the centre of"
        raise DataFormatError(path, f"{what}'s principal point ({cx:g}, {cy:g}) lies {where} the {w}x{h} image: "
                                    f"the intrinsics are for another image size (about {2 * cx:g}x{2 * cy:g})")


def check_proper_rotation(path: Path, r: np.ndarray, what: str) -> None:
    """Refuse a 3x3 rotation part whose determinant is not positive (a mirror)."""
    det = float(np.linalg.det(r))
    if not det > 0:
        raise DataFormatError(path, f"{what} is not a rotation (det = {det:.3f}, a mirror)")
