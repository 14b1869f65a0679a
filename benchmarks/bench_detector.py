"""Detector speed per fusion method: inference latency per collaborative frame (3 agents), training samples/s,
peak memory, and what each frame transmits.

    .venv/bin/python benchmarks/bench_detector.py [--scale lite] [--methods a,b] [--device cpu|cuda]
        [--points 30000] [--iters 10] [--batch 2] [--threads N] [--params JSON]

Each method runs in its own subprocess so that its peak memory (CPU: max RSS; CUDA: max allocated) is its own.
Input: a synthetic frame of 3 agents, ``--points`` points each (ground + car surfaces, 20 cars) inside the
scale's range. The models are untrained, so where2comm's selection (and late fusion's box count) is not
representative of a trained model's communication. Latency = forward + postprocess, eval mode, median over
``--iters`` after 2 warm-ups. Training = forward + loss + backward + Adam step on ``--batch`` samples of 3 agents.
V2X-ViT reads the batch's node types and delays: the synthetic batch has vehicles only, delay 0. DiscoNet trains
without its teacher (``METHOD_PARAMS``).
"""

from __future__ import annotations

import argparse
import json
import math
import resource
import statistics
import subprocess
import sys
import time

import numpy as np
import torch

from bm2cp.data.sample import Batch
from bm2cp.eval.comm_volume import log2_volume
from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.config import detector_config
from bm2cp.models.zoo import build_model

METHODS = ["no_fusion", "late", "early", "fcooper", "concat", "attention", "where2comm", "when2com", "v2vnet",
           "disconet", "cobevt", "v2xvit"]

#: Per-method parameters over the scale's preset. DiscoNet's student trains without its early-fusion teacher
#: (``distill.weight`` 0): the benchmark has no trained teacher, so its training step leaves out the teacher's
#: no-grad forward (about an ``early`` inference, the latency column's early row) and the KL term.
METHOD_PARAMS = {"disconet": {"distill": {"weight": 0.0}}}


def synthetic_sample(rng: np.random.Generator, pc_range: list[float], n_points: int, n_agents: int = 3):
    """Points (own frames), agent -> ego transforms and GT of one frame with 20 cars."""
    x0, y0, _, x1, y1, _ = pc_range
    n_box = 20
    boxes = np.stack([rng.uniform(x0 + 5, x1 - 5, n_box), rng.uniform(y0 + 3, y1 - 3, n_box), np.full(n_box, -1.0),
                      np.full(n_box, 3.9), np.full(n_box, 1.6), np.full(n_box, 1.56), rng.uniform(-math.pi, math.pi, n_box)], 1)
    car = n_points // 3
    idx = rng.integers(0, n_box, car)
    local = rng.uniform(-0.5, 0.5, (car, 3)) * boxes[idx, 3:6]
    c, s = np.cos(boxes[idx, 6]), np.sin(boxes[idx, 6])
    car_pts = np.stack([c * local[:, 0] - s * local[:, 1], s * local[:, 0] + c * local[:, 1], local[:, 2]], 1) + boxes[idx, :3]
    ground = np.stack([rng.uniform(x0, x1, n_points - car), rng.uniform(y0, y1, n_points - car),
                       np.full(n_points - car, -1.78)], 1)
    world = np.concatenate([car_pts, ground])
    points, to_ego = [], []
    for a in range(n_agents):
        t = np.eye(4) if a == 0 else pose_from_xyz_yaw(rng.uniform(-20, 20), rng.uniform(-8, 8), 0, rng.uniform(-1, 1))
        loc = (world - t[:3, 3]) @ t[:3, :3]
        points.append(torch.from_numpy(np.concatenate([loc, rng.uniform(0, 1, (len(loc), 1))], 1).astype(np.float32)))
        to_ego.append(t)
    return points, torch.tensor(np.stack(to_ego), dtype=torch.float32), torch.tensor(boxes, dtype=torch.float32)


def make_batch(samples) -> Batch:
    points = [p for s in samples for p in s[0]]
    return Batch(record_len=torch.tensor([len(s[0]) for s in samples]), to_ego=torch.cat([s[1] for s in samples]),
                 points=points, cameras=None, has_lidar=torch.ones(len(points), dtype=torch.bool),
                 has_camera=torch.zeros(len(points), dtype=torch.bool), gt_boxes=[s[2] for s in samples])


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize()


