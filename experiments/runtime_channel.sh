#!/usr/bin/env bash
# The V2X runtime's measurements (bm2cp replay) for trained runs of BM2CP, Where2comm and attention:
#   - fp32 / fp16 / int8 on a perfect channel (AP and bytes on the wire; fp32 must equal `bm2cp eval`);
#   - 2, 3 and 5 agents at most at 10 Hz on a 27 Mbps channel (messages in time, collaborators used, AP), and
#     every agent with int8 values.
#
#   experiments/runtime_channel.sh RUNS_DIR DATA_DIR [FRAMES]
#
# RUNS_DIR holds bm2cp/, where2comm/ and attention/ run folders; results go to RUNS_DIR/results/runtime/.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=$1
DATA=$2
FRAMES=${3:-160}
BM2CP=${BM2CP:-.venv/bin/bm2cp}
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
R="$RUNS/results/runtime"
mkdir -p "$R"
for m in bm2cp where2comm attention; do
  [ -d "$RUNS/$m" ] || { echo "skip $m: no run folder $RUNS/$m"; continue; }
  for codec in fp32 fp16 int8; do
    out="$R/$m-$codec.yaml"
    [ -f "$out" ] || $BM2CP replay "$RUNS/$m" "data.root=$DATA" --frames "$FRAMES" --codec "$codec" --out "$out" \
      --save-predictions "$R/$m-$codec.npz" > /dev/null
  done
  for n in 2 3 5; do
    out="$R/$m-27mbps-agents$n.yaml"
    [ -f "$out" ] || $BM2CP replay "$RUNS/$m" "data.root=$DATA" "data.cooperative.max_agents=$n" --frames "$FRAMES" \
      --rate-mbps 27 --out "$out" > /dev/null
  done
  out="$R/$m-27mbps-int8.yaml"
  [ -f "$out" ] || $BM2CP replay "$RUNS/$m" "data.root=$DATA" --frames "$FRAMES" --rate-mbps 27 --codec int8 \
    --out "$out" > /dev/null
done
echo "results in $R"
