#!/usr/bin/env bash
# The 48-scene lite data of issue #28 (more places at the training cost of the 12 x 40 frames: 48 training scenes
# x 10 frames 0.4 s apart, 8 validation and 16 test scenes), its trainings and its evaluations, in one place.
#
#   experiments/lite48.sh data  DATA_ROOT                       # dair-lite-48, dair-lite-48-opv2v, opv2v-lite-48
#   experiments/lite48.sh train DATA RUNS "LANE1 METHODS" ["LANE2 METHODS"]   # e.g. ... "bm2cp-dair no_fusion-dair"
#   experiments/lite48.sh eval  DATA RUNS RESULTS "METHODS"     # test split + predictions; bm2cp: sweeps + probes
#   Table 3 (ablations, multi-scale BM2CP, 6 epochs): METHOD table3/VARIANT, e.g. train ... "table3/bm2cp
#   table3/bm2cp_modal_equal table3/bm2cp_modal_none" "table3/bm2cp_depth_none table3/bm2cp_depth_ego
#   table3/bm2cp_collab_max table3/bm2cp_collab_concat", then eval ... RESULTS "table3/bm2cp ..."
#
# data: dair-lite-48-opv2v is dair-lite-48's validate and test scenes again (same seed, same worlds) in the OPV2V
# layout, which carries the simulator's depth images (the DAIR layout has none): the camera-parts probe measures
# depth there. Train: one CPU thread per lane, `--resume` (a finished run returns at once), the packaged
# 12-epoch lite schedule; RUNS/RUNS.md logs each start / end with its commit. A METHOD is a packaged experiment
# lite-METHOD. Set BM2CP (default .venv/bin/bm2cp) to train from a worktree of a fixed commit:
#   BM2CP="env PYTHONPATH=$WT $PWD/.venv/bin/python -m bm2cp.cli" experiments/lite48.sh train ...
# (run from inside the worktree so that its bm2cp is the one imported).
set -euo pipefail
cd "$(dirname "$0")/.."
BM2CP=${BM2CP:-.venv/bin/bm2cp}
PY=${PY:-.venv/bin/python}
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
SIM=(--frames 10 --seed 2023 --no-progress frame_stride=4)
cmd=$1; shift

