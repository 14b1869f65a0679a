"""Which GT boxes a camera sees: in front, within the depth range, inside the image, and not hidden.

``seen_by_camera(cam, boxes)``: the box centre lies in front of the camera at a depth of at most ``d_max`` (the
camera branch's depth range, 50 m for OPV2V in the field's LSS configuration) and projects inside the image;
with a depth image (the simulator writes one), at least ``min_pixels`` pixels of the box's projected rectangle
back-project into the box (enlarged by ``margin`` in x / y, from ``margin`` above its bottom so that the road
under the car does not count), so a box hidden behind another object is not seen. Without a depth image the
centre test alone decides. Boxes are in the camera owner's LiDAR frame.

``visible_pixels(cam, boxes)`` counts those back-projecting pixels, in the written image's resolution: how much
of the box the camera shows (a box seen by 4 pixels is seen, but no detector finds it from them).
"""

from __future__ import annotations

import numpy as np

from bm2cp.data.types import CameraView
from bm2cp.geometry.boxes import boxes_to_corners, points_in_boxes


#: Pixels of a box its depth image must show for the camera to see it (module docstring's ``min_pixels``).
SEEN_PIXELS = 4


def seen_by_camera(cam: CameraView, boxes: np.ndarray, *, d_max: float = 50.0, min_pixels: int = SEEN_PIXELS,
                   margin: float = 0.15) -> np.ndarray:
    """(N,) bool: which ``boxes`` (N, 7, this agent's LiDAR frame) the camera sees (see the module docstring)."""
    if cam.depth is None:
        return _centre_in_view(cam, boxes, d_max)
    return visible_pixels(cam, boxes, d_max=d_max, margin=margin) >= min_pixels


def _centre_in_view(cam: CameraView, boxes: np.ndarray, d_max: float) -> np.ndarray:
    """(N,) bool: the box centre is in front of the camera, within ``d_max`` and projects inside the image."""
    if len(boxes) == 0:
        return np.zeros(0, bool)
    to_cam = np.linalg.inv(cam.cam_to_lidar)
    c = boxes[:, :3] @ to_cam[:3, :3].T + to_cam[:3, 3]
    z = c[:, 2]
    uv = (c @ cam.intrinsic.T)[:, :2] / np.maximum(z, 1e-6)[:, None]
    return (z > 0) & (z <= d_max) & (uv[:, 0] >= 0) & (uv[:, 0] < cam.width) & (uv[:, 1] >= 0) & (uv[:, 1] < cam.height)


def visible_pixels(cam: CameraView, boxes: np.ndarray, *, d_max: float = 50.0, margin: float = 0.15) -> np.ndarray:
    """(N,) int: pixels of the camera's depth image that back-project into each box (grown by ``margin``), 0 for
    a box whose centre is not in view (module docstring). Needs the depth image (the simulator writes one)."""
    if cam.depth is None:
        raise ValueError(f"camera {cam.name!r} has no depth image: its visible pixels cannot be counted")
    n = len(boxes)
    count = np.zeros(n, np.int64)
    if n == 0:
        return count
    seen = _centre_in_view(cam, boxes, d_max)
    to_cam = np.linalg.inv(cam.cam_to_lidar)
    k_inv = np.linalg.inv(cam.intrinsic)
    corners = boxes_to_corners(boxes) @ to_cam[:3, :3].T + to_cam[:3, 3]
    grown = boxes.copy()
    grown[:, 3:5] += 2 * margin
    grown[:, 2] += margin / 2  # bottom raised by `margin`, top by 0
    grown[:, 5] -= margin
    for i in np.flatnonzero(seen):
        cz = np.maximum(corners[i, :, 2], 1e-3)
        cu = corners[i] @ cam.intrinsic.T
        u, v = cu[:, 0] / cz, cu[:, 1] / cz
        u0, u1 = int(np.clip(np.floor(u.min()), 0, cam.width)), int(np.clip(np.ceil(u.max()), 0, cam.width))
        v0, v1 = int(np.clip(np.floor(v.min()), 0, cam.height)), int(np.clip(np.ceil(v.max()), 0, cam.height))
        d = cam.depth[v0:v1, u0:u1]
        jj, ii = np.nonzero(d > 0)
        if jj.size == 0:
            continue
        pix = np.stack([ii + u0, jj + v0, np.ones_like(ii)], axis=1).astype(np.float64)
        p_cam = (pix @ k_inv.T) * d[jj, ii, None]
        p = p_cam @ cam.cam_to_lidar[:3, :3].T + cam.cam_to_lidar[:3, 3]
        count[i] = int(points_in_boxes(p, grown[i:i + 1])[:, 0].sum())
    return count
