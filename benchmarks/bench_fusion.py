"""Collaborative fusion modules alone: forward + backward per training step on the scale's BEV map, the
optimised code against the reference implementations of ``benchmarks/reference_impl.py``, interleaved.

    .venv/bin/python benchmarks/bench_fusion.py [--scale lite] [--methods v2xvit]
        [--reps 5] [--batch 2] [--agents 3] [--infrastructure] [--params JSON] [--threads 1]

Input: ``--batch`` samples of ``--agents`` agents, random (A, C, H, W) maps with C and (H, W) the scale's
backbone output channels and grid, random collaborator masks (the ego's all ones), delays of 0 / 1 / 2 frames.
``--infrastructure`` makes each sample's second agent an RSU (V2X-ViT's two node types, as DAIR-V2X).
Each repetition times every (method, code) pair once, in turn, so that load from other processes hits every
pair alike; the median over ``--reps`` is printed with the fusion's parameter count.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reference_impl import reference_code  # noqa: E402

from bm2cp.models.config import detector_config  # noqa: E402
from bm2cp.models.parts import AgentContext  # noqa: E402
from bm2cp.models.zoo import build_model  # noqa: E402


def inputs(model: torch.nn.Module, params: dict, args: argparse.Namespace):
    """(features, mask, record_len, context) of one training step on the backbone's output grid."""
    g = torch.Generator().manual_seed(0)
    b = detector_config(params).backbone
    ny, nx = model.lidar_encoder.grid.downsample(b.strides[0] // b.upsample_strides[0]).shape
    c = model.fusion.out_channels
    a = args.batch * args.agents
    features = torch.randn(a, c, ny, nx, generator=g).requires_grad_()
    mask = (torch.rand(a, 1, ny, nx, generator=g) > 0.4).float()
    slot = torch.arange(a) % args.agents
    infra = (slot == 1) if args.infrastructure else torch.zeros(a, dtype=torch.bool)
    context = AgentContext(is_infrastructure=infra, time_delay=(slot % 3).float())
    return features, mask, torch.full((args.batch,), args.agents), context


def step(model: torch.nn.Module, data) -> float:
    features, mask, record_len, context = data
    kw = {"context": context} if getattr(model.fusion, "needs_context", False) else {}
    t = time.perf_counter()
    out = model.fusion(features, mask, record_len, **kw)
    out.square().mean().backward()
    return time.perf_counter() - t


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", default="lite", choices=["lite", "full"])
    ap.add_argument("--methods", default="v2xvit")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--batch", type=int, default=2)
    ap.add_argument("--agents", type=int, default=3)
    ap.add_argument("--infrastructure", action="store_true")
    ap.add_argument("--params", default="{}", help="JSON merged over the preset, e.g. '{\"fusion\": {...}}'")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    params = {"scale": args.scale, **json.loads(args.params)}
    models, data = {}, {}
    for method in args.methods.split(","):
        torch.manual_seed(0)
        models[method] = build_model(method, params).train()
        data[method] = inputs(models[method], params, args)
    times = {(m, code): [] for m in models for code in ("optimised", "reference")}
    for rep in range(args.reps + 1):  # the first round warms up
        for method, model in models.items():
            for code in ("optimised", "reference"):
                if code == "reference":
                    with reference_code():
                        dt = step(model, data[method])
                else:
                    dt = step(model, data[method])
                if rep:
                    times[(method, code)].append(dt)
    print(f"threads {torch.get_num_threads()}, scale {args.scale}, batch {args.batch} x {args.agents} agents, "
          f"infrastructure {args.infrastructure}, median of {args.reps} interleaved reps, forward + backward")
    print(f"{'method':<8} {'optimised s':>11} {'reference s':>11} {'speed-up':>8} {'fusion params':>13}")
    for method, model in models.items():
        new, old = (statistics.median(times[(method, c)]) for c in ("optimised", "reference"))
        n_params = sum(p.numel() for p in model.fusion.parameters())
        print(f"{method:<8} {new:>11.3f} {old:>11.3f} {old / new:>8.2f} {n_params:>13,}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
