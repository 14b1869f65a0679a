"""AP against communication volume for one trained run, sweeping a communication threshold.

For each value of ``--key`` (default Where2comm's ``model.params.comm.threshold``; given several times, every
key is set to the value, e.g. all of BM2CP's preference thresholds at once) the run is evaluated with
``bm2cp eval`` on the validation and the test split; result files already written are reused, so an interrupted
sweep resumes. The operating point is chosen on validation only: the largest value whose validation AP@0.5 is
within ``--tolerance`` points of the best validation AP@0.5 of the sweep. The test table marks it.

    .venv/bin/python experiments/comm_sweep.py runs/lite/where2comm --out runs/lite/results/sweep \
        --values 0.01 0.03 0.05 0.1 0.2 0.3 [--tolerance 1.0] [KEY=VALUE ...]

Extra KEY=VALUE arguments (e.g. ``data.root=...``), before or after the options, are passed to every
``bm2cp eval``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import yaml


def eval_command(bm2cp: str, run: Path, split: str, keys: list[str], value: str, extra: list[str],
                 out: Path) -> list[str]:
    """The ``bm2cp eval`` command line of one point: every key of ``keys`` set to ``value``."""
    return [bm2cp, "eval", str(run), "--split", split, *(f"{k}={value}" for k in keys), *extra, "--out", str(out)]


def evaluate(run: Path, split: str, keys: list[str], value: str, out: Path, extra: list[str], bm2cp: str) -> dict:
    if not out.exists():
        subprocess.run(eval_command(bm2cp, run, split, keys, value, extra, out), check=True,
                       stdout=subprocess.DEVNULL)
    return yaml.safe_load(out.read_text())


def row(value: str, r: dict, mark: str = "") -> str:
    ap = r["ap"]
    comm = r["communication"]
    return (f"| {value}{mark} | {100 * ap['0.3']:.2f} | {100 * ap['0.5']:.2f} | {100 * ap['0.7']:.2f} "
            f"| {comm['log2_value_elements']:.2f} | {_l0(comm)} | {comm['mean_bytes'] / 1024:.1f} |")


def _l0(comm: dict) -> str:
    """The paper's log2 of the non-zero values sent (n/a for result files written before it was counted)."""
    v = comm.get("log2_l0")
    return "n/a" if v is None else f"{v:.2f}"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE")
    p.add_argument("--out", type=Path, required=True, help="folder for the result files")
    p.add_argument("--key", action="append", help="config key to sweep (repeat: all set to each value; default "
                   "model.params.comm.threshold)")
    p.add_argument("--values", nargs="+", default=["0.01", "0.03", "0.05", "0.1", "0.2", "0.3"])
    p.add_argument("--tolerance", type=float, default=1.0, help="AP@0.5 points below the best validation AP")
    p.add_argument("--val-split", default="validate")
    p.add_argument("--test-split", default="test")
    args = p.parse_args()
    # ``--values`` is greedy: KEY=VALUE overrides written after it belong to ``overrides``.
    args.overrides += [v for v in args.values if "=" in v]
    args.values = [v for v in args.values if "=" not in v]
    for v in args.values:
        try:
            float(v)
        except ValueError:
            p.error(f"--values: {v!r} is not a number")
    if not args.values:
        p.error("--values: no value to sweep")
    bm2cp = str(Path(sys.executable).with_name("bm2cp"))
    if not os.access(bm2cp, os.X_OK):
        bm2cp = "bm2cp"
    keys = args.key or ["model.params.comm.threshold"]
    args.out.mkdir(parents=True, exist_ok=True)
    val = {v: evaluate(args.run, args.val_split, keys, v, args.out / f"{args.val_split}-{v}.yaml",
                       args.overrides, bm2cp) for v in args.values}
    best = max(r["ap"]["0.5"] for r in val.values())
    ok = [v for v in args.values if 100 * (best - val[v]["ap"]["0.5"]) <= args.tolerance]
    chosen = max(ok, key=float)
    test = {v: evaluate(args.run, args.test_split, keys, v, args.out / f"{args.test_split}-{v}.yaml",
                        args.overrides, bm2cp) for v in args.values}
    head = (f"| {' = '.join(keys)} | AP@0.3 | AP@0.5 | AP@0.7 | log2 values | log2 L0 (paper) | KiB / frame |\n"
            "|---|---|---|---|---|---|---|")
    print(f"{args.run} on {args.test_split} (* = chosen on {args.val_split}: largest value within "
          f"{args.tolerance} AP@0.5 points of the best)")
    print(head)
    for v in args.values:
        print(row(v, test[v], " *" if v == chosen else ""))
    (args.out / "chosen.yaml").write_text(yaml.safe_dump({"key": keys[0] if len(keys) == 1 else keys,
                                                          "value": float(chosen),
                                                          "val_ap@0.5": val[chosen]["ap"]["0.5"],
                                                          "test": test[chosen]}, sort_keys=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
