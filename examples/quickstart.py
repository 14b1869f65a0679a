"""Quick start with the Python API (bm2cp.api): simulate a small synthetic V2X dataset, evaluate a packaged
model on it, train a method for a short while and evaluate the run.

    python examples/quickstart.py --out runs/quickstart
    python examples/quickstart.py --out runs/quickstart --scenarios train=1,validate=1,test=1 --frames 3 --steps 1

Each step is the library path of one command: ``bm2cp simulate``, ``bm2cp eval``, ``bm2cp train``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bm2cp import api


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("runs/quickstart"), help="output folder")
    parser.add_argument("--scenarios", default="train=2,validate=1,test=1", help="scenarios per split")
    parser.add_argument("--frames", type=int, default=8, help="frames per scenario")
    parser.add_argument("--method", default="attention", help="the lite method to train (lite-<method>)")
    parser.add_argument("--epochs", type=int, default=1, help="training epochs")
    parser.add_argument("--steps", type=int, default=None,
                        help="train on only 2 x STEPS frames of the train split (quick runs)")
    args = parser.parse_args(argv)

    # 1. A synthetic OPV2V-like dataset (LiDAR and cameras on every connected vehicle).
    scenarios = {k: int(v) for k, v in (item.split("=") for item in args.scenarios.split(","))}
    data = api.simulate(args.out / "data", scenarios=scenarios, frames=args.frames, seed=0)

    # 2. Packaged weights: the single-vehicle baseline, evaluated on the new test split.
    packaged = api.load_model("lite-no_fusion")
    print(f"packaged lite-no_fusion: {sum(p.numel() for p in packaged.model.parameters()):,} parameters, "
          f"trained {packaged.config.optim.epochs} epochs")
    report = api.evaluate("lite-no_fusion", data_root=data, out=args.out / "eval" / "no_fusion.yaml", bootstrap=0)
    print(report.table)

    # 3. Fine-tune a collaborative method from its packaged weights on the new data (at a tenth of the packaged
    #    schedule's rate, as `bm2cp demo` does), then evaluate its best checkpoint. Without packaged weights
    #    the method trains from scratch, which a short schedule leaves near 0 AP.
    overrides = [f"data.root={data.resolve()}", f"optim.epochs={args.epochs}", "data.num_workers=0",
                 "run.progress=false"]
    if f"lite-{args.method}" in api.pretrained():
        lr = api.experiment(f"lite-{args.method}").optim.lr
        overrides += [f"model.init_from={api.pretrained_weights(f'lite-{args.method}')}", f"optim.lr={lr / 10}"]
    if args.steps is not None:
        overrides.append(f"data.max_frames={2 * args.steps}")
    cfg = api.experiment(f"lite-{args.method}", overrides=overrides)
    summary = api.train(cfg, out=args.out / "runs" / args.method)
    print(f"trained {summary.state.step} steps into {summary.run_dir}")
    report = api.evaluate(summary.run_dir, bootstrap=0)
    print(report.table)
    ap = report.result["ap"]
    print(f"{args.method}: AP@0.5 {100 * ap['0.5']:.2f} after {summary.state.step} steps ({report.result_path})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
