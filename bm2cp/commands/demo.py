"""The built-in default job: simulate a small synthetic V2X dataset, check it, train and compare methods.

Steps (each one a `bm2cp` subcommand, so every step can also be run by hand):
  1. `bm2cp simulate --preset opv2v-lite` writes an OPV2V-layout dataset to OUT/data (resumes if present);
  2. `bm2cp check-dataset` validates it;
  3. `bm2cp visualize` draws one frame (BEV of all agents' points + GT boxes, camera images, depth);
  4. `bm2cp eval` of the packaged lite weights (bm2cp/pretrained, trained on other synthetic scenes; see the
     README there) on the new test split: AP@0.3/0.5/0.7 and communication volume per method;
  5. `bm2cp train lite-METHOD` of a few methods on the new data (a short schedule by default; resumes if
     interrupted), then `bm2cp eval` of each. A method with packaged weights is fine-tuned from them
     (``model.init_from``) with the experiment stored in those weights (OUT/configs/; today's ``lite-METHOD``
     may build another architecture); ``--from-scratch`` trains ``lite-METHOD`` from random weights;
  6. OUT/report.md: one table of all of it.

The default sizes finish in about 5 minutes on 2 CPU cores. The packaged rows are the comparison of methods.
The fine-tuned rows show the training loop working end to end from trained weights: two epochs on 24 new
frames move the weights a little; in the run of 2026-12-17 they cost a few AP points on the small test split
(bm2cp 80.45 -> 75.00 AP@0.5). From scratch the same schedule leaves AP near 0; use `--epochs`,
`--scenarios` and `--frames` to train for real.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from bm2cp.errors import ConfigError
from bm2cp.output_paths import check_output_folder

PRETRAINED = Path(__file__).resolve().parent.parent / "pretrained"

#: The packaged methods the demo evaluates by default: the single-agent baseline (and late fusion of its boxes),
#: dense attention, Where2comm and BM2CP, the paper's main comparison.
DEFAULT_PRETRAINED = "no_fusion,attention,where2comm,bm2cp"

NAME = "demo"
HELP = "simulate a small dataset, check it, train and evaluate methods, write a report (the default job)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("runs/demo"), help="output folder (default runs/demo)")
    parser.add_argument("--pretrained", default=DEFAULT_PRETRAINED,
                        help="comma-separated methods whose packaged lite weights are evaluated; with no_fusion, "
                        f"late fusion of its boxes too (default {DEFAULT_PRETRAINED}; empty: none)")
    parser.add_argument("--methods", default="no_fusion,bm2cp",
                        help="comma-separated methods to train from scratch and evaluate (default no_fusion,bm2cp; "
                        "empty: none)")
    parser.add_argument("--scenarios", default="train=2,validate=1,test=1",
                        help="scenarios per split for the simulator (default train=2,validate=1,test=1)")
    parser.add_argument("--frames", type=int, default=12, help="frames per scenario (default 12)")
    parser.add_argument("--epochs", type=int, default=2, help="training epochs per method (default 2)")
    parser.add_argument("--from-scratch", action="store_true",
                        help="train every method from random weights (default: fine-tune from packaged weights "
                        "where they exist)")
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


#: Fine-tuning runs at this fraction of the packaged schedule's peak learning rate, so that a couple of epochs
#: on a few dozen frames adapt the trained weights instead of overwriting them.
FINE_TUNE_LR_FACTOR = 0.1


def _fine_tune_lr(method: str) -> float:
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.experiment import load_experiment

    return FINE_TUNE_LR_FACTOR * load_experiment(resolve_config(f"lite-{method}")).optim.lr


def _fmt(value: float | None, scale: float = 100.0, spec: str = ".2f") -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return format(scale * value, spec)


def _packaged_config(weights: Path, folder: Path) -> Path:
    """The experiment the packaged ``weights`` were trained with (their stored config), written to ``folder``:
    fine-tuning starts from the packaged model, whose architecture may differ from today's ``lite-<m>``."""
    from bm2cp.engine.checkpoint import read_model_metadata

    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{weights.stem}.yaml"
    path.write_text(read_model_metadata(weights)["config"])
    return path


