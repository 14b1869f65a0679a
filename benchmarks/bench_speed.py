"""Speed of the optimised LiDAR / head paths against their reference implementations (``reference_impl.py``),
old and new interleaved in one run, medians, one thread by default (the CPU training setting of issue #14).

    .venv/bin/python benchmarks/bench_speed.py [--threads 1] [--reps 5] [--points 15000] [--models no_fusion,bm2cp]

- Voxeliser: one 120k-point cloud (uniform over a box larger than the lite range) on the lite pillar grid, 32
  points / 32000 pillars; also spconv 2.x's CPU ``PointToVoxel`` when ``spconv`` is importable (optional: it is
  not a dependency of the project; ``pip install --no-deps spconv==2.3.8 cumm==0.8.2`` then
  ``pip install ccimport fire pccm pybind11`` keeps the installed torch), with a check that its pillars equal ours.
- Fusion stage (``receive_bev`` + ``AttentionFusion``, forward + backward) of 2 samples x 3 agents, 96 channels on
  the lite head grid, collaborators sending a random quarter of their cells from yawed poses.
- Training step (forward + loss + backward + Adam step) and eval latency (forward + decoding) of lite models on
  2 samples x 3 agents (``bench_train``'s synthetic frame: ``--points`` uniform points per agent, cameras for
  camera models). The reference run swaps ``reference_code()`` in; weights and optimiser state are restored
  before every timed step, so both variants time the same computation.
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_train import synthetic_sample  # noqa: E402
from reference_impl import reference_code, voxelize as reference_voxelize  # noqa: E402

from bm2cp.data.collate import Collator  # noqa: E402
from bm2cp.data.voxelize import voxelize  # noqa: E402
from bm2cp.geometry.poses import pose_from_xyz_yaw  # noqa: E402
from bm2cp.models.comm.message import pack_bev  # noqa: E402
from bm2cp.models.fusion.attention import AttentionFusion  # noqa: E402
from bm2cp.models.parts import AgentFeatures, CommOutput  # noqa: E402
import bm2cp.models.collaboration as collaboration  # noqa: E402
from bm2cp.models.config import detector_config  # noqa: E402
from bm2cp.models.zoo import build_model  # noqa: E402


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def _report(name: str, times: dict[str, list[float]], unit: float, label: str) -> None:
    med = {k: statistics.median(v) * unit for k, v in times.items()}
    cols = "  ".join(f"{k} {v:8.2f}" for k, v in med.items())
    ratio = med["old"] / med["new"]
    extra = f"  new/spconv {med['new'] / med['spconv']:.2f}" if "spconv" in med else ""
    print(f"{name:<22} {label}: {cols}  old/new {ratio:5.2f}x{extra}")


def bench_voxelize(reps: int) -> None:
    grid = detector_config({"scale": "lite"}).grid.spec()
    rng = np.random.default_rng(0)
    lo, hi = np.array(grid.pc_range[:3]), np.array(grid.pc_range[3:])
    pts = torch.from_numpy(rng.uniform([*(lo - [8, 4, 0.5]), 0], [*(hi + [8, 4, 0.5]), 1], (120_000, 4))
                           .astype(np.float32))
    kw = dict(grid=grid, max_points=32, max_voxels=32000)
    fns = {"old": lambda: reference_voxelize([pts], **kw), "new": lambda: voxelize([pts], **kw)}
    try:
        from spconv.pytorch.utils import PointToVoxel

        gen = PointToVoxel(vsize_xyz=list(grid.voxel_size), coors_range_xyz=list(grid.pc_range),
                           num_point_features=4, max_num_voxels=32000, max_num_points_per_voxel=32)
        fns["spconv"] = lambda: gen(pts)
        vox, coords, num = gen(pts)
        ours = voxelize([pts], **kw)
        same = (torch.equal(coords.long(), ours.coords[:, 1:]) and torch.equal(vox, ours.features)
                and torch.equal(num.long(), ours.num_points))
        print(f"spconv PointToVoxel: same pillars in the same order: {same}")
    except ImportError:
        print("spconv not importable: voxeliser timed against the reference only")
    times = {k: [] for k in fns}
    for _ in range(reps * 4):
        for k, fn in fns.items():
            times[k].append(_timed(fn))
    _report("voxelize 120k points", times, 1e3, "ms")


def bench_fusion_stage(reps: int) -> None:
    torch.manual_seed(0)
    grid = detector_config({"scale": "lite"}).grid.spec()
    c, ny, nx = 96, grid.ny, grid.nx
    fusion = AttentionFusion(channels=c, heads=4)
    bev = torch.relu(torch.randn(6, c, ny, nx))
    sent = torch.rand(6, 1, ny, nx) < 0.25
    to_ego = torch.stack([torch.tensor(pose_from_xyz_yaw(10.0 * (a % 3), 2.0 * (a % 3), 0.0, 0.3 * (a % 3)),
                                       dtype=torch.float32) for a in range(6)])
    record_len = torch.tensor([3, 3])

    def run() -> None:
        x = bev.clone().requires_grad_(True)
        msgs = [[pack_bev(sender=j, receiver=0, features=x[s + j], mask=sent[s + j], transform=to_ego[s + j])
                 for j in (1, 2)] for s in (0, 3)]
        feats = AgentFeatures(bev=x, grid=grid, valid=torch.ones(6, dtype=torch.bool), occupancy=torch.ones(6, 1, ny, nx))
        maps, mask = collaboration.receive_bev(feats, CommOutput(mask=sent.float(), messages=msgs), record_len)
        fusion(maps, mask, record_len).square().mean().backward()

    times = {"old": [], "new": []}
    for _ in range(reps * 2):
        for variant in ("old", "new"):
            with reference_code() if variant == "old" else contextlib.nullcontext():
                times[variant].append(_timed(run))
    _report("fusion stage fwd+bwd", times, 1e3, "ms")


def bench_model(name: str, reps: int, points: int) -> None:
    torch.manual_seed(0)
    model = build_model(name, {"scale": "lite"})
    cams = getattr(model, "modalities", "lidar") != "lidar"
    hw = (128, 256)
    rng = np.random.default_rng(0)
    batch = Collator(image_hw=hw)([synthetic_sample(rng, points=points, cameras=cams, hw=hw) for _ in range(2)])
    frame = Collator(image_hw=hw)([synthetic_sample(rng, points=points, cameras=cams, hw=hw)])
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    model.train()
    model.loss(model(batch), batch).total.backward()
    opt.step()  # Adam state exists from here on, so every timed step does the same work
    state, opt_state = copy.deepcopy(model.state_dict()), copy.deepcopy(opt.state_dict())

    def step() -> float:
        model.load_state_dict(state)
        opt.load_state_dict(opt_state)
        torch.manual_seed(1)
        t = time.perf_counter()
        loss = model.loss(model(batch), batch)
        opt.zero_grad(set_to_none=True)
        loss.total.backward()
        opt.step()
        return time.perf_counter() - t

    def infer() -> None:
        with torch.no_grad():
            model.postprocess(model(frame), frame)

    train, latency = {"old": [], "new": []}, {"old": [], "new": []}
    for _ in range(reps):
        for variant in ("old", "new"):
            ctx = reference_code() if variant == "old" else contextlib.nullcontext()
            with ctx:
                model.train()
                train[variant].append(step())
                model.eval()
                latency[variant].append(_timed(infer))
    model.load_state_dict(state)
    _report(f"{name} train step", train, 1.0, "s ")
    _report(f"{name} latency", latency, 1e3, "ms")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--reps", type=int, default=5, help="interleaved old/new repetitions (voxeliser: 4x)")
    ap.add_argument("--points", type=int, default=15000, help="points per agent in the model batches")
    ap.add_argument("--models", default="no_fusion,attention,bm2cp")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    print(f"torch threads {torch.get_num_threads()}; medians of {args.reps} interleaved repetitions")
    bench_voxelize(args.reps)
    bench_fusion_stage(args.reps)
    for name in filter(None, args.models.split(",")):
        bench_model(name, args.reps, args.points)
    return 0


if __name__ == "__main__":
    sys.exit(main())
