"""Generate a synthetic V2X dataset (OPV2V or DAIR-V2X-C layout) from the built-in world simulator.

Examples:
  bm2cp simulate --preset opv2v-lite --out data/sim --scenarios train=12,validate=3,test=4 --frames 40
  bm2cp simulate --preset dair-lite --out data/dair --scenarios 5 --split test --frames 20 --workers 2
  bm2cp simulate --preset opv2v-lite --out data/sim --scenarios 8 --shard 0/2 lidar.channels=16

Presets: opv2v-lite, dair-lite (CPU scale), opv2v, dair (the real datasets' sensor settings), v2xset-lite
(with roadside units), or a YAML file; trailing KEY=VALUE arguments override preset fields. An interrupted
run resumes: finished scenarios are skipped, unfinished ones regenerated. Same seed -> same data; the splits
use disjoint seed streams.
"""

from __future__ import annotations

import argparse

from bm2cp.errors import ConfigError
from bm2cp.output_paths import check_output_folder
from bm2cp.sim.config import load_sim_config, preset_names
from bm2cp.sim.runner import RunPlan, run_plan

NAME = "simulate"
HELP = "generate a synthetic V2X dataset (OPV2V / DAIR-V2X-C layout)"

_SPLITS = ("train", "validate", "test")


def _counts(text: str, split: str) -> dict[str, int]:
    try:
        if "=" not in text:
            n = int(text)
            if n < 0:
                raise ValueError
            return {split: n}
        out = {}
        for part in text.split(","):
            k, v = part.split("=")
            k = k.strip()
            if k not in _SPLITS:
                raise ConfigError(f"--scenarios: unknown split {k!r}; use {list(_SPLITS)}")
            out[k] = int(v)
            if out[k] < 0:
                raise ValueError
        return out
    except ValueError:
        raise ConfigError(f"--scenarios {text!r}: expected N or train=N,validate=N,test=N "
                          "with non-negative integers") from None


def _shard(text: str) -> tuple[int, int]:
    try:
        i, n = (int(v) for v in text.split("/"))
    except ValueError:
        raise ConfigError(f"--shard {text!r}: expected i/N, e.g. 0/4") from None
    if not (n >= 1 and 0 <= i < n):
        raise ConfigError(f"--shard {text!r}: need 0 <= i < N")
    return i, n


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--preset", default="opv2v-lite",
                        help=f"preset name ({', '.join(preset_names())}) or a YAML file (default opv2v-lite)")
    parser.add_argument("--out", required=True, help="dataset root to create or resume")
    parser.add_argument("--scenarios", default="1", help="N (for --split) or train=N,validate=N,test=N")
    parser.add_argument("--split", default="train", choices=_SPLITS, help="split of a plain --scenarios N")
    parser.add_argument("--frames", type=int, default=10, help="frames per scenario at 10 Hz (default 10)")
    parser.add_argument("--seed", type=int, default=0, help="base seed (default 0)")
    parser.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--format", choices=("opv2v", "dair"), default=None,
                        help="output layout (default: the preset's)")
    parser.add_argument("--shard", default="0/1", help="make only scenario k with k %% N == i (i/N)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("overrides", nargs="*", metavar="KEY=VALUE", help="preset overrides, e.g. lidar.channels=16")


def run(args: argparse.Namespace) -> int:
    overrides = list(args.overrides)
    if args.format is not None:
        overrides.append(f"format={args.format}")
    cfg = load_sim_config(args.preset, overrides)
    if cfg.format == "dair" and (cfg.agents.max_cavs != 1 or cfg.agents.rsu_prob < 1.0):
        raise ConfigError(f"--format dair needs one vehicle, one roadside unit and one camera each: use --preset "
                          f"dair-lite or dair (preset {cfg.name!r} has max_cavs={cfg.agents.max_cavs}, "
                          f"rsu_prob={cfg.agents.rsu_prob})")
    if cfg.format == "dair" and (len(cfg.cameras) > 1 or len(cfg.rsu_cameras) > 1):
        raise ConfigError(f"--format dair: DAIR-V2X-C has one camera per agent, preset {cfg.name!r} has "
                          f"{len(cfg.cameras)} vehicle and {len(cfg.rsu_cameras)} roadside cameras")
    if args.frames < 1:
        raise ConfigError(f"--frames {args.frames}: need at least 1")
    if args.workers < 1:
        raise ConfigError(f"--workers {args.workers}: need at least 1")
    check_output_folder(args.out, "--out")
    plan = RunPlan(counts=_counts(args.scenarios, args.split), frames=args.frames, seed=args.seed,
                   shard=_shard(args.shard))
    result = run_plan(cfg=cfg, plan=plan, out=args.out, workers=args.workers, progress=not args.no_progress)
    print(f"simulate: {result['done']} scenario(s) written ({result['frames']} frames), "
          f"{result['skipped']} already done, in {args.out}")
    return 0
