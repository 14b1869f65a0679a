#!/usr/bin/env bash
# Reproduces the lite tables of the README on one code base: simulate the synthetic opv2v-lite data, train every
# method with the packaged lite schedule (12 epochs, warm-up + cosine) on one CPU thread each (two lanes in
# parallel on a 2-core machine), evaluate on the test split, then
#   - Table 1: every method (late fusion = the no_fusion detector with boxes sent, `--fusion late`), on
#     opv2v-lite and on dair-lite (DAIR=DIR, default beside DATA_DIR; the lite-<m>-dair experiments);
#   - Table 2: BM2CP's 7 missing-sensor rows, trained without and with sensor drop-out (data.sensor_dropout),
#     and on dair-lite (the paper's Table 2 is on DAIR-V2X);
#   - Table 3 a/b/c: the six ablation variants and BM2CP itself, trained at a common 6-epoch schedule;
#   - Table 4: number of agents 1-5 and of cameras 1-4 (BM2CP);
#   - localization noise 0 / 0.2 / 0.4 / 0.6 for attention, where2comm, bm2cp and bm2cp --pose-correction;
#   - the bandwidth sweeps of Where2comm and BM2CP (operating points chosen on validation);
#   - recall by who sees each box, by distance, and on boxes only the ego camera sees (few ego LiDAR points);
#   - which cells BM2CP's collaborators send and how calibrated its importance map is (comm_cells.py).
#
#   experiments/lite_comparison.sh [DATA_DIR] [RUNS_DIR] [KEY=VALUE ...]
#
# Defaults: data/opv2v-lite runs/lite. KEY=VALUE overrides go to every `bm2cp train` (none for the README's
# tables). Training and evaluation resume: rerun the script after an interruption (result files that exist are
# kept). DiscoNet's teacher is the early-fusion run, so `early` trains before `disconet` in its lane.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:-data/opv2v-lite}
RUNS=${2:-runs/lite}
shift $(( $# < 2 ? $# : 2 ))
TRAIN_OVERRIDES=("$@")
BM2CP=${BM2CP:-.venv/bin/bm2cp}
PY="$(dirname "$BM2CP")/python"
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
R="$RUNS/results"
mkdir -p "$R"/{table2,table2_dropout,table3,agents,cameras,noise,robust}

$BM2CP simulate --preset opv2v-lite --out "$DATA" --scenarios train=12,validate=3,test=4 --frames 40 --seed 2023 \
  --workers 2
"$PY" -m bm2cp.sim.camera_value "$DATA" --split test > "$R/camera_value.txt"

train() {  # train EXPERIMENT RUN_NAME [overrides...]
  local exp=$1 name=$2; shift 2
  $BM2CP train "lite-$exp" "data.root=$DATA" data.num_workers=0 run.progress=false \
    ${TRAIN_OVERRIDES[@]+"${TRAIN_OVERRIDES[@]}"} "$@" --out "$RUNS/$name" --resume > "$RUNS/$name.train.log" 2>&1
}
evaluate() {  # evaluate RUN_NAME [eval options...]: the test split, predictions kept
  local name=$1; shift
  [ -f "$R/$name.yaml" ] || $BM2CP eval "$RUNS/$name" --split test --save-predictions "$R/$name.npz" \
    --out "$R/$name.yaml" "$@" > "$RUNS/$name.eval.log" 2>&1
}
lane() {  # lane NAME ...: train and evaluate each method of Table 1
  for m in "$@"; do
    case $m in
      disconet) train disconet disconet "model.params.distill.teacher=$RUNS/early" ;;
      bm2cp_dropout) train bm2cp bm2cp_dropout data.sensor_dropout.lidar_prob=0.1 data.sensor_dropout.camera_prob=0.1 ;;
      *) train "$m" "$m" ;;
    esac
    evaluate "$m"
  done
}
ablations() {  # Table 3 at the common 6-epoch schedule, BM2CP retrained at it
  for m in bm2cp bm2cp_modal_equal bm2cp_modal_none bm2cp_depth_none bm2cp_depth_ego bm2cp_collab_max \
           bm2cp_collab_concat; do
    train bm2cp "table3/$m" model.name="$m" optim.epochs=6
    [ -f "$R/table3/$m.yaml" ] || $BM2CP eval "$RUNS/table3/$m" --split test --out "$R/table3/$m.yaml" > /dev/null
  done
}
mkdir -p "$RUNS/table3"
lane bm2cp no_fusion early disconet concat when2com v2vnet &
lane attention where2comm max bm2cp_dropout cobevt v2xvit &
wait
ablations

