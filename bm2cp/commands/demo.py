"""The built-in default job: simulate a small synthetic V2X dataset, check it, train and compare methods.

Steps (each one a `bm2cp` subcommand, so every step can also be run by hand):
  1. `bm2cp simulate --preset opv2v-lite` writes an OPV2V-layout dataset to OUT/data (resumes if present);
  2. `bm2cp check-dataset` validates it;
  3. `bm2cp visualize` draws one frame (BEV of all agents' points + GT boxes, camera images, depth);
  4. `bm2cp train lite-METHOD` for each method (a short schedule by default; resumes if interrupted);
  5. `bm2cp eval` on the test split: AP@0.3/0.5/0.7 and communication volume per method;
  6. OUT/report.md: one table comparing the methods.

The default sizes are chosen to finish in a few minutes on 2 CPU cores; they show the pipeline working end to
end, not the accuracy of a converged model (use `--epochs`, `--scenarios` and `--frames` for that).
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from bm2cp.errors import ConfigError

NAME = "demo"
HELP = "simulate a small dataset, check it, train and evaluate methods, write a report (the default job)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("runs/demo"), help="output folder (default runs/demo)")
    parser.add_argument("--methods", default="no_fusion,bm2cp",
                        help="comma-separated methods of the zoo to train and compare (default no_fusion,bm2cp)")
    parser.add_argument("--scenarios", default="train=2,validate=1,test=1",
                        help="scenarios per split for the simulator (default train=2,validate=1,test=1)")
    parser.add_argument("--frames", type=int, default=12, help="frames per scenario (default 12)")
    parser.add_argument("--epochs", type=int, default=2, help="training epochs per method (default 2)")
    parser.add_argument("--seed", type=int, default=0, help="simulator and training seed (default 0)")
    parser.add_argument("--workers", type=int, default=1, help="simulator worker processes (default 1)")


def _step(title: str, argv: list[str]) -> None:
    from bm2cp.cli import main

    print(f"\n== {title}: bm2cp {' '.join(argv)}", flush=True)
    start = time.perf_counter()
    rc = main(argv)
    print(f"== {title}: exit {rc} after {time.perf_counter() - start:.1f} s", flush=True)
    if rc not in (0,):
        raise ConfigError(f"demo step '{title}' failed with exit code {rc} (command: bm2cp {' '.join(argv)})")


def _fmt(value: float | None, scale: float = 100.0, spec: str = ".2f") -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return format(scale * value, spec)


def run(args: argparse.Namespace) -> int:
    from bm2cp.config import read_yaml_mapping

    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    if not methods:
        raise ConfigError("--methods: name at least one method")
    out: Path = args.out
    data = out / "data"
    _step("simulate", ["simulate", "--preset", "opv2v-lite", "--out", str(data), "--scenarios", args.scenarios,
                       "--frames", str(args.frames), "--seed", str(args.seed), "--workers", str(args.workers),
                       "--no-progress"])
    _step("check", ["check-dataset", str(data), "--no-progress"])
    _step("visualize", ["visualize", str(data), "--split", "test", "--out", str(out / "pictures")])
    rows = []
    for method in methods:
        run_dir = out / "runs" / method
        _step(f"train {method}", ["train", f"lite-{method}", f"data.root={data.resolve()}",
                                  f"optim.epochs={args.epochs}", f"run.seed={args.seed}", "--out", str(run_dir),
                                  "--resume"])
        result = out / "results" / f"{method}.yaml"
        _step(f"eval {method}", ["eval", str(run_dir), "--split", "test", "--out", str(result),
                                 "--viz", "2"])
        rows.append((method, read_yaml_mapping(result)))
    lines = ["# bm2cp demo report", "",
             f"Data: `{data}` (opv2v-lite, scenarios {args.scenarios}, {args.frames} frames each); "
             f"{args.epochs} training epoch(s) per method; test split.", "",
             "| method | AP@0.3 | AP@0.5 | AP@0.7 | Comm log2 (paper) | bytes/frame (all messages) |",
             "|---|---|---|---|---|---|"]
    for method, res in rows:
        ap = res.get("ap", {})
        comm = res.get("communication", {})
        lines.append(f"| {method} | {_fmt(ap.get('0.3'))} | {_fmt(ap.get('0.5'))} | {_fmt(ap.get('0.7'))} | "
                     f"{_fmt(comm.get('log2_value_elements'), 1.0)} | {_fmt(comm.get('mean_bytes'), 1.0, '.0f')} |")
    report = out / "report.md"
    report.write_text("\n".join(lines) + "\n")
    print("\n" + "\n".join(lines))
    print(f"\nreport: {report}")
    return 0
