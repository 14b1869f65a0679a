"""Where the camera can matter: GT boxes the ego's cameras see while the ego's LiDAR barely hits them.

Reads a dataset from disk (any format :func:`bm2cp.data.datasets.open_dataset` opens) and, per frame, forms GT
as the detector is scored on it (:class:`~bm2cp.data.cooperative.CooperativeSampleBuilder` with the default
lite range and comm range: boxes some in-range agent lists, all corners inside ``pc_range``, ego frame). For each
GT box it counts the ego LiDAR points inside the box and decides whether an ego camera sees it
(:func:`bm2cp.data.camera_visibility.seen_by_camera`: in front, within 50 m, inside the image, not hidden).

The share ``camera-seen with < sparse_points ego LiDAR points / camera-seen`` measures how often the camera is
the ego's only usable view of an object (below about 10 % the camera can hardly matter). Run as
``python -m bm2cp.sim.camera_value DATASET --split test``.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

import numpy as np

from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder
from bm2cp.data.datasets import open_dataset
from bm2cp.data.camera_visibility import seen_by_camera
from bm2cp.data.types import AgentFrame
from bm2cp.geometry.boxes import points_in_boxes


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
