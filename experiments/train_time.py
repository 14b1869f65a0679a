"""Wall-clock training time of run folders, for Table 1's time column.

    .venv/bin/python experiments/train_time.py RUNS_DIR --out RUNS_DIR/results/train_time.yaml [--names a b ...]

A run trained by one or more processes (``bm2cp train ... --resume`` after an interruption). Each process's time
is the span of what it logged: the ``time`` stamps of its ``metrics.jsonl`` records (one run of consecutive
stamps per process, split where the step goes back or the clock jumps by more than ``--gap`` seconds), and,
for the processes that logged before those stamps existed, the first and last event of each TensorBoard file
(one file per process; a file whose wall-clock span overlaps a stamped process's is that process). The sum
over processes counts steps that a resumed process redid after its last checkpoint; it leaves out each
process's start-up before its first log line. Output: a YAML mapping, run name -> ``hours``,
``processes``, ``steps`` (the last step logged) and ``source``; runs without either record are listed as
missing on stderr.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import yaml


#: One process's logged span: (last step, first and last wall time in s since the epoch).
Span = tuple[int, float, float]


def spans_from_metrics(path: Path, *, gap: float) -> list[Span]:
    """Each process's logged span, from ``metrics.jsonl``'s ``time`` stamps (records without one are skipped)."""
    stamps: list[tuple[float, int]] = []
    for line in path.read_text(errors="replace").splitlines():
        try:
            r = json.loads(line)
        except ValueError:
            continue  # a torn last line
        if isinstance(r, dict) and isinstance(r.get("time"), (int, float)) and isinstance(r.get("step"), int):
            stamps.append((float(r["time"]), r["step"]))
    spans: list[Span] = []
    first = 0
    for i in range(1, len(stamps) + 1):
        if i == len(stamps) or stamps[i][1] < stamps[i - 1][1] or stamps[i][0] - stamps[i - 1][0] > gap:
            # a new process resumed from a checkpoint (or the end)
            part = stamps[first:i]
            spans.append((max(s for _, s in part), part[0][0], part[-1][0]))
            first = i
    return spans


def spans_from_tensorboard(folder: Path) -> list[Span]:
    """Each TensorBoard file's span (one file per process): its last step, first and last event's wall time."""
    from tensorboard.backend.event_processing.event_file_loader import EventFileLoader

    spans: list[Span] = []
    for f in sorted(folder.glob("events.out.tfevents.*")):
        events = [e for e in EventFileLoader(str(f)).Load() if e.HasField("summary")]
        if events:
            spans.append((max(e.step for e in events), events[0].wall_time, events[-1].wall_time))
    return spans


def _same_process(a: Span, b: Span) -> bool:
    """Two records of one process: their wall-clock spans overlap (processes of one run never do)."""
    return min(a[2], b[2]) >= max(a[1], b[1])


def train_time(run: Path, *, gap: float) -> dict | None:
    """A run's processes: those of ``metrics.jsonl``'s stamps, plus the TensorBoard files of processes that
    logged before the stamps existed (a run resumed across that change has both kinds)."""
    metrics = spans_from_metrics(run / "metrics.jsonl", gap=gap) if (run / "metrics.jsonl").is_file() else []
    board = spans_from_tensorboard(run / "tensorboard") if (run / "tensorboard").is_dir() else []
    older = [b for b in board if not any(_same_process(b, m) for m in metrics)]
    spans = metrics + older
    if not spans:
        return None
    source = "+".join(name for name, got in (("metrics.jsonl", metrics), ("tensorboard", older)) if got)
    return {"hours": round(sum(s[2] - s[1] for s in spans) / 3600, 3), "processes": len(spans),
            "steps": max(s[0] for s in spans), "source": source}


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
