"""Train a collaborative detector from an experiment config.

CONFIG is a YAML file or the name of a packaged experiment (e.g. ``lite-bm2cp``, see
bm2cp/configs/experiments/). KEY=VALUE items override config entries (YAML values):

    bm2cp train lite-bm2cp optim.epochs=5 data.root=data/opv2v-lite --out runs/bm2cp
    bm2cp train runs/bm2cp/config.yaml --out runs/bm2cp --resume      # continue after an interruption
    torchrun --nproc_per_node=4 -m bm2cp.cli train full-bm2cp-opv2v data.root=/data/OPV2V
    bm2cp train my-experiment.yaml --import my_package.fusion   # a method or part of another package

The run folder receives config.yaml (the resolved config), metrics.jsonl, train.log, tensorboard/ and
checkpoints/ (safetensors weights + training state; best.json points at the best validation AP). --resume
continues from the last checkpoint exactly where it was written (same batches, same random draws), also
after a kill -9. Under torchrun every process trains a DistributedSampler shard (NCCL on GPUs, gloo on CPU);
rank 0 logs and writes checkpoints; optim.batch_size is per process. One process trains into a run folder at a
time (rank 0 locks it; a second train on the same folder is refused, exit 2), and no output may be one of the
inputs (the config, model.init_from, data.root).
"""

from __future__ import annotations

import argparse
import sys
from importlib import resources
from pathlib import Path

from bm2cp.commands.arguments import add_import_argument, apply_imports
from bm2cp.engine.distributed import env_dist_info
from bm2cp.engine.experiment import check_model_params, load_experiment
from bm2cp.errors import ConfigError

NAME = "train"
HELP = "train a model from an experiment config (single process or torchrun DDP)"


def packaged_configs() -> list[str]:
    folder = resources.files("bm2cp") / "configs" / "experiments"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def resolve_config(text: str) -> Path:
    """A config file path, or a packaged experiment name (with or without ``.yaml``)."""
    p = Path(text)
    if p.is_file():
        return p
    name = text[:-5] if text.endswith(".yaml") else text
    if "/" not in name and name in packaged_configs():
        return Path(str(resources.files("bm2cp") / "configs" / "experiments" / f"{name}.yaml"))
    raise ConfigError(f"{text}: no such config file, and not a packaged experiment "
                      f"(packaged: {', '.join(packaged_configs()) or 'none'})")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("config", metavar="CONFIG", help="experiment YAML file or packaged experiment name")
    parser.add_argument("overrides", nargs="*", metavar="KEY=VALUE", help="config overrides, e.g. optim.lr=1e-3")
    parser.add_argument("--out", type=Path, default=None, metavar="DIR",
                        help="run folder (default: run.out_dir, else runs/<config name>)")
    parser.add_argument("--resume", action="store_true",
                        help="continue the run in the run folder from its last checkpoint (starts fresh when "
                        "there is none)")
    add_import_argument(parser)


def run(args: argparse.Namespace) -> int:
    from bm2cp.engine.trainer import train  # the engine pulls in torch; keep `bm2cp --help` fast

    for item in args.overrides:
        if "=" not in item:
            raise ConfigError(f"argument {item!r}: expected KEY=VALUE (did you mean a flag?)")
    path = resolve_config(args.config)
    cfg = load_experiment(path, args.overrides)
    apply_imports(cfg, args.imports)
    check_model_params(cfg, str(path))  # model settings and their ranges, before anything is built
    if args.out is not None:
        cfg.run.out_dir = str(args.out)
    summary = train(cfg, run_dir=Path(cfg.run.out_dir), resume=args.resume, config_file=path)
    if env_dist_info().is_main:
        metrics = ", ".join(f"{k} {v * 100:.2f}" for k, v in summary.last_metrics.items() if k.startswith("ap@"))
        print(f"finished {summary.state.epoch} epoch(s), {summary.state.step} steps in {summary.run_dir}"
              + (f"; last validation: {metrics}" if metrics else ""), file=sys.stderr)
        if summary.best_checkpoint is not None:
            print(f"best checkpoint: {summary.best_checkpoint}", file=sys.stderr)
    return 0
