#!/usr/bin/env bash
# Reproduces the lite comparison table of the README: simulate the synthetic opv2v-lite data, train every method
# with the same schedule on one CPU thread each (two lanes in parallel on a 2-core machine), evaluate on the test
# split, then BM2CP's missing-sensor rows and the localization-noise rows.
#
#   experiments/lite_comparison.sh [DATA_DIR] [RUNS_DIR] [EPOCHS] [MILESTONES]
#
# Defaults: data/opv2v-lite runs/lite 2 "[]" (the README's short schedule); the no_fusion plateau run used
# EPOCHS=16 MILESTONES="[12]". Every step resumes: rerun the script after an interruption.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:-data/opv2v-lite}
RUNS=${2:-runs/lite}
EPOCHS=${3:-2}
MILESTONES=${4:-[]}
BM2CP=${BM2CP:-.venv/bin/bm2cp}
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
mkdir -p "$RUNS/results/table2" "$RUNS/results/noise"

$BM2CP simulate --preset opv2v-lite --out "$DATA" --scenarios train=12,validate=3,test=4 --frames 40 --seed 2023

lane() {
  for m in "$@"; do
    $BM2CP train "lite-$m" "data.root=$DATA" "optim.epochs=$EPOCHS" "optim.milestones=$MILESTONES" \
      "run.val_interval=$EPOCHS" run.progress=false --out "$RUNS/$m" --resume > "$RUNS/$m.train.log" 2>&1
    $BM2CP eval "$RUNS/$m" --split test --out "$RUNS/results/$m.yaml" > "$RUNS/$m.eval.log" 2>&1
  done
}
lane bm2cp no_fusion early late &
lane attention where2comm max &
wait

for s in ego=camera,nearby=lidar ego=camera,nearby=both ego=lidar,nearby=lidar ego=lidar,nearby=both \
         ego=both,nearby=camera ego=both,nearby=lidar; do
  $BM2CP eval "$RUNS/bm2cp" --split test --sensors "$s" --out "$RUNS/results/table2/$s.yaml" > /dev/null
done
for n in 0.2 0.4 0.6; do
  for m in bm2cp attention where2comm; do
    $BM2CP eval "$RUNS/$m" --split test --noise-std "$n" --out "$RUNS/results/noise/$m-$n.yaml" > /dev/null
  done
done
for t in 0.03 0.04 0.05; do
  $BM2CP eval "$RUNS/where2comm" --split test "model.params.comm.threshold=$t" \
    --out "$RUNS/results/where2comm-thr$t.yaml" > /dev/null
done
echo "results in $RUNS/results"
