"""Wall-clock training time of run folders, for Table 1's time column.

    .venv/bin/python experiments/train_time.py RUNS_DIR --out RUNS_DIR/results/train_time.yaml [--names a b ...]

A run trained by one or more processes (``bm2cp train ... --resume`` after an interruption). Each process's time
is the span of what it logged: the ``time`` stamps of its ``metrics.jsonl`` records (one run of consecutive
stamps per process, split where the step goes back or the clock jumps by more than ``--gap`` seconds), or,
for runs logged before those stamps existed, the first and last event of each TensorBoard file (one file per
process). The sum over processes counts steps that a resumed process redid after its last checkpoint; it
leaves out each process's start-up before its first log line. Output: a YAML mapping, run name -> ``hours``,
``processes``, ``steps`` (the last step logged) and ``source``; runs without either record are listed as
missing on stderr.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import yaml


def spans_from_metrics(path: Path, *, gap: float) -> tuple[list[float], int] | None:
    """Seconds of each process's logged span and the last step, from ``metrics.jsonl``'s ``time`` stamps."""
    stamps: list[tuple[float, int]] = []
    for line in path.read_text(errors="replace").splitlines():
        try:
            r = json.loads(line)
        except ValueError:
            continue  # a torn last line
        if isinstance(r, dict) and isinstance(r.get("time"), (int, float)) and isinstance(r.get("step"), int):
            stamps.append((float(r["time"]), r["step"]))
    if not stamps:
        return None
    spans, start = [], stamps[0][0]
    for (t0, s0), (t1, s1) in zip(stamps, stamps[1:]):
        if s1 < s0 or t1 - t0 > gap:  # a new process resumed from a checkpoint
            spans.append(t0 - start)
            start = t1
    spans.append(stamps[-1][0] - start)
    return spans, max(s for _, s in stamps)


def spans_from_tensorboard(folder: Path) -> tuple[list[float], int] | None:
    """Seconds from the first to the last event of each TensorBoard file (one per process) and the last step."""
    from tensorboard.backend.event_processing.event_file_loader import EventFileLoader

    spans, last = [], 0
    for f in sorted(folder.glob("events.out.tfevents.*")):
        events = [e for e in EventFileLoader(str(f)).Load() if e.HasField("summary")]
        if events:
            spans.append(events[-1].wall_time - events[0].wall_time)
            last = max(last, max(e.step for e in events))
    return (spans, last) if spans else None


def train_time(run: Path, *, gap: float) -> dict | None:
    metrics = run / "metrics.jsonl"
    got, source = (spans_from_metrics(metrics, gap=gap), "metrics.jsonl") if metrics.is_file() else (None, "")
    if got is None and (run / "tensorboard").is_dir():
        got, source = spans_from_tensorboard(run / "tensorboard"), "tensorboard"
    if got is None:
        return None
    spans, step = got
    return {"hours": round(sum(spans) / 3600, 3), "processes": len(spans), "steps": step, "source": source}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", type=Path, help="folder of run folders (RUNS_DIR/<name>)")
    parser.add_argument("--names", nargs="*", help="run names relative to RUNS_DIR (default: every sub-folder)")
    parser.add_argument("--gap", type=float, default=600.0, help="seconds between stamps that split processes")
    parser.add_argument("--out", type=Path, help="YAML to write (default: stdout)")
    args = parser.parse_args(argv)
    if not args.runs.is_dir():
        print(f"train_time: {args.runs} is not a folder", file=sys.stderr)
        return 2
    names = args.names or sorted(p.name for p in args.runs.iterdir() if (p / "config.yaml").is_file())
    table, missing = {}, []
    for name in names:
        t = train_time(args.runs / name, gap=args.gap)
        (missing.append(name) if t is None else table.__setitem__(name, t))
    text = yaml.safe_dump(table, sort_keys=False)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
    else:
        print(text, end="")
    if missing:
        print("train_time: no time records in " + ", ".join(missing), file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