def run(args: argparse.Namespace) -> int:
    from bm2cp.config import read_yaml_mapping

    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    pretrained = [m.strip() for m in args.pretrained.split(",") if m.strip()]
    missing = [m for m in pretrained if not (PRETRAINED / f"lite-{m}.safetensors").is_file()]
    if missing:
        have = sorted(p.stem[len("lite-"):] for p in PRETRAINED.glob("lite-*.safetensors"))
        raise ConfigError(f"--pretrained: no packaged weights for {missing}; packaged: {have}")
    if not methods and not pretrained:
        raise ConfigError("--methods and --pretrained are both empty: nothing to do")
    out: Path = args.out
    check_output_folder(out, "--out")  # before the first step, not as a failure of the simulate step
    data = out / "data"
    _step("simulate", ["simulate", "--preset", "opv2v-lite", "--out", str(data), "--scenarios", args.scenarios,
                       "--frames", str(args.frames), "--seed", str(args.seed), "--workers", str(args.workers),
                       "--no-progress"])
    _step("check", ["check-dataset", str(data), "--no-progress"])
    _step("visualize", ["visualize", str(data), "--split", "test", "--out", str(out / "pictures")])
    rows = []
    for method in pretrained:
        result = out / "results" / f"pretrained-{method}.yaml"
        _step(f"eval packaged {method}", ["eval", str(PRETRAINED / f"lite-{method}.safetensors"),
                                          f"data.root={data.resolve()}", "--split", "test", "--out", str(result)])
        rows.append((f"{method} (packaged weights)", read_yaml_mapping(result)))
        if method == "no_fusion":  # late fusion needs no weights of its own: the single-agent boxes are sent
            result = out / "results" / "pretrained-late.yaml"
            _step("eval packaged no_fusion as late fusion",
                  ["eval", str(PRETRAINED / "lite-no_fusion.safetensors"), f"data.root={data.resolve()}",
                   "--split", "test", "--fusion", "late", "--out", str(result)])
            rows.append(("late (packaged no_fusion weights, boxes sent)", read_yaml_mapping(result)))
    for method in methods:
        run_dir = out / "runs" / method
        packaged = PRETRAINED / f"lite-{method}.safetensors"
        init = [] if args.from_scratch or not packaged.is_file() else [f"model.init_from={packaged}",
                                                                       f"optim.lr={_fine_tune_lr(method)}"]
        experiment = f"lite-{method}" if not init else str(_packaged_config(packaged, out / "configs"))
        _step(f"train {method}", ["train", experiment, f"data.root={data.resolve()}",
                                  f"optim.epochs={args.epochs}", f"run.seed={args.seed}", *init, "--out",
                                  str(run_dir), "--resume"])
        result = out / "results" / f"{method}.yaml"
        _step(f"eval {method}", ["eval", str(run_dir), "--split", "test", "--out", str(result),
                                 "--viz", "2"])
        how = "fine-tuned here from the packaged weights" if init else "trained here from scratch"
        rows.append((f"{method} ({how}, {args.epochs} epochs)", read_yaml_mapping(result)))
    lines = ["# bm2cp demo report", "",
             f"Data: `{data}` (opv2v-lite, scenarios {args.scenarios}, {args.frames} frames each); "
             "test split. Packaged weights: see bm2cp/pretrained/README.md.", "",
             "| method | AP@0.3 | AP@0.5 | AP@0.7 | Comm log2 L0 (paper) | bytes/frame (all messages) |",
             "|---|---|---|---|---|---|"]
    for method, res in rows:
        ap = res.get("ap", {})
        comm = res.get("communication", {})
        lines.append(f"| {method} | {_fmt(ap.get('0.3'))} | {_fmt(ap.get('0.5'))} | {_fmt(ap.get('0.7'))} | "
                     f"{_fmt(comm.get('log2_l0'), 1.0)} | {_fmt(comm.get('mean_bytes'), 1.0, '.0f')} |")
    report = out / "report.md"
    report.write_text("\n".join(lines) + "\n")
    print("\n" + "\n".join(lines))
    print(f"\nreport: {report}")
    return 0