case $cmd in
  data)
    root=$1
    $BM2CP simulate --preset dair-lite --out "$root/dair-lite-48" --scenarios train=48,validate=8,test=16 "${SIM[@]}"
    $BM2CP simulate --preset dair-lite --format opv2v --out "$root/dair-lite-48-opv2v" \
      --scenarios validate=8,test=16 "${SIM[@]}"
    $BM2CP simulate --preset opv2v-lite --out "$root/opv2v-lite-48" --scenarios train=48,validate=8,test=16 "${SIM[@]}"
    ;;
  train)
    data=$1 runs=$2; shift 2
    mkdir -p "$runs"
    lane() {
      for m in $1; do
        experiment=lite-$m extra=()
        case $m in  # bm2cp_dropout[-dair]: lite-bm2cp[-dair] with sensor drop-out 0.1 / 0.1 (Table 2's second half)
          bm2cp_dropout*) experiment=lite-bm2cp${m#bm2cp_dropout}
            extra=(data.sensor_dropout.lidar_prob=0.1 data.sensor_dropout.camera_prob=0.1) ;;
          table3/*)  # Table 3 on dair-lite: a registered variant (bm2cp, bm2cp_modal_equal, ...) of the multi-scale
            # BM2CP at a common 6-epoch schedule (lite_report.py's ABLATIONS)
            experiment=lite-bm2cp-ms-dair extra=("model.name=${m#table3/}" optim.epochs=6)
            mkdir -p "$runs/table3" ;;
        esac
        echo "$(date -u +%FT%TZ) start $m commit $(git rev-parse --short HEAD) data $data" >> "$runs/RUNS.md"
        $BM2CP train "$experiment" "data.root=$data" data.num_workers=0 run.progress=false "${extra[@]}" \
          --out "$runs/$m" --resume >> "$runs/$m.train.log" 2>&1 && rc=0 || rc=$?
        echo "$(date -u +%FT%TZ) end $m rc $rc" >> "$runs/RUNS.md"
      done
    }
    for l in "$@"; do lane "$l" & done
    wait
    ;;
  eval)
    data=$1 runs=$2 out=$3 methods=$4
    mkdir -p "$out"
    for m in $methods; do
      mkdir -p "$(dirname "$out/$m")"
      [ -f "$out/$m.yaml" ] || $BM2CP eval "$runs/$m" "data.root=$data" --split test \
        --save-predictions "$out/$m.npz" --out "$out/$m.yaml" > "$out/$m.eval.log" 2>&1
      case $m in
        no_fusion*)  # late fusion: the no_fusion detector's boxes sent
          late=late${m#no_fusion}
          [ -f "$out/$late.yaml" ] || $BM2CP eval "$runs/$m" "data.root=$data" --split test --fusion late \
            --save-predictions "$out/$late.npz" --out "$out/$late.yaml" > "$out/$late.eval.log" 2>&1 ;;
        where2comm*)  # Where2comm's confidence threshold, chosen on validation
          "$PY" experiments/comm_sweep.py "$runs/$m" "data.root=$data" --out "$out/${m}_sweep" \
            --values 0.01 0.02 0.03 0.05 0.07 0.1 0.15 0.2 0.3 > "$out/${m}_sweep.md" ;;
        bm2cp*)
          # the hybrid-cell threshold, chosen on validation (the paper's 0 sends every hybrid cell)
          "$PY" experiments/comm_sweep.py "$runs/$m" "data.root=$data" --key model.params.preference.hybrid_threshold \
            --out "$out/${m}_sweep" --values 0.0 0.02 0.05 0.1 0.2 0.3 0.5 > "$out/${m}_sweep.md"
          # cameras off everywhere: what the cameras add, on the boxes the ego camera sees with few ego points
          [ -f "$out/${m}_nocam.yaml" ] || $BM2CP eval "$runs/$m" "data.root=$data" --split test \
            --sensors ego=lidar,nearby=lidar --save-predictions "$out/${m}_nocam.npz" --out "$out/${m}_nocam.yaml" \
            > "$out/${m}_nocam.eval.log" 2>&1
          depth=()  # the same scenes with depth images: hidden boxes are not camera-seen, and pixels count
          [ -d "$data-opv2v" ] && depth=(--depth-root "$data-opv2v")
          "$PY" experiments/visibility_recall.py "$runs/$m" "$out/$m.npz" "$out/${m}_nocam.npz" "data.root=$data" \
            "${depth[@]}" > "$out/${m}_visibility.md"
          "$PY" experiments/comm_cells.py "$runs/$m" "data.root=$data" --split test > "$out/${m}_comm_cells.txt"
          depth_data=$data
          [ -d "$data-opv2v" ] && depth_data=$data-opv2v
          "$PY" experiments/camera_parts_probe.py "$runs/$m" "data.root=$depth_data" --split test \
            > "$out/${m}_camera_parts.txt"
          "$PY" experiments/camera_parts_probe.py "$runs/$m" "data.root=$data" --split test \
            > "$out/${m}_filter.txt"
          mkdir -p "$out/${m}_table2"  # Table 2: the paper's 7 sensor rows (ego, nearby)
          for s in ego=camera,nearby=lidar ego=camera,nearby=both ego=lidar,nearby=lidar ego=lidar,nearby=both \
                   ego=both,nearby=camera ego=both,nearby=lidar ego=both,nearby=both; do
            [ -f "$out/${m}_table2/$s.yaml" ] || $BM2CP eval "$runs/$m" "data.root=$data" --split test --sensors "$s" \
              --out "$out/${m}_table2/$s.yaml" > /dev/null 2>&1
          done ;;
      esac
    done
    ;;
  *) echo "usage: experiments/lite48.sh data|train|eval ..." >&2; exit 2 ;;
esac