# Table 1 on dair-lite (one vehicle + one roadside unit): every method's lite-<m>-dair twin, runs in RUNS/dair/,
# results in RESULTS/dair/ (`lite_report.py RUNS/results/dair` prints its table).
DAIR=${DAIR:-$(dirname "$DATA")/dair-lite}
mkdir -p "$RUNS/dair" "$R/dair"
$BM2CP simulate --preset dair-lite --out "$DAIR" --scenarios train=12,validate=3,test=4 --frames 40 --seed 2023 \
  --workers 2
dair_lane() {
  for m in "$@"; do
    extra=()
    [ "$m" = disconet ] && extra=("model.params.distill.teacher=$RUNS/dair/early")  # early trains first, same lane
    DATA=$DAIR train "$m-dair" "dair/$m" ${extra[@]+"${extra[@]}"}
    evaluate "dair/$m"
  done
}
dair_lane no_fusion early disconet concat when2com v2vnet bm2cp &
dair_lane attention where2comm max cobevt v2xvit &
wait
[ -f "$R/dair/late.yaml" ] || $BM2CP eval "$RUNS/dair/no_fusion" --split test --fusion late \
  --save-predictions "$R/dair/late.npz" --out "$R/dair/late.yaml" > /dev/null
[ -f "$R/late.yaml" ] || $BM2CP eval "$RUNS/no_fusion" --split test --fusion late --save-predictions "$R/late.npz" \
  --out "$R/late.yaml" > /dev/null
for d in "" dair/; do  # V2VNet's weights with the ego alone, and as late fusion of its own boxes (results file)
  mkdir -p "$R/${d}v2vnet_probe"
  for how in "max_agents_1 --max-agents 1" "no_fusion --fusion no_fusion" "late --fusion late"; do
    read -r name flag value <<< "$how"
    [ -f "$R/${d}v2vnet_probe/$name.yaml" ] || $BM2CP eval "$RUNS/${d}v2vnet" --split test "$flag" "$value" \
      --out "$R/${d}v2vnet_probe/$name.yaml" > /dev/null
  done
done
"$PY" experiments/when2com_probe.py "$RUNS/dair/when2com" "data.root=$DAIR" --split test --frames 160 \
  > "$R/dair/when2com_weights.md"  # its per-agent weights: how often the roadside unit's link survives pruning

"$PY" experiments/visibility_recall.py "$RUNS/no_fusion" "data.root=$DATA" \
  "$R"/{no_fusion,late,early,max,concat,attention,where2comm,when2com,v2vnet,disconet,cobevt,v2xvit,bm2cp}.npz \
  > "$R/visibility.md"
"$PY" experiments/comm_cells.py "$RUNS/bm2cp" "data.root=$DATA" --split test > "$R/bm2cp_comm_cells.md"

W2C_THRESHOLDS="0.01 0.02 0.03 0.05 0.07 0.1 0.15 0.2 0.3"  # Where2comm's sweep, both datasets
HYBRID_THRESHOLDS="0.0 0.02 0.05 0.1 0.2 0.3 0.5"  # BM2CP's hybrid-cell threshold sweep, both datasets
TABLE2_ROWS="ego=camera,nearby=lidar ego=camera,nearby=both ego=lidar,nearby=lidar ego=lidar,nearby=both
  ego=both,nearby=camera ego=both,nearby=lidar ego=both,nearby=both"  # the paper's 7 rows (ego, nearby)
for run in bm2cp bm2cp_dropout; do  # Table 2
  out=$R/table2; [ $run = bm2cp ] || out=$R/table2_dropout
  for s in $TABLE2_ROWS; do
    [ -f "$out/$s.yaml" ] || $BM2CP eval "$RUNS/$run" --split test --sensors "$s" --out "$out/$s.yaml" > /dev/null
  done
