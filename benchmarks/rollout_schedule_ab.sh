#!/bin/bash
# A/B of one trainer scheduling option in real training: 16 episodes (4 rounds of 4 envs, bfloat16
# training pass) with the defaults (A) and with FLAG (B), in the order A B B A so that a machine
# drifting in speed shows. FLAG is --no-pipeline (all envs step together; the default) or
# --pin-cpus (each env worker pinned to a CPU). Without RUN_DIR the episodes are a fresh run's
# first 16 (a near-random policy jams the network); with RUN_DIR, a copy of that 4-env bfloat16 run
# is resumed for 16 more (its trained policy keeps the traffic flowing) — --pin-cpus only, as a run
# refuses to resume with another pipeline setting (it rounds differently; A/B that with
# `train_throughput.py --pipeline on off off on --from-run RUN_DIR`). Both options make the same
# random draws, so A and B drive the same traffic (the arrivals printed must agree).
#     bash benchmarks/rollout_schedule_ab.sh [FLAG] [PYTHON_BIN_DIR] [RUN_DIR]   (defaults: --no-pipeline, .venv/bin)
set -euo pipefail
flag=${1:---no-pipeline}
bin=${2:-.venv/bin}
from=${3:-}
case "$flag" in
  --no-pipeline|--pin-cpus) ;;
  *) echo "FLAG must be --no-pipeline or --pin-cpus, not $flag" >&2; exit 2 ;;
esac
if [ -n "$from" ] && [ "$flag" = --no-pipeline ]; then
  echo "RUN_DIR needs --pin-cpus: a run cannot resume with another pipeline setting; use" \
       "python benchmarks/train_throughput.py --pipeline on off off on --from-run $from" >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for run in A B B A; do
  opts=()
  [ "$run" = B ] && opts=("$flag")
  out="$tmp/$run-$RANDOM"
  if [ -n "$from" ]; then
    cp -r "$from" "$out"
    start=$(tail -1 "$out/progress.csv" | awk -F, '{print $NF}')
    steps=$(( $(tail -1 "$out/progress.csv" | cut -d, -f2) + 11520 ))
    "$bin/sioux-marl" train --resume "$out" --total-steps "$steps" --checkpoint-every 1000 --no-progress "${opts[@]}" > /dev/null
  else
    start=0
    "$bin/sioux-marl" train --scenario sioux_falls --mode joint --total-steps 11520 --seed 0 --n-envs 4 --precision bfloat16 \
        --checkpoint-every 1000 --no-tensorboard --no-progress "${opts[@]}" --out "$out" > /dev/null
  fi
  echo "$run (${opts[*]:-defaults}): $(tail -1 "$out/progress.csv" | awk -F, -v s="$start" '{print $NF - s}') s; arrived $(cut -d, -f33 "$out/progress.csv" | tail -4 | tr '\n' ' ')"
done
