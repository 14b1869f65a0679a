"""Training-engine speed: optimiser steps per second of the lite models on a synthetic batch, and the cost
of writing / reading a checkpoint (weights + Adam state + RNG states, safetensors, atomic).

    .venv/bin/python benchmarks/bench_train.py                      # every lite method, 3 timed steps each
    .venv/bin/python benchmarks/bench_train.py --methods lite-max lite-bm2cp --steps 5 --points 20000
    .venv/bin/python benchmarks/bench_train.py --methods lite-bm2cp \
        --variant wide model.params.camera.widths=[32,64,96] model.params.camera.head_channels=64

``--variant NAME KEY=VALUE ...`` (repeatable) also times each method with those config overrides, in the same
run, and prints its step time as a ratio to the method's own.

The batch: 2 samples x 3 agents, uniform points over the lite range (and 4 random 128x256 images per agent for
camera models), 2 GT cars per sample. Steps run on CUDA when present, else on the CPU threads torch uses.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from bm2cp.commands.train import packaged_configs, resolve_config
from bm2cp.data.collate import Collator
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.types import AgentFrame, CameraView
from bm2cp.engine.builders import build_model
from bm2cp.engine.checkpoint import CheckpointManager, TrainState, load_model_weights, read_training_state
from bm2cp.engine.experiment import load_experiment
from bm2cp.engine.rng import gather_rng

PRETRAINED = Path(__file__).resolve().parents[1] / "bm2cp" / "pretrained"


def synthetic_sample(rng: np.random.Generator, *, points: int, cameras: bool, hw: tuple[int, int]) -> CooperativeSample:
    h, w = hw
    k = np.array([[w / 2, 0, w / 2], [0, w / 2, h / 2], [0, 0, 1.0]])
    cam_to_lidar = np.array([[0, 0, 1, 0], [-1, 0, 0, 0], [0, -1, 0, 1.5], [0, 0, 0, 1.0]])
    agents = []
    for a in range(3):
        pts = rng.uniform([-51, -25, -2.8, 0], [51, 25, 0.8, 1], size=(points, 4)).astype(np.float32)
        views = [CameraView(name=f"camera{i}", image=rng.integers(0, 255, size=(h, w, 3), dtype=np.uint8),
                            intrinsic=k, cam_to_lidar=cam_to_lidar) for i in range(4)] if cameras else None
        pose = np.eye(4)
        pose[0, 3] = 10.0 * a
        agents.append(AgentFrame(agent_id=a, lidar_pose=pose, points=pts, cameras=views))
    to_ego = np.tile(np.eye(4), (3, 1, 1))
    to_ego[:, 0, 3] = [0.0, 10.0, 20.0]
    gt = np.array([[5, 2, -1, 3.9, 1.6, 1.5, 0.3], [15, -4, -1, 4.2, 1.8, 1.5, 1.2]])
    return CooperativeSample(scenario="bench", timestamp=0, ego_id=0, agents=agents, to_ego=to_ego,
                             to_ego_clean=to_ego.copy(), gt_boxes=gt, gt_ids=np.arange(2))


def teacher_override(name: str) -> list[str]:
    """DiscoNet's student needs its frozen early-fusion teacher: the packaged lite one (same grid and channels)."""
    if "disconet" not in name:
        return []
    return [f"model.params.distill.teacher={PRETRAINED / 'lite-early.safetensors'}"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--methods", nargs="*", default=[n for n in packaged_configs() if n.startswith("lite-")])
    parser.add_argument("--steps", type=int, default=3)
    parser.add_argument("--points", type=int, default=15000, help="points per agent")
    parser.add_argument("--variant", nargs="+", action="append", default=[], metavar=("NAME", "KEY=VALUE"),
                        help="also time each method with these overrides (repeatable)")
    args = parser.parse_args()
    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    print(f"device {device}, torch threads {torch.get_num_threads()}, {args.points} points/agent, batch 2 x 3 agents")
    rng = np.random.default_rng(0)
    runs = [(name, name, []) for name in args.methods]
    runs += [(name, f"{name}:{v[0]}", v[1:]) for name in args.methods for v in args.variant]
    base_step: dict[str, float] = {}
    for name, label, extra in runs:
        cfg = load_experiment(resolve_config(name), teacher_override(name) + list(extra))
        model = build_model(cfg).to(device)
        hw = tuple(cfg.data.image_size)
        cams = getattr(model, "modalities", "lidar") != "lidar"
        batch = Collator(image_hw=hw)([synthetic_sample(rng, points=args.points, cameras=cams, hw=hw)
                                       for _ in range(2)]).to(device)
        opt = torch.optim.Adam(model.parameters(), lr=1e-3)
        model.train()
        times = []
        for i in range(args.steps + 1):  # the first step warms up allocators / kernels
            t0 = time.perf_counter()
            out = model(batch)
            loss = model.loss(out, batch)
            opt.zero_grad(set_to_none=True)
            loss.total.backward()
            opt.step()
            if device.type == "cuda":
                torch.cuda.synchronize()
            if i:
                times.append(time.perf_counter() - t0)
        with tempfile.TemporaryDirectory() as tmp:
            mgr = CheckpointManager(directory=Path(tmp))
            t0 = time.perf_counter()
            ckpt = mgr.save(model=model, optimizer=opt, train=TrainState(step=1), rng=gather_rng(device),
                            model_name=cfg.model.name, config_yaml="")
            t_save = time.perf_counter() - t0
            t0 = time.perf_counter()
            load_model_weights(model, ckpt / "model.safetensors")
            opt.load_state_dict(read_training_state(ckpt).optimizer)
            t_load = time.perf_counter() - t0
            size = sum(f.stat().st_size for f in ckpt.iterdir()) / 2**20
        step = statistics.median(times)
        base_step.setdefault(name, step)
        n_params = sum(p.numel() for p in model.parameters())
        print(f"{label:18s} {n_params / 1e6:6.2f} M params  step {step:6.2f} s ({1 / step:5.2f} steps/s, "
              f"{step / base_step[name]:4.2f}x)  checkpoint {size:6.1f} MiB save {t_save:5.2f} s load {t_load:5.2f} s")


if __name__ == "__main__":
    main()
