"""Data loading against the training step, on simulated frames (issue #14's target: the loader with
``num_workers=1`` delivers batches at least 2x as fast as the model trains on them, so the step never waits).

    .venv/bin/python benchmarks/bench_loading.py                          # a tiny opv2v-lite split, simulated
    .venv/bin/python benchmarks/bench_loading.py --data data/opv2v-lite --batches 20 --methods lite-bm2cp

For each experiment: the training loader (augmentation on, the experiment's modalities and batch size) is
iterated for ``--batches`` batches with ``num_workers`` 0 and 1, and the model takes ``--steps`` training steps
(forward + loss + backward + Adam) on the first batches, one torch thread each (the CPU training setting).
Printed: seconds per batch of each loader, seconds per step, and the ratio step / loader; with ``num_workers=1``
the ratio is how many times faster than the step the background worker prepares the next batch (>= 2 meets the
target). Without ``--data`` one train scenario of ``--frames`` frames is simulated into a temporary folder.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import torch
from torch.utils.data import DataLoader, RandomSampler

from bm2cp import cli
from bm2cp.commands.train import resolve_config
from bm2cp.engine.builders import build_collate, build_dataset, build_model, model_modalities
from bm2cp.engine.experiment import load_experiment


def seconds_per_batch(dataset, *, collate, batch_size: int, workers: int, batches: int) -> float:
    """Median wall time between consecutive batches of a loader drawing frames at random (with replacement, so
    no epoch restart falls inside the timing); the first batch (worker start-up) is excluded."""
    sampler = RandomSampler(dataset, replacement=True, num_samples=(batches + 1) * batch_size,
                            generator=torch.Generator().manual_seed(0))
    it = iter(DataLoader(dataset, batch_size=batch_size, sampler=sampler, collate_fn=collate, num_workers=workers))
    next(it)
    times = []
    for _ in range(batches):
        t = time.perf_counter()
        next(it)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def seconds_per_step(model, batches: list) -> float:
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    model.train()
    times = []
    for i, batch in enumerate(batches):
        t = time.perf_counter()
        loss = model.loss(model(batch), batch)
        opt.zero_grad(set_to_none=True)
        loss.total.backward()
        opt.step()
        if i:  # the first step warms up the allocator
            times.append(time.perf_counter() - t)
    return statistics.median(times)


def simulate(out: Path, frames: int) -> Path:
    rc = cli.main(["simulate", "--preset", "opv2v-lite", "--out", str(out), "--scenarios", "train=1",
                   "--frames", str(frames), "--seed", "7"])
    if rc:
        raise SystemExit(f"bm2cp simulate into {out} failed (exit {rc})")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, default=None, help="a simulated or real dataset root (default: simulate)")
    ap.add_argument("--frames", type=int, default=8, help="frames of the simulated scenario (without --data)")
    ap.add_argument("--methods", default="lite-attention,lite-bm2cp")
    ap.add_argument("--batches", type=int, default=8, help="timed batches per loader")
    ap.add_argument("--steps", type=int, default=3, help="timed training steps per model")
    args = ap.parse_args()
    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as tmp:
        root = args.data if args.data is not None else simulate(Path(tmp) / "opv2v-lite", args.frames)
        print(f"data {root if args.data else 'simulated: 1 train scenario x %d frames' % args.frames}; "
              f"one torch thread; medians")
        for name in filter(None, args.methods.split(",")):
            cfg = load_experiment(resolve_config(name), [f"data.root={root}"])
            torch.manual_seed(0)
            model = build_model(cfg)
            data = build_dataset(cfg, cfg.data.train_split, training=True, modalities=model_modalities(model))
            collate, bs = build_collate(cfg), cfg.optim.batch_size
            load = {w: seconds_per_batch(data, collate=collate, batch_size=bs, workers=w, batches=args.batches)
                    for w in (0, 1)}
            batches = [collate([data[(i * bs + j) % len(data)] for j in range(bs)]) for i in range(args.steps + 1)]
            step = seconds_per_step(model, batches)
            print(f"{name:<16} batch of {bs}: load {load[0]:6.3f} s (num_workers=0)  {load[1]:6.3f} s "
                  f"(num_workers=1)  train step {step:6.3f} s  step / load(1 worker) {step / load[1]:6.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
