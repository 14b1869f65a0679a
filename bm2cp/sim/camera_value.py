"""Where the camera can matter: GT boxes the ego's cameras see while the ego's LiDAR barely hits them.

Reads a dataset from disk (any format :func:`bm2cp.data.datasets.open_dataset` opens) and, per frame, forms GT
as the detector is scored on it (:class:`~bm2cp.data.cooperative.CooperativeSampleBuilder` with the default
lite range and comm range: boxes some in-range agent lists, all corners inside ``pc_range``, ego frame). For each
GT box it counts the ego LiDAR points inside the box and decides whether an ego camera sees it:

- the box centre lies in front of the camera, at a depth of at most ``d_max`` (the camera branch's depth range,
  50 m for OPV2V in the field's LSS configuration), and projects inside the image;
- with a GT depth image (the simulator writes one), at least ``min_pixels`` pixels of the box's projected
  rectangle back-project into the box (enlarged by ``margin`` in x/y, from ``margin`` above its bottom so the road
  under the car does not count): a box hidden behind another object is not seen. Without depth images the
  centre test alone decides.

The share ``camera-seen with < sparse_points ego LiDAR points / camera-seen`` measures how often the camera is
the ego's only usable view of an object (issue 12 asks for >= 10 %). Run as
``python -m bm2cp.sim.camera_value DATASET --split test``.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

import numpy as np

from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder
from bm2cp.data.datasets import open_dataset
from bm2cp.data.types import AgentFrame, CameraView
from bm2cp.geometry.boxes import boxes_to_corners, points_in_boxes


@dataclass(kw_only=True)
class CameraValue:
    """Counts over the frames measured.

    Attributes:
        frames: frames read; gt: GT boxes; camera_seen: GT boxes an ego camera sees;
        camera_only: camera-seen boxes with fewer than ``sparse_points`` ego LiDAR points;
        lidar_sparse: GT boxes with fewer than ``sparse_points`` ego LiDAR points (seen by a camera or not).
    """

    frames: int = 0
    gt: int = 0
    camera_seen: int = 0
    camera_only: int = 0
    lidar_sparse: int = 0

    @property
    def share_of_seen(self) -> float:
        return self.camera_only / max(self.camera_seen, 1)

    @property
    def share_of_gt(self) -> float:
        return self.camera_only / max(self.gt, 1)

    def add(self, other: "CameraValue") -> None:
        for k in ("frames", "gt", "camera_seen", "camera_only", "lidar_sparse"):
            setattr(self, k, getattr(self, k) + getattr(other, k))

    def report(self) -> str:
        return (f"frames {self.frames}, GT boxes {self.gt}, seen by an ego camera {self.camera_seen}, of those with "
                f"< 5 ego LiDAR points {self.camera_only} ({100 * self.share_of_seen:.1f} % of camera-seen, "
                f"{100 * self.share_of_gt:.1f} % of GT); GT with < 5 ego LiDAR points {self.lidar_sparse}")


def seen_by_camera(cam: CameraView, boxes: np.ndarray, *, d_max: float = 50.0, min_pixels: int = 4,
                   margin: float = 0.15) -> np.ndarray:
    """(N,) bool: which ``boxes`` (N, 7, this agent's LiDAR frame) the camera sees (see the module docstring)."""
    n = len(boxes)
    if n == 0:
        return np.zeros(0, bool)
    to_cam = np.linalg.inv(cam.cam_to_lidar)
    c = boxes[:, :3] @ to_cam[:3, :3].T + to_cam[:3, 3]
    z = c[:, 2]
    uv = (c @ cam.intrinsic.T)[:, :2] / np.maximum(z, 1e-6)[:, None]
    seen = (z > 0) & (z <= d_max) & (uv[:, 0] >= 0) & (uv[:, 0] < cam.width) & (uv[:, 1] >= 0) & (uv[:, 1] < cam.height)
    if cam.depth is None:
        return seen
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
        if jj.size < min_pixels:
            seen[i] = False
            continue
        pix = np.stack([ii + u0, jj + v0, np.ones_like(ii)], axis=1).astype(np.float64)
        p_cam = (pix @ k_inv.T) * d[jj, ii, None]
        p = p_cam @ cam.cam_to_lidar[:3, :3].T + cam.cam_to_lidar[:3, 3]
        seen[i] = int(points_in_boxes(p, grown[i:i + 1])[:, 0].sum()) >= min_pixels
    return seen


def measure_agent(ego: AgentFrame, gt_boxes: np.ndarray, *, sparse_points: int = 5, d_max: float = 50.0,
                  min_pixels: int = 4) -> CameraValue:
    """Counts for one frame: ``gt_boxes`` (M, 7) in the ego's LiDAR frame, the ego's points and cameras."""
    pts = ego.points if ego.points is not None else np.zeros((0, 4), np.float32)
    n_pts = points_in_boxes(pts[:, :3], gt_boxes).sum(axis=0) if len(gt_boxes) else np.zeros(0, np.int64)
    seen = np.zeros(len(gt_boxes), bool)
    for cam in ego.cameras or []:
        seen |= seen_by_camera(cam, gt_boxes, d_max=d_max, min_pixels=min_pixels)
    sparse = n_pts < sparse_points
    return CameraValue(frames=1, gt=len(gt_boxes), camera_seen=int(seen.sum()),
                       camera_only=int((seen & sparse).sum()), lidar_sparse=int(sparse.sum()))


def measure_dataset(root: str, *, split: str = "test", config: CooperativeConfig | None = None,
                    sparse_points: int = 5, d_max: float = 50.0, min_pixels: int = 4) -> CameraValue:
    """:class:`CameraValue` over every frame of ``split``, with the test-time ego of each frame."""
    reader = open_dataset(root)
    builder = CooperativeSampleBuilder(config=config or CooperativeConfig())
    total = CameraValue()
    for scenario, ts in reader.index().frames(split):
        frame = reader.load(split, scenario, ts)
        ego_id = builder.choose_ego(frame)
        gt, _ = builder.merge_gt(frame, ego_id, builder.select_collaborators(frame, ego_id))
        total.add(measure_agent(frame.agents[ego_id], gt, sparse_points=sparse_points, d_max=d_max,
                                min_pixels=min_pixels))
    return total


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bm2cp.sim.camera_value", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dataset")
    p.add_argument("--split", default="test")
    p.add_argument("--d-max", type=float, default=50.0)
    p.add_argument("--min-pixels", type=int, default=4)
    args = p.parse_args(argv)
    print(measure_dataset(args.dataset, split=args.split, d_max=args.d_max, min_pixels=args.min_pixels).report())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
