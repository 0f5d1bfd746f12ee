#!/bin/bash
# A/B of the trainer's rollout schedule in real training: the first 16 episodes (4 rounds of 4
# envs, bfloat16 training pass) from scratch, pipelined (the default) and lockstep (--no-pipeline),
# in the order A B B A so that a machine drifting in speed shows. Both schedules make the same
# random draws, so both drive the same traffic (the arrivals printed must agree).
#     bash benchmarks/rollout_schedule_ab.sh [PYTHON_BIN_DIR]   (default: .venv/bin)
set -euo pipefail
bin=${1:-.venv/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for mode in on off off on; do
  flag=""
  [ "$mode" = off ] && flag="--no-pipeline"
  out="$tmp/$mode-$RANDOM"
  "$bin/sioux-marl" train --scenario sioux_falls --mode joint --total-steps 11520 --seed 0 --n-envs 4 --precision bfloat16 \
      --checkpoint-every 1000 --no-tensorboard --no-progress $flag --out "$out" > /dev/null
  echo "pipeline $mode: $(tail -1 "$out/progress.csv" | awk -F, '{print $NF}') s; arrived $(cut -d, -f33 "$out/progress.csv" | tail -4 | tr '\n' ' ')"
done
