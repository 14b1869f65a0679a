"""Probe of the lite ``disconet`` model: parameters, inference latency, and whether its per-cell edge weights
move away from uniform in a short two-stage training.

Latency: forward + postprocess in eval mode on the synthetic 3-agent frame of benchmarks/bench_detector.py
(30000 points per agent), median of ``--iters`` after 2 warm-ups, next to ``attention`` (same frame, same
process). Edge weights: on a seeded batch (tests/models/models_synth.py scenes on the lite grid, ``--agents``
per sample), an ``early`` teacher is trained ``--steps`` Adam steps, frozen, and a student trained as many steps
with the distillation loss (the two stages of ``bm2cp train lite-early`` / ``lite-disconet`` in miniature).
For the fresh and the trained student it prints, over the cells that two or more agents hold, the ego's weight
against the uniform 1 / n, the mean |A_j - 1/n| and the share of cells whose edge logits are all 0 (the final
ReLU: then the weights are exactly uniform). Run::

    OMP_NUM_THREADS=1 .venv/bin/python experiments/disconet_probe.py
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "models"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_detector import make_batch as bench_batch, synthetic_sample  # noqa: E402
from models_synth import make_batch, make_sample  # noqa: E402

from bm2cp.models.comm.receive import receive_bev  # noqa: E402
from bm2cp.models.config import detector_config  # noqa: E402
from bm2cp.models.distill import DistillationLoss  # noqa: E402
from bm2cp.models.zoo import build_model  # noqa: E402

NO_TEACHER = {"scale": "lite", "distill": {"weight": 0.0}}


def latency_ms(name: str, iters: int) -> float:
    torch.manual_seed(0)
    pc_range = detector_config({"scale": "lite"}).grid.pc_range
    frame = bench_batch([synthetic_sample(np.random.default_rng(0), pc_range, 30000)])
    model = build_model(name, NO_TEACHER if name == "disconet" else {"scale": "lite"}).eval()
    times = []
    with torch.no_grad():
        for i in range(iters + 2):
            t = time.perf_counter()
            model.postprocess(model(frame), frame)
            if i >= 2:
                times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


@torch.no_grad()
def weight_stats(model, batch) -> dict[str, float]:
    """Edge-weight statistics over the cells two or more agents hold (eval mode)."""
    model.eval()
    feats, _ = model.encode(batch.points, batch)
    comm = model.communication(feats, record_len=batch.record_len, to_ego=batch.to_ego, confidence=None)
    maps, mask = receive_bev(feats, comm, batch.record_len)
    weights, _ = model.fusion.edge_weights(maps, mask, batch.record_len)  # (B, A, 1, H, W)
    present = weights > 0
    n = present.sum(1, keepdim=True)
    shared = (n >= 2).squeeze(1).squeeze(1)  # (B, H, W)
    uniform = 1.0 / n.clamp(min=1).float()
    ego = weights[:, 0, 0][shared]
    dev = ((weights - uniform).abs() * present).sum(1)[:, 0][shared] / n[:, 0, 0][shared]
    exactly_uniform = ((weights - uniform).abs() * present).amax(1)[:, 0][shared] < 1e-6
    model.train()
    return {"cells": int(shared.sum()), "ego_mean": float(ego.mean()),
            "ego_uniform": float(uniform[:, 0, 0][shared].mean()),
            "ego_p10": float(ego.quantile(0.1)), "ego_p90": float(ego.quantile(0.9)), "mean_abs_dev": float(dev.mean()),
            "uniform_share": float(exactly_uniform.float().mean())}


def train(model, batch, steps: int, lr: float) -> dict[str, float]:
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    model.train()
    for _ in range(steps):
        loss = model.loss(model(batch), batch)
        opt.zero_grad()
        loss.total.backward()
        opt.step()
    return loss.terms


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--agents", type=int, default=3)
    ap.add_argument("--samples", type=int, default=4)
    ap.add_argument("--iters", type=int, default=10)
    args = ap.parse_args()
    torch.set_num_threads(1)
    for name in ("disconet", "attention"):
        model = build_model(name, NO_TEACHER if name == "disconet" else {"scale": "lite"})
        extra = f" (fusion {sum(p.numel() for p in model.fusion.parameters()):,})"
        print(f"{name}: {sum(p.numel() for p in model.parameters()):,} parameters{extra}; latency "
              f"{latency_ms(name, args.iters):.1f} ms (3 agents, 1 thread, forward + postprocess)")

    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=args.agents, num_boxes=8, extent=(40.0, 20.0))
                        for _ in range(args.samples)])
    torch.manual_seed(0)
    teacher = build_model("early", {"scale": "lite"})
    t0 = time.perf_counter()
    terms = train(teacher, batch, args.steps, args.lr)
    print(f"teacher (early), {args.steps} steps in {time.perf_counter() - t0:.0f} s: "
          + ", ".join(f"{k} {v:.3f}" for k, v in terms.items() if k in ("cls", "reg", "total")))
    torch.manual_seed(0)
    student = build_model("disconet", NO_TEACHER)
    student.aux_loss = DistillationLoss(teacher=teacher, weight=detector_config({"scale": "lite"}).distill.weight,
                                        grid=student.head.grid, channels=student.fusion.out_channels)
    print("fresh student:   ", {k: round(v, 4) for k, v in weight_stats(student, batch).items()})
    t0 = time.perf_counter()
    terms = train(student, batch, args.steps, args.lr)
    print(f"student, {args.steps} steps in {time.perf_counter() - t0:.0f} s: "
          + ", ".join(f"{k} {v:.3f}" for k, v in terms.items() if k in ("cls", "reg", "distill", "total")))
    print("trained student: ", {k: round(v, 4) for k, v in weight_stats(student, batch).items()})
    return 0


if __name__ == "__main__":
    sys.exit(main())