done
mkdir -p "$R/dair/table2"  # the paper's Table 2 is on DAIR-V2X: the same 7 rows for bm2cp-dair
for s in $TABLE2_ROWS; do
  [ -f "$R/dair/table2/$s.yaml" ] || $BM2CP eval "$RUNS/dair/bm2cp" --split test --sensors "$s" \
    --out "$R/dair/table2/$s.yaml" > /dev/null
done
"$PY" experiments/comm_sweep.py "$RUNS/dair/where2comm" "data.root=$DAIR" --out "$R/dair/where2comm_sweep" \
  --values $W2C_THRESHOLDS | tee "$R/dair/where2comm_sweep.md"
"$PY" experiments/comm_sweep.py "$RUNS/dair/bm2cp" "data.root=$DAIR" --key model.params.preference.hybrid_threshold \
  --out "$R/dair/bm2cp_sweep" --values $HYBRID_THRESHOLDS | tee "$R/dair/bm2cp_sweep.md"
mkdir -p "$R/dair/noise" "$R/dair/robust"
for n in 0 0.2 0.4 0.6; do  # localization noise and BM2CP-robust on dair-lite
  [ $n = 0 ] || [ -f "$R/dair/noise/bm2cp-$n.yaml" ] || $BM2CP eval "$RUNS/dair/bm2cp" --split test --noise-std "$n" \
    --out "$R/dair/noise/bm2cp-$n.yaml" > /dev/null
  [ -f "$R/dair/robust/bm2cp-$n.yaml" ] || $BM2CP eval "$RUNS/dair/bm2cp" --split test --noise-std "$n" \
    --pose-correction --out "$R/dair/robust/bm2cp-$n.yaml" > /dev/null
done
for n in 1 2 3 4 5; do  # Table 4a / 4b
  [ -f "$R/agents/$n.yaml" ] || $BM2CP eval "$RUNS/bm2cp" --split test --max-agents "$n" --out "$R/agents/$n.yaml" > /dev/null
done
for n in 1 2 3 4; do
  [ -f "$R/cameras/$n.yaml" ] || $BM2CP eval "$RUNS/bm2cp" --split test --max-cameras "$n" --out "$R/cameras/$n.yaml" > /dev/null
done

"$PY" experiments/comm_sweep.py "$RUNS/where2comm" "data.root=$DATA" --out "$R/where2comm_sweep" \
  --values $W2C_THRESHOLDS | tee "$R/where2comm_sweep.md"
W2C=$(awk '/^value:/{print $2}' "$R/where2comm_sweep/chosen.yaml")  # chosen on validation
# BM2CP's bandwidth knob: the hybrid cells' threshold (paper: 0, every hybrid cell sent); the others stay 0.5
"$PY" experiments/comm_sweep.py "$RUNS/bm2cp" "data.root=$DATA" --key model.params.preference.hybrid_threshold \
  --out "$R/bm2cp_sweep" --values $HYBRID_THRESHOLDS | tee "$R/bm2cp_sweep.md"

for n in 0.2 0.4 0.6; do
  for m in bm2cp attention; do
    [ -f "$R/noise/$m-$n.yaml" ] || $BM2CP eval "$RUNS/$m" --split test --noise-std "$n" --out "$R/noise/$m-$n.yaml" > /dev/null
  done
  [ -f "$R/noise/where2comm-$W2C-$n.yaml" ] || $BM2CP eval "$RUNS/where2comm" --split test --noise-std "$n" \
    "model.params.comm.threshold=$W2C" --out "$R/noise/where2comm-$W2C-$n.yaml" > /dev/null
done
for n in 0 0.2 0.4 0.6; do  # BM2CP-robust, at 0 too: what the correction costs when the shared poses are exact
  [ -f "$R/robust/bm2cp-$n.yaml" ] || $BM2CP eval "$RUNS/bm2cp" --split test --noise-std "$n" --pose-correction \
    --out "$R/robust/bm2cp-$n.yaml" > /dev/null
done
# wall-clock training time of every run (Table 1's and Table 3's "train h" columns)
"$PY" experiments/train_time.py "$RUNS" --out "$R/train_time.yaml"
"$PY" experiments/train_time.py "$RUNS/table3" --out "$R/table3/train_time.yaml"
"$PY" experiments/train_time.py "$RUNS/dair" --out "$R/dair/train_time.yaml"
echo "results in $R"
