"""Realism statistics of the simulator (run as ``python -m bm2cp.sim.stats``).

Over a few scenarios it measures, for the ego agent of every frame:
- mean ego-LiDAR points per vehicle in distance bins (it must fall with distance),
- of the vehicles inside the evaluation range, the fraction the ego's LiDAR hits versus the fraction some
  agent hits (collaboration must add vehicles: occlusion is real),
- vehicles visible in the ego's cameras (at least ``min_pixels`` pixels) with fewer than 5 ego LiDAR points.

Example: ``python -m bm2cp.sim.stats --preset opv2v-lite --scenarios 4 --frames 5``
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field

import numpy as np

from bm2cp.sim.config import SimConfig, load_sim_config
from bm2cp.sim.meshes import rotate
from bm2cp.sim.scenario import ScenarioSimulator, make_spec

BINS = (0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 70.0)
LITE_RANGE = (-51.2, -25.6, -3.0, 51.2, 25.6, 1.0)


@dataclass
class SimStats:
    """Accumulated counts; see the module docstring."""

    bins: tuple[float, ...] = BINS
    points_sum: np.ndarray = field(default_factory=lambda: np.zeros(len(BINS) - 1))
    vehicles: np.ndarray = field(default_factory=lambda: np.zeros(len(BINS) - 1, np.int64))
    hit_vehicles: np.ndarray = field(default_factory=lambda: np.zeros(len(BINS) - 1, np.int64))
    in_range: int = 0
    seen_ego: int = 0
    seen_any: int = 0
    camera_visible: int = 0
    camera_visible_sparse: int = 0
    frames: int = 0

    def report(self) -> str:
        lines = ["distance bin [m]   vehicles  mean ego points (all)  mean ego points (hit ones)"]
        for k in range(len(self.bins) - 1):
            n, h = self.vehicles[k], self.hit_vehicles[k]
            lines.append(f"{self.bins[k]:5.0f}-{self.bins[k + 1]:<5.0f}      {n:8d}  "
                         f"{self.points_sum[k] / max(n, 1):21.1f}  {self.points_sum[k] / max(h, 1):26.1f}")
        lines.append(f"frames: {self.frames}; vehicles in the evaluation range {list(LITE_RANGE)}: {self.in_range}")
        lines.append(f"  seen (>= 1 LiDAR point) by the ego alone: {self.seen_ego / max(self.in_range, 1):.3f}; "
                     f"by some agent: {self.seen_any / max(self.in_range, 1):.3f}")
        lines.append(f"vehicles visible in the ego cameras: {self.camera_visible}; of those with < 5 ego LiDAR "
                     f"points: {self.camera_visible_sparse} "
                     f"({self.camera_visible_sparse / max(self.camera_visible, 1):.3f})")
        return "\n".join(lines)


def collect(cfg: SimConfig, *, seed: int, scenarios: int, frames: int, split: str = "validate",
            min_pixels: int = 30, pc_range: tuple[float, ...] = LITE_RANGE) -> SimStats:
    """Simulate ``scenarios`` x ``frames`` frames and accumulate :class:`SimStats` for each frame's ego."""
    st = SimStats()
    for i in range(scenarios):
        for sf in ScenarioSimulator(cfg=cfg, spec=make_spec(seed, split, i, frames)).frames():
            tr = sf.truth
            ego = sf.frame.ego
            inv = np.linalg.inv(ego.lidar_pose)
            centres = rotate(tr.boxes_world[:, :3], inv[:3, :3]) + inv[:3, 3]
            not_ego = tr.ids != tr.carrier_vehicle[0]
            dist = np.linalg.norm(centres[:, :2], axis=1)
            ego_pts = tr.lidar_hits[0]
            k = np.digitize(dist, st.bins) - 1
            ok = not_ego & (k >= 0) & (k < len(st.bins) - 1)
            np.add.at(st.points_sum, k[ok], ego_pts[ok])
            np.add.at(st.vehicles, k[ok], 1)
            np.add.at(st.hit_vehicles, k[ok & (ego_pts > 0)], 1)
            x0, y0, _, x1, y1, _ = pc_range
            inside = not_ego & (centres[:, 0] > x0) & (centres[:, 0] < x1) & (centres[:, 1] > y0) & (centres[:, 1] < y1)
            st.in_range += int(inside.sum())
            st.seen_ego += int((inside & (ego_pts > 0)).sum())
            st.seen_any += int((inside & (tr.lidar_hits.max(axis=0) > 0)).sum())
            vis = not_ego & (tr.camera_pixels[0] >= min_pixels)
            st.camera_visible += int(vis.sum())
            st.camera_visible_sparse += int((vis & (ego_pts < 5)).sum())
            st.frames += 1
    return st


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bm2cp.sim.stats", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--preset", default="opv2v-lite")
    p.add_argument("--scenarios", type=int, default=4)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--seed", type=int, default=100)
    p.add_argument("overrides", nargs="*")
    args = p.parse_args(argv)
    cfg = load_sim_config(args.preset, args.overrides)
    print(f"preset {cfg.name}, seed {args.seed}, {args.scenarios} scenarios x {args.frames} frames")
    print(collect(cfg, seed=args.seed, scenarios=args.scenarios, frames=args.frames).report())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
