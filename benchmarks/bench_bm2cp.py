"""BM2CP inference latency per collaborative frame and bytes per message, at the lite scale.

    .venv/bin/python benchmarks/bench_bm2cp.py                  # 3 agents, 4 cameras each, 10 timed frames
    .venv/bin/python benchmarks/bench_bm2cp.py --frames 20 --threads 2 --variant bm2cp_depth_ego

The frame: one sample of 3 agents 8 m apart, each with a 32-beam ring LiDAR (~28.8k points: ground returns plus
walls at 15-45 m) and the OPV2V-lite 4-camera rig (256 x 192 images, focal 107.4) collated to 128 x 256 with the
intrinsics rescaled. Eval mode, no gradient, after 2 warm-up frames. Prints the median / p90 latency of a whole
frame (every agent's encoders + fusion + ego head + decoding), the median time of each stage, and the size of
every message of the frame by kind (depth messages run between all agents; BEV messages from collaborators to
the ego), with the paper's log2 volume of the BEV feature values. An untrained model's sizes depend on its
initial confidence: what it sends is dominated by hybrid cells (threshold 0).
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from collections import defaultdict

import numpy as np
import torch

from bm2cp.data.collate import Collator
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.types import AgentFrame, CameraView
from bm2cp.models.zoo import build_model

CAMERAS = [(2.5, 0.0, 1.0, 0.0), (0.0, -0.3, 1.8, -100.0), (0.0, 0.3, 1.8, 100.0), (-2.0, 0.0, 1.5, 180.0)]


def ring_lidar(rng: np.random.Generator) -> np.ndarray:
    """(N, 4) points of a 32-beam LiDAR 1.9 m high: ground hits, else a wall at a random range per azimuth."""
    elev = np.radians(np.linspace(-25.0, 2.0, 32))[:, None]
    az = np.radians(np.arange(0.0, 360.0, 0.4))[None, :]
    wall = rng.uniform(15.0, 45.0, size=az.shape)
    ground = np.where(elev < 0, 1.9 / np.tan(-np.minimum(elev, -1e-3)), np.inf)
    r = np.minimum(ground, wall / np.cos(elev)) + rng.normal(0.0, 0.02, size=(32, az.shape[1]))
    x, y, z = r * np.cos(elev) * np.cos(az), r * np.cos(elev) * np.sin(az), r * np.sin(elev)
    pts = np.stack([x, y, z, rng.uniform(0, 1, size=r.shape)], axis=-1).reshape(-1, 4)
    return pts[np.abs(pts[:, :3]).max(axis=1) < 72.0].astype(np.float32)


def camera_views(rng: np.random.Generator) -> list[CameraView]:
    k = np.array([[107.40, 0.0, 127.5], [0.0, 107.40, 95.5], [0.0, 0.0, 1.0]])
    axes = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])  # OpenCV -> LiDAR for yaw 0
    views = []
    for i, (x, y, z, yaw) in enumerate(CAMERAS):
        c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
        t = np.eye(4)
        t[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ axes
        t[:3, 3] = [x, y, z - 1.9]
        views.append(CameraView(name=f"camera{i}", image=rng.integers(0, 255, (192, 256, 3), dtype=np.uint8),
                                intrinsic=k, cam_to_lidar=t))
    return views


def frame(rng: np.random.Generator, num_agents: int) -> CooperativeSample:
    agents, to_ego = [], np.tile(np.eye(4), (num_agents, 1, 1))
    for a in range(num_agents):
        to_ego[a, 0, 3], to_ego[a, 1, 3] = 8.0 * a, 3.0 * (a % 2)
        agents.append(AgentFrame(agent_id=a, lidar_pose=to_ego[a].copy(), points=ring_lidar(rng),
                                 cameras=camera_views(rng)))
    gt = np.array([[6.0, 2.0, -1.0, 3.9, 1.6, 1.56, 0.3], [18.0, -4.0, -1.0, 4.2, 1.8, 1.5, 1.2]])
    return CooperativeSample(scenario="bench", timestamp=0, ego_id=0, agents=agents, to_ego=to_ego,
                             to_ego_clean=to_ego.copy(), gt_boxes=gt, gt_ids=np.arange(2))


def stage_timers(model: torch.nn.Module) -> dict[str, list[float]]:
    """Wall time of each top-level part per call, through forward hooks."""
    times: dict[str, list[float]] = defaultdict(list)
    for name in ("lidar_encoder", "camera_encoder", "modal_fusion", "backbone", "communication", "fusion", "head"):
        part = getattr(model, name, None)
        if part is None:
            continue
        start: list[float] = []
        part.register_forward_pre_hook(lambda m, a, s=start: s.append(time.perf_counter()))
        part.register_forward_hook(lambda m, a, o, s=start, n=name: times[n].append(time.perf_counter() - s.pop()))
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--variant", default="bm2cp", help="zoo name (bm2cp or one of its ablation variants)")
    parser.add_argument("--agents", type=int, default=3)
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--threads", type=int, default=0, help="torch CPU threads (0 = torch's default)")
    parser.add_argument("--image-hw", type=int, nargs=2, default=(128, 256))
    args = parser.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    torch.manual_seed(0)
    model = build_model(args.variant, {"scale": "lite"}).to(device).eval()
    rng = np.random.default_rng(0)
    batch = Collator(image_hw=tuple(args.image_hw))([frame(rng, args.agents)]).to(device)
    print(f"{args.variant} lite on {device}, torch threads {torch.get_num_threads()}, {args.agents} agents, "
          f"{sum(int(p.shape[0]) for p in batch.points) // args.agents} points/agent, 4 cameras "
          f"{args.image_hw[0]}x{args.image_hw[1]}/agent, {sum(p.numel() for p in model.parameters())} parameters")
    times = stage_timers(model)
    totals: list[float] = []
    per_stage: dict[str, list[float]] = defaultdict(list)
    with torch.no_grad():
        for i in range(args.frames + 2):
            for v in times.values():
                v.clear()
            t0 = time.perf_counter()
            out = model(batch)
            model.postprocess(out, batch)
            if device.type == "cuda":
                torch.cuda.synchronize()
            if i >= 2:
                totals.append(time.perf_counter() - t0)
                for k, v in times.items():
                    per_stage[k].append(sum(v))
    totals.sort()
    p90 = totals[min(len(totals) - 1, int(math.ceil(0.9 * len(totals))) - 1)]
    print(f"frame latency: median {1e3 * statistics.median(totals):.1f} ms, p90 {1e3 * p90:.1f} ms "
          f"over {len(totals)} frames")
    for k, v in per_stage.items():
        print(f"  {k:<15} median {1e3 * statistics.median(v):7.1f} ms")
    by_kind: dict[str, list] = defaultdict(list)
    for m in out.messages[0]:
        by_kind[m.kind].append(m)
    for kind, msgs in sorted(by_kind.items()):
        b = [m.num_bytes for m in msgs]
        e = [m.num_elements for m in msgs]
        print(f"{kind} messages: {len(msgs)}, bytes/message mean {statistics.mean(b):.0f} (min {min(b)}, max {max(b)}),"
              f" elements/message mean {statistics.mean(e):.0f}")
    bev = [m for m in by_kind.get("bev", []) if m.receiver == 0]
    if bev:
        vals = [m.num_value_elements for m in bev]
        cells = [int(m.indices.numel()) for m in bev]
        vol = [math.log2(v) if v else 0.0 for v in vals]
        print(f"bev to ego: cells/message mean {statistics.mean(cells):.0f} of {out.comm_mask.shape[-1] * out.comm_mask.shape[-2]},"
              f" log2 |F|_0 per message mean {statistics.mean(vol):.2f}")


if __name__ == "__main__":
    main()
