"""Pose conversions between the datasets' conventions and ours.

Our frame is right-handed: x forward, y left, z up; metres; radians. A pose is a 4x4 float64 sensor -> world
matrix. CARLA (OPV2V) is left-handed (x forward, y right, z up) with poses `[x, y, z, roll, yaw, pitch]` in
degrees; the conversion flips the y axis on both sides: ``T_ours = S @ M_carla @ S`` with ``S = diag(1,-1,1,1)``,
where ``M_carla`` is Unreal's rotation formula (the one OpenCOOD's ``x_to_world`` uses).
"""

from __future__ import annotations

import numpy as np

_FLIP_Y = np.diag([1.0, -1.0, 1.0, 1.0])


def _as_pose6(pose: np.ndarray | list[float]) -> np.ndarray:
    arr = np.asarray(pose, dtype=np.float64).reshape(-1)
    if arr.shape != (6,):
        raise ValueError(f"a CARLA pose has 6 numbers [x, y, z, roll, yaw, pitch], got shape {arr.shape}")
    return arr


def carla_matrix(pose: np.ndarray | list[float]) -> np.ndarray:
    """CARLA `[x, y, z, roll, yaw, pitch]` (degrees) -> 4x4 sensor -> world in CARLA's left-handed frame."""
    x, y, z, roll, yaw, pitch = _as_pose6(pose)
    cy, sy = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
    cr, sr = np.cos(np.radians(roll)), np.sin(np.radians(roll))
    cp, sp = np.cos(np.radians(pitch)), np.sin(np.radians(pitch))
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    m[0, 0] = cp * cy
    m[0, 1] = cy * sp * sr - sy * cr
    m[0, 2] = -cy * sp * cr - sy * sr
    m[1, 0] = sy * cp
    m[1, 1] = sy * sp * sr + cy * cr
    m[1, 2] = -sy * sp * cr + cy * sr
    m[2, 0] = sp
    m[2, 1] = -cp * sr
    m[2, 2] = cp * cr
    return m


def carla_to_matrix(pose: np.ndarray | list[float]) -> np.ndarray:
    """CARLA `[x, y, z, roll, yaw, pitch]` (degrees, left-handed) -> 4x4 sensor -> world in our right-handed frame."""
    return _FLIP_Y @ carla_matrix(pose) @ _FLIP_Y


def matrix_to_carla(matrix: np.ndarray) -> np.ndarray:
    """Inverse of :func:`carla_to_matrix`: 4x4 (ours, right-handed) -> CARLA `[x, y, z, roll, yaw, pitch]` degrees."""
    m = _FLIP_Y @ np.asarray(matrix, dtype=np.float64) @ _FLIP_Y
    pitch = np.degrees(np.arcsin(np.clip(m[2, 0], -1.0, 1.0)))
    yaw = np.degrees(np.arctan2(m[1, 0], m[0, 0]))
    roll = np.degrees(np.arctan2(-m[2, 1], m[2, 2]))
    return np.array([m[0, 3], m[1, 3], m[2, 3], roll, yaw, pitch])


def matrix_to_rotation_translation(matrix: np.ndarray) -> tuple[list[list[float]], list[list[float]]]:
    """4x4 -> (`rotation` 3x3 nested list, `translation` 3x1 nested list), the DAIR JSON layout."""
    m = np.asarray(matrix, dtype=np.float64)
    return m[:3, :3].tolist(), m[:3, 3:4].tolist()


def relative_transform(pose_a: np.ndarray, pose_b: np.ndarray) -> np.ndarray:
    """`T_a_to_b = inv(T_b) @ T_a`: maps coordinates in frame a to frame b (both poses sensor -> world)."""
    return np.linalg.inv(np.asarray(pose_b, dtype=np.float64)) @ np.asarray(pose_a, dtype=np.float64)


def transform_points(points: np.ndarray, transform: np.ndarray) -> np.ndarray:
    """Apply a 4x4 transform to (N, >=3) points; columns after xyz are kept unchanged. Returns a new array."""
    pts = np.asarray(points)
    out = pts.copy()
    t = np.asarray(transform, dtype=np.float64)
    # einsum instead of matmul: BLAS threading makes a (N,3)x(3,3) product slow when the cores are busy.
    out[:, :3] = (np.einsum("ij,nj->ni", t[:3, :3], pts[:, :3].astype(np.float64)) + t[:3, 3]).astype(pts.dtype)
    return out


def pose_from_xyz_yaw(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """4x4 pose (ours) from a position and a heading in radians, no roll or pitch."""
    c, s = np.cos(yaw), np.sin(yaw)
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:3, 3] = (x, y, z)
    return m