def run_one(method: str, args: argparse.Namespace) -> dict:
    device = torch.device(args.device)
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    pc_range = detector_config({"scale": args.scale}).grid.pc_range
    model = build_model(method, {"scale": args.scale, **METHOD_PARAMS.get(method, {}), **json.loads(args.params)})
    model = model.to(device)
    frame = make_batch([synthetic_sample(rng, pc_range, args.points)]).to(device)
    train = make_batch([synthetic_sample(rng, pc_range, args.points) for _ in range(args.batch)]).to(device)

    model.eval()
    times, elements, bytes_ = [], 0, 0
    with torch.no_grad():
        for i in range(args.iters + 2):
            _sync(device)
            t = time.perf_counter()
            out = model(frame)
            model.postprocess(out, frame)
            _sync(device)
            if i >= 2:
                times.append(time.perf_counter() - t)
        elements = sum(m.num_elements for m in out.messages[0])
        bytes_ = sum(m.num_bytes for m in out.messages[0])

    model.train()
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    steps = []
    for i in range(args.iters + 1):
        _sync(device)
        t = time.perf_counter()
        loss = model.loss(model(train), train)
        opt.zero_grad()
        loss.total.backward()
        opt.step()
        _sync(device)
        if i >= 1:
            steps.append(time.perf_counter() - t)
    if device.type == "cuda":
        peak_mb = torch.cuda.max_memory_allocated() / 2**20
    else:
        peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    step = statistics.median(steps)
    return {
        "method": method, "latency_ms": 1000 * statistics.median(times), "train_step_s": step,
        "train_samples_per_s": args.batch / step, "peak_mb": peak_mb, "params_M": sum(p.numel() for p in model.parameters()) / 1e6,
        "comm_elements": elements, "comm_log2": log2_volume(elements), "comm_kB": bytes_ / 1024,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", default="lite", choices=["lite", "full"])
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--device", default="cuda" if torch.cuda.is_available() else "cpu")
    ap.add_argument("--points", type=int, default=30000, help="points per agent")
    ap.add_argument("--iters", type=int, default=10)
    ap.add_argument("--batch", type=int, default=2, help="training samples per step (3 agents each)")
    ap.add_argument("--threads", type=int, default=0, help="torch CPU threads (0 = torch's default)")
    ap.add_argument("--params", default="{}", help="JSON merged over every method's preset, e.g. "
                    "'{\"fusion\": {\"v2vnet\": {\"rounds\": 2}}}'")
    ap.add_argument("--one", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.threads > 0:
        torch.set_num_threads(args.threads)
    if args.one:
        print(json.dumps(run_one(args.one, args)))
        return 0
    print(f"device {args.device}, torch threads {torch.get_num_threads()}, scale {args.scale}, "
          f"{args.points} points/agent, 3 agents/frame, train batch {args.batch}")
    for method, extra in METHOD_PARAMS.items():
        if method in args.methods.split(","):
            print(f"{method} runs with {extra}" + (" (student without its teacher)" if method == "disconet" else ""))
    print(f"{'method':<11} {'latency ms':>10} {'train step s':>12} {'samples/s':>9} {'peak MB':>8} {'params M':>8} "
          f"{'comm log2':>9} {'comm kB':>9}")
    for method in args.methods.split(","):
        cmd = [sys.executable, __file__, "--one", method] + [f"--{k}={getattr(args, k)}" for k in
                                                              ("scale", "device", "points", "iters", "batch", "threads", "params")]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            print(f"{method:<11} failed: {res.stderr.strip().splitlines()[-1] if res.stderr else res.returncode}")
            continue
        r = json.loads(res.stdout.strip().splitlines()[-1])
        print(f"{method:<11} {r['latency_ms']:>10.1f} {r['train_step_s']:>12.3f} {r['train_samples_per_s']:>9.2f} "
              f"{r['peak_mb']:>8.0f} {r['params_M']:>8.3f} {r['comm_log2']:>9.2f} {r['comm_kB']:>9.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
