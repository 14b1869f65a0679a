#!/usr/bin/env bash
# The 12-epoch lite trainings of the README's tables, in two lanes (one CPU thread each), resumable across
# sessions on fresh machines:
#   - restores the unfinished runs of its lanes committed in experiments/progress/lite12/<method>/ (a run's
#     newest complete checkpoint, its config and metrics) into RUNS_DIR, unless RUNS_DIR already has a newer one;
#   - trains each lane's methods in turn with `bm2cp train ... --resume` (a finished run returns at once);
#   - `experiments/lite_lanes.sh --save RUNS_DIR` copies every unfinished run's newest checkpoint back into
#     experiments/progress/lite12/, which git ignores: it survives a session only on the same machine. Training
#     state is never committed (experiments/progress/README.md); a run that must outlive its machine restarts
#     from its last packaged weights (`model.init_from`).
#
#   experiments/lite_lanes.sh DATA_DIR RUNS_DIR "LANE1 METHODS" "LANE2 METHODS"
#   e.g. experiments/lite_lanes.sh data/opv2v-lite runs/lite12 "bm2cp early concat" "where2comm max"
#   dair-lite: experiments/lite_lanes.sh data/dair-lite runs/dair12 "early-dair disconet-dair" "bm2cp-dair"
#   (a METHOD trains the packaged experiment lite-METHOD into RUNS_DIR/METHOD; two names are not experiments:
#   `bm2cp_dropout` is lite-bm2cp with sensor drop-out 0.1 / 0.1 (Table 2 with drop-out training), and
#   `table3/VARIANT` is lite-bm2cp with model.name=VARIANT at the common 6-epoch schedule of Table 3, e.g.
#   "table3/bm2cp table3/bm2cp_modal_none")
#
# The data is `bm2cp simulate --preset opv2v-lite --out DATA_DIR --scenarios train=12,validate=3,test=4
# --frames 40 --seed 2023 --workers 2` (Embree's ray casting makes a re-simulation differ slightly between
# machines; a resumed run continues on the re-simulated frames). Logs: RUNS_DIR/<method>.train.log and
# RUNS_DIR/RUNS.md (start / end, commit, arguments).
set -euo pipefail
cd "$(dirname "$0")/.."
PROGRESS=experiments/progress/lite12
BM2CP=${BM2CP:-.venv/bin/bm2cp}
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1

last_step() {  # newest complete step-N folder of a run, or nothing
  ls -d "$1"/checkpoints/step-* 2>/dev/null | while read -r d; do
    [ -f "$d/model.safetensors" ] && [ -f "$d/state.safetensors" ] && echo "$d"; done | sort | tail -1
}

runs_in() {  # run folders of RUNS_DIR, as names relative to it: METHOD and table3/VARIANT
  for d in "$1"/*/ "$1"/table3/*/; do
    [ -d "$d" ] || continue
    d=${d%/}; echo "${d#"$1"/}"
  done
}

if [ "${1:-}" = "--save" ]; then
  RUNS=$2
  for m in $(runs_in "$RUNS"); do
    run=$RUNS/$m; last=$(last_step "$run" || true)
    [ -n "$last" ] || continue
    if grep -q "end $m rc 0" "$RUNS/RUNS.md" 2>/dev/null; then rm -rf "${PROGRESS:?}/$m"; continue; fi  # finished
    rm -rf "${PROGRESS:?}/$m"; mkdir -p "$PROGRESS/$m/checkpoints"
    cp -r "$last" "$PROGRESS/$m/checkpoints/"
    cp "$run/config.yaml" "$run/metrics.jsonl" "$PROGRESS/$m/"
    [ -f "$run/checkpoints/best.json" ] && cp "$run/checkpoints/best.json" "$PROGRESS/$m/checkpoints/"
    echo "saved $m at $(basename "$last")"
  done
  exit 0
fi

DATA=$1
RUNS=$2
mkdir -p "$RUNS"
for m in $(runs_in "$PROGRESS"); do
  case " $3 ${4:-} " in *" $m "*) ;; *) continue ;; esac  # only the runs of these lanes
  saved=$PROGRESS/$m; got=$(last_step "$saved" || true)
  [ -n "$got" ] || continue
  have=$(last_step "$RUNS/$m" || true)
  if [ -z "$have" ] || [ "$(basename "$got")" \> "$(basename "$have")" ]; then
    mkdir -p "$RUNS/$m/checkpoints"
    cp -r "$got" "$RUNS/$m/checkpoints/"
    cp "$saved/config.yaml" "$saved/metrics.jsonl" "$RUNS/$m/"
    [ -f "$saved/checkpoints/best.json" ] && cp "$saved/checkpoints/best.json" "$RUNS/$m/checkpoints/"
    echo "restored $m at $(basename "$got")"
  fi
done

# DiscoNet's frozen teacher: the packaged 12-epoch early-fusion weights (the early run of these lanes, so a
# resumed student distils from the same teacher on a fresh machine).
TEACHER=bm2cp/pretrained/lite-early.safetensors

lane() {
  for m in $1; do
    experiment=lite-$m; extra=()
    case $m in
      disconet) extra=("model.params.distill.teacher=$TEACHER") ;;
      disconet-dair) extra=("model.params.distill.teacher=$RUNS/early-dair") ;;  # same lane, after it
      bm2cp_dropout) experiment=lite-bm2cp
        extra=(data.sensor_dropout.lidar_prob=0.1 data.sensor_dropout.camera_prob=0.1) ;;
      table3/*) experiment=lite-bm2cp; extra=("model.name=${m#table3/}" optim.epochs=6) ;;
    esac
    mkdir -p "$(dirname "$RUNS/$m")"
    echo "$(date -u +%FT%TZ) start $m commit $(git rev-parse --short HEAD) $experiment ${extra[*]}" >> "$RUNS/RUNS.md"
    $BM2CP train "$experiment" "data.root=$DATA" data.num_workers=0 run.progress=false "${extra[@]}" \
      --out "$RUNS/$m" --resume >> "$RUNS/$m.train.log" 2>&1 && rc=0 || rc=$?
    echo "$(date -u +%FT%TZ) end $m rc $rc" >> "$RUNS/RUNS.md"
  done
}
lane "$3" &
lane "${4:-}" &
wait
