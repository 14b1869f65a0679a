"""Replay a split through the V2X runtime: every message is encoded, sent over an emulated link, checked by
the receiver's gate and decoded; the ego detects at each 10 Hz tick with what arrived by its deadline.

    bm2cp replay runs/bm2cp --split test                                  # fp32, unlimited, lossless: = eval
    bm2cp replay runs/bm2cp --codec int8 --rate-mbps 27 --latency-ms 5 --loss 0.01
    bm2cp replay runs/bm2cp --key-file fleet.key --save-predictions replay.npz
    bm2cp replay runs/bm2cp --agents-as-processes --rate-mbps 27    # each collaborator its own process

Writes the result (AP and communication, like ``bm2cp eval``, plus the wire summary: bytes on the wire,
messages delivered / lost / late / dropped by reason, collaborators used, latency) to --out and one JSON line
per frame to --log (default: next to the result). --save-predictions writes a file ``bm2cp score`` reads.
The channel model and the clock are described in :mod:`bm2cp.runtime.replay`. The modules the checkpoint's
stored config imports (a method or part of another package, bm2cp.plugins) are imported first, in every agent
process too; --import MODULE adds one.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from bm2cp.commands.arguments import add_import_argument, number, positive_int
from bm2cp.errors import ConfigError

NAME = "replay"
HELP = "replay a split through the V2X runtime (codec, emulated links, deadlines, authentication)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("path", type=Path, metavar="RUN_DIR_OR_CHECKPOINT")
    parser.add_argument("overrides", nargs="*", metavar="KEY=VALUE", help="config overrides, e.g. data.root=...")
    parser.add_argument("--split", default=None, help="split to replay (default: the config's test split)")
    parser.add_argument("--codec", choices=("fp32", "fp16", "int8"), default="fp32",
                        help="feature values on the wire (geometry, i.e. points and boxes, stays fp32)")
    parser.add_argument("--rate-mbps", type=number, default=math.inf, metavar="R", help="link rate (default: unlimited)")
    parser.add_argument("--latency-ms", type=number, default=0.0, metavar="L")
    parser.add_argument("--jitter-ms", type=number, default=0.0, metavar="J")
    parser.add_argument("--loss", type=number, default=0.0, metavar="P", help="packet loss probability")
    parser.add_argument("--deadline-ms", type=number, default=100.0, metavar="D",
                        help="the ego fuses what arrived within D ms of the sensor time (default 100: 10 Hz)")
    parser.add_argument("--compute-ms", type=number, default=0.0, metavar="C",
                        help="messages leave C ms after the sensor time (the agents' compute budget)")
    parser.add_argument("--key-file", type=Path, default=None, help="fleet key: sign and verify (HMAC-SHA256)")
    parser.add_argument("--frames", type=positive_int, default=None, metavar="N", help="only the first N frames")
    parser.add_argument("--seed", type=int, default=0, help="seed of the links' loss and jitter")
    parser.add_argument("--device", default=None, help="auto, cpu, cuda, cuda:<i> (default: the config's)")
    parser.add_argument("--agents-as-processes", action="store_true",
                        help="run every collaborator in its own process, messages over ZeroMQ on 127.0.0.1")
    parser.add_argument("--wait-s", type=number, default=30.0, metavar="S",
                        help="with --agents-as-processes: real seconds to wait for a peer before counting it missing")
    parser.add_argument("--save-predictions", type=Path, default=None, metavar="FILE")
    parser.add_argument("--out", type=Path, default=None, metavar="RESULT", help="result file (.yaml / .json)")
    parser.add_argument("--log", type=Path, default=None, metavar="FILE", help="per-frame log (.jsonl)")
    add_import_argument(parser)


def run(args: argparse.Namespace) -> int:
    from bm2cp.runtime.session import ReplayRequest, replay_checkpoint

    for item in args.overrides:
        if "=" not in item:
            raise ConfigError(f"argument {item!r}: expected KEY=VALUE (did you mean a flag?)")
    report = replay_checkpoint(ReplayRequest(
        path=args.path, overrides=list(args.overrides), split=args.split, codec=args.codec,
        rate_mbps=args.rate_mbps, latency_ms=args.latency_ms, jitter_ms=args.jitter_ms, loss=args.loss,
        deadline_ms=args.deadline_ms, compute_ms=args.compute_ms, key_file=args.key_file, frames=args.frames,
        seed=args.seed, device=args.device, save_predictions=args.save_predictions, out=args.out, log=args.log,
        agents_as_processes=args.agents_as_processes, wait_s=args.wait_s, imports=list(args.imports)))
    print(report.table)
    print(json.dumps(report.wire, indent=None), file=sys.stderr)
    print(f"wrote {report.result_path} and {report.log_path}", file=sys.stderr)
    return 0
