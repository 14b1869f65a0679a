"""The `bm2cp` command: one entry point, one module per subcommand under `bm2cp.commands`.

Each command module defines `NAME`, `HELP`, `add_arguments(parser)` and `run(args) -> int`. Exit codes:
0 success, 1 the job ran but found problems (e.g. `check-dataset` found errors), 2 bad input or usage, or an
operating-system error (one line naming the file: a name too long, an unreadable folder, a full disk, a file
size limit), 128 + N ended by signal N (SIGTERM, SIGINT, SIGHUP): every process the command started is
stopped first (:mod:`bm2cp.processes`).
"""

from __future__ import annotations

import argparse
import importlib
import sys
from types import ModuleType

from bm2cp.errors import BM2CPError
from bm2cp.processes import Terminated, ending_children_on_signals, signal_name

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
        with ending_children_on_signals():
            return int(args._run(args) or 0)
    except BM2CPError as exc:
        print(f"bm2cp {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # what a command did not turn into a BM2CPError: one line naming the file
        print(f"bm2cp {args.command}: error: {os_error_text(exc)}", file=sys.stderr)
        return 2
    except Terminated as exc:
        print(f"bm2cp {args.command}: stopped by {signal_name(exc.signum)}", file=sys.stderr)
        return 128 + exc.signum
    except KeyboardInterrupt:
        print(f"bm2cp {args.command}: interrupted", file=sys.stderr)
        return 130


def _shown_name(name: object, limit: int = 160) -> str:
    text = str(name)
    return text if len(text) <= limit else f"{text[:limit // 2]}...{text[-limit // 2:]}"


def os_error_text(exc: OSError) -> str:
    """``FILE: problem`` (``FILE -> OTHER`` for a rename) for an OS error, on one line of bounded length."""
    problem = " ".join((exc.strerror or str(exc) or type(exc).__name__).split())
    if exc.filename is None:
        return f"{problem} (errno {exc.errno})" if exc.errno else problem
    where = _shown_name(exc.filename) + (f" -> {_shown_name(exc.filename2)}" if exc.filename2 else "")
    return f"{where}: {problem}"


if __name__ == "__main__":
    sys.exit(main())
