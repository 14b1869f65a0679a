"""The `bm2cp` command: one entry point, one module per subcommand under `bm2cp.commands`.

Each command module defines `NAME`, `HELP`, `add_arguments(parser)` and `run(args) -> int`. Exit codes:
0 success, 1 the job ran but found problems (e.g. `check-dataset` found errors), 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from types import ModuleType

from bm2cp.errors import BM2CPError

# Module names under bm2cp.commands, in the order `--help` lists them.
COMMANDS = ("demo", "simulate", "check_dataset", "train", "eval", "score", "compare", "replay", "visualize")


def _load_commands() -> list[ModuleType]:
    modules = []
    for name in COMMANDS:
        try:
            modules.append(importlib.import_module(f"bm2cp.commands.{name}"))
        except ModuleNotFoundError as exc:
            if exc.name != f"bm2cp.commands.{name}":
                raise
    return modules


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bm2cp",
        description="Collaborative LiDAR-camera 3D detection (BM2CP) with baselines, OPV2V/DAIR-V2X-C data I/O "
        "and a synthetic V2X world.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in _load_commands():
        cmd = sub.add_parser(module.NAME, help=module.HELP, description=module.__doc__,
                             formatter_class=argparse.RawDescriptionHelpFormatter)
        module.add_arguments(cmd)
        cmd.set_defaults(_run=module.run)
    return parser


def parse_args(parser: argparse.ArgumentParser, argv: list[str] | None) -> argparse.Namespace:
    """Parse ``argv``; KEY=VALUE overrides may stand anywhere, also after flags."""
    args, extra = parser.parse_known_args(argv)
    # argparse cannot take positional KEY=VALUE overrides after flags; accept them anywhere.
    if extra:
        if hasattr(args, "overrides") and all("=" in e and not e.startswith("-") for e in extra):
            args.overrides = list(args.overrides or []) + extra
        else:
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
    return args


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parse_args(parser, argv)
    if not hasattr(args, "_run"):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except BM2CPError as exc:
        print(f"bm2cp {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"bm2cp {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
