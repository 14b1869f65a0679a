#!/usr/bin/env bash
# Reproduces the lite comparison tables of the README: simulate the synthetic opv2v-lite data, train every method
# with the packaged lite schedule (12 epochs, warm-up + cosine) on one CPU thread each (two lanes in parallel on
# a 2-core machine), evaluate on the test split, then BM2CP's missing-sensor rows, the localization-noise rows
# (with and without pose correction) and the bandwidth sweeps of Where2comm (operating point chosen on validation)
# and BM2CP.
#
#   experiments/lite_comparison.sh [DATA_DIR] [RUNS_DIR] [KEY=VALUE ...]
#
# Defaults: data/opv2v-lite runs/lite. KEY=VALUE overrides go to every `bm2cp train`: the README's table uses
# none (the packaged 12 epochs); the earlier tables used optim.epochs=6 and optim.epochs=3 (with the backbone's
# older upsampling, model.params.backbone.upsample=corner). Late fusion is the no_fusion detector with boxes
# sent (`--fusion late`). Training and the sweeps resume: rerun the script after an interruption.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:-data/opv2v-lite}
RUNS=${2:-runs/lite}
shift $(( $# < 2 ? $# : 2 ))
TRAIN_OVERRIDES=("$@")
BM2CP=${BM2CP:-.venv/bin/bm2cp}
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
mkdir -p "$RUNS/results/table2" "$RUNS/results/noise" "$RUNS/results/robust" "$RUNS/results/depth_eval"

$BM2CP simulate --preset opv2v-lite --out "$DATA" --scenarios train=12,validate=3,test=4 --frames 40 --seed 2023 \
  --workers 2

lane() {
  for m in "$@"; do
    $BM2CP train "lite-$m" "data.root=$DATA" data.num_workers=0 run.progress=false ${TRAIN_OVERRIDES[@]+"${TRAIN_OVERRIDES[@]}"} \
      --out "$RUNS/$m" --resume > "$RUNS/$m.train.log" 2>&1
    $BM2CP eval "$RUNS/$m" --split test --save-predictions "$RUNS/results/$m.npz" --out "$RUNS/results/$m.yaml" \
      > "$RUNS/$m.eval.log" 2>&1
  done
}
lane bm2cp no_fusion early concat &
lane attention where2comm max &
wait
$BM2CP eval "$RUNS/no_fusion" --split test --fusion late --save-predictions "$RUNS/results/late.npz" \
  --out "$RUNS/results/late.yaml" > /dev/null
# recall by who sees each GT box (ego / others / both, by relative yaw): where each fusion gains or loses
"$(dirname "$BM2CP")/python" experiments/visibility_recall.py "$RUNS/no_fusion" "data.root=$DATA" \
  "$RUNS"/results/{no_fusion,late,early,max,concat,attention,where2comm,bm2cp}.npz > "$RUNS/results/visibility.md"

for s in ego=camera,nearby=lidar ego=camera,nearby=both ego=lidar,nearby=lidar ego=lidar,nearby=both \
         ego=both,nearby=camera ego=both,nearby=lidar; do
  $BM2CP eval "$RUNS/bm2cp" --split test --sensors "$s" --out "$RUNS/results/table2/$s.yaml" > /dev/null
done
# the gap left by the preference mask: the same weights with every cell sent
$BM2CP eval "$RUNS/bm2cp" --split test model.params.preference.{lidar,camera,normal,no_hybrid}_threshold=0 \
  --out "$RUNS/results/bm2cp_sendall.yaml" > /dev/null
for d in none ego; do  # cooperative depth switched off at evaluation time (the trained model uses all)
  $BM2CP eval "$RUNS/bm2cp" --split test "model.params.camera.depth_mode=$d" --out "$RUNS/results/depth_eval/$d.yaml" > /dev/null
done
"$(dirname "$BM2CP")/python" experiments/comm_sweep.py "$RUNS/where2comm" "data.root=$DATA" \
  --out "$RUNS/results/where2comm_sweep" \
  --values 0.01 0.02 0.03 0.05 0.07 0.1 0.15 0.2 0.3 | tee "$RUNS/results/where2comm_sweep.md"
W2C=$(awk '/^value:/{print $2}' "$RUNS/results/where2comm_sweep/chosen.yaml")  # chosen on validation
# BM2CP's bandwidth knob: the hybrid cells' threshold of the preference map (paper: 0, every hybrid cell sent)
"$(dirname "$BM2CP")/python" experiments/comm_sweep.py "$RUNS/bm2cp" "data.root=$DATA" \
  --key model.params.preference.hybrid_threshold --out "$RUNS/results/bm2cp_sweep" --values 0.0 0.02 0.05 0.1 0.2 \
  | tee "$RUNS/results/bm2cp_sweep.md"
for n in 0.2 0.4 0.6; do
  for m in bm2cp attention; do
    $BM2CP eval "$RUNS/$m" --split test --noise-std "$n" --out "$RUNS/results/noise/$m-$n.yaml" > /dev/null
  done
  $BM2CP eval "$RUNS/where2comm" --split test --noise-std "$n" "model.params.comm.threshold=$W2C" \
    --out "$RUNS/results/noise/where2comm-$W2C-$n.yaml" > /dev/null
  $BM2CP eval "$RUNS/bm2cp" --split test --noise-std "$n" --pose-correction \
    --out "$RUNS/results/robust/bm2cp-$n.yaml" > /dev/null
done
$BM2CP eval "$RUNS/bm2cp" --split test --noise-std 0.6 --pose-correction --pose-boxes all \
  --out "$RUNS/results/robust/bm2cp-all-0.6.yaml" > /dev/null
$BM2CP eval "$RUNS/attention" --split test --noise-std 0.6 --pose-correction \
  --out "$RUNS/results/robust/attention-0.6.yaml" > /dev/null
echo "results in $RUNS/results"
