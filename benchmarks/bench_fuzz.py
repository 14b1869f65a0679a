"""Fuzz run of every input reader (issue 15): PCD, YAML, JSON, predictions NPZ (+ scoring), safetensors weights,
checkpoint training state and KEY=VALUE overrides; and of every generator of issue 30 (wire and gate frames,
payload schema per kind, round envelopes, ranged config values, dataset names, duplicate YAML keys, output /
input path collisions, the run-folder lock, special files, signals); ``--n`` generated inputs each (default
10,000; at most ``max_cases`` for a target that sets it: ``signals`` runs a command per case).

Run: ``.venv/bin/python benchmarks/bench_fuzz.py [--n 10000] [--readers pcd,yaml] [--jobs 2] [--seed 0]``

Inputs are valid files mutated by the generators of ``tests/fuzz`` (bit flips, truncations, splices, nasty
numbers and words, wrong dtypes and shapes, forged zip / npy / safetensors headers), seeded by
``(--seed, reader, index)`` so any input can be regenerated. Each input runs under a CPU-time limit
(``--limit``). Printed per reader: inputs, parsed ok (a valid value), clear errors (a BM2CPError of one line
naming the file), long (the same, over 1,000 characters), unclear (several lines, or the file not named),
invalid (a value that is not valid accepted), other exceptions (tracebacks), hangs, the most CPU time one
input took, and the CPU and wall time of the reader's run; then the figures of issue 30 per generator (cases,
tracebacks, hangs, silent accepts, data loss, escapes; see :data:`FIGURES`); then one example of every distinct
failure.
About 3 minutes of CPU time at the default ``--n``. Exit status 0 unless ``--strict`` and something failed.
"""

from __future__ import annotations

import argparse
import multiprocessing
import random
import re
import sys
import tempfile
import time
import warnings
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "fuzz"))

from fuzz_core import CPU_LIMIT_S, OUTCOMES, describe, run_one  # noqa: E402
from fuzz_targets import BUILDERS, build_targets  # noqa: E402

COLUMNS = {"ok": "parsed ok", "error": "clear errors", "long": "long msgs", "unclear": "unclear",
           "invalid": "invalid", "crash": "other exc.", "hang": "hangs"}


#: The issue-30 figures per generator: cases, tracebacks (other exceptions), hangs, silent accepts (an invalid
#: value accepted), data loss and escapes (invalid values whose oracle says ``data loss:`` / ``escape:``).
FIGURES = ("cases", "tracebacks", "hangs", "silent accepts", "data loss", "escapes")


def _invalid_kind(detail: str) -> str:
    return "escapes" if detail.startswith("escape:") else "data loss" if detail.startswith("data loss:") \
        else "silent accepts"


def fuzz_reader(job: tuple[str, int, int, float, int]) -> dict:
    """Run ``n`` inputs through one reader: counts per outcome, the slowest input, the first of each failure."""
    name, n, seed, limit, show = job
    warnings.simplefilter("ignore")  # numpy casts and zipfile duplicate names in the generators
    with tempfile.TemporaryDirectory(prefix="bm2cp-fuzz-") as work:
        target = build_targets(Path(work), [name])[name]
        counts: Counter[str] = Counter()
        failures: dict[tuple[str, str], str] = {}
        slowest, start, cpu = 0.0, time.perf_counter(), time.process_time()
        for i in range(min(n, target.max_cases) if target.max_cases else n):  # signals: a small fixed set
            data = target.generate(random.Random(f"{seed}:{name}:{i}"))
            outcome = run_one(target, data, limit_s=limit)
            counts[outcome.kind] += 1
            if outcome.kind == "invalid":
                counts[_invalid_kind(outcome.detail)] += 1
            slowest = max(slowest, outcome.cpu_s)
            if outcome.kind not in ("ok", "error"):
                lines = outcome.detail.strip().splitlines() or [""]
                line = lines[-1] if outcome.kind == "crash" else lines[0].split(": ", 1)[-1]
                signature = (outcome.kind, re.sub(r"[0-9]+", "N", line)[:60])  # one example per kind of failure
                if signature not in failures and len(failures) < show * 4:
                    failures[signature] = f"[{name} #{i}] " + describe(data, outcome, seeds=target.seeds, limit=400)
    return {"name": name, "counts": counts, "slowest": slowest, "seconds": time.perf_counter() - start,
            "cpu": time.process_time() - cpu, "failures": failures}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=10_000, help="generated inputs per reader (default 10000)")
    parser.add_argument("--readers", default=",".join(BUILDERS), help=f"comma-separated, of {', '.join(BUILDERS)}")
    parser.add_argument("--jobs", type=int, default=1,
                        help="readers fuzzed in parallel processes (default 1)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--limit", type=float, default=CPU_LIMIT_S, help="CPU seconds one input may take")
    parser.add_argument("--show", type=int, default=3, help="failure examples printed per reader and kind")
    parser.add_argument("--strict", action="store_true", help="exit 1 if any input failed")
    args = parser.parse_args()
    names = [r for r in args.readers.split(",") if r]
    unknown = sorted(set(names) - set(BUILDERS))
    if unknown:
        parser.error(f"unknown readers {unknown}; known: {', '.join(BUILDERS)}")
    jobs = [(name, args.n, args.seed, args.limit, args.show) for name in names]
    start = time.perf_counter()
    if args.jobs > 1:
        with multiprocessing.get_context("spawn").Pool(min(args.jobs, len(jobs))) as pool:
            results = pool.map(fuzz_reader, jobs)
    else:
        results = [fuzz_reader(job) for job in jobs]

    header = f"{'reader':20s} {'inputs':>7s} " + " ".join(f"{COLUMNS[k]:>12s}" for k in OUTCOMES) \
             + f" {'max ms/input':>12s} {'cpu s':>7s} {'wall s':>7s}"
    print(f"fuzz: {args.n} inputs per reader, seed {args.seed}, CPU limit {args.limit:g} s per input")
    print(header)
    print("-" * len(header))
    total: Counter[str] = Counter()
    for r in results:
        total.update(r["counts"])  # OUTCOMES plus the split of "invalid" into FIGURES
        print(f"{r['name']:20s} {sum(r['counts'][k] for k in OUTCOMES):7d} "
              + " ".join(f"{r['counts'][k]:12d}" for k in OUTCOMES)
              + f" {r['slowest'] * 1000:12.1f} {r['cpu']:7.1f} {r['seconds']:7.1f}")
    print(f"{'all':20s} {sum(total[k] for k in OUTCOMES):7d} " + " ".join(f"{total[k]:12d}" for k in OUTCOMES)
          + f" {max(r['slowest'] for r in results) * 1000:12.1f} {sum(r['cpu'] for r in results):7.1f}"
          + f" {time.perf_counter() - start:7.1f}")
    print(f"\n{'generator':20s} " + " ".join(f"{k:>14s}" for k in FIGURES))
    for r in results + [{"name": "all", "counts": total}]:
        c = r["counts"]
        row = (sum(c[k] for k in OUTCOMES), c["crash"], c["hang"], c["silent accepts"], c["data loss"], c["escapes"])
        print(f"{r['name']:20s} " + " ".join(f"{v:14d}" for v in row))
    examples = [text for r in results for text in r["failures"].values()]
    if examples:
        print(f"\n{len(examples)} distinct failure(s), one input each:")
        for text in examples:
            print("\n" + text)
    failed = sum(total[k] for k in ("unclear", "invalid", "crash", "hang"))
    return 1 if args.strict and failed else 0


if __name__ == "__main__":
    sys.exit(main())
