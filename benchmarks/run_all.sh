#!/usr/bin/env bash
# `make bench`: every benchmarks/bench_*.py in turn, at sizes that keep the whole run under 10 minutes on a
# 2-core CPU (each script's own defaults are larger; run one alone for more repetitions). Prints each
# benchmark's output, its wall time and the total.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
declare -A ARGS=(
  [bench_detector]="--iters 3"   # 13 methods, each in its own process: the longest at its default of 10
  [bench_fuzz]="--n 2000"        # inputs per reader (default 10000)
  [bench_train]="--steps 2"      # every lite method (default 3 steps)
)
start=$(date +%s)
for b in benchmarks/bench_*.py; do
  name=$(basename "$b" .py)
  echo "== $name ${ARGS[$name]:-}"
  t=$(date +%s)
  # shellcheck disable=SC2086  # the arguments are words
  "$PY" "$b" ${ARGS[$name]:-}
  echo "($name: $(( $(date +%s) - t )) s)"
done
echo "all benchmarks: $(( $(date +%s) - start )) s"
