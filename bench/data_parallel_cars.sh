#!/usr/bin/env bash
# Data-parallel speed (issue 20, docs/results.md "Data-parallel training"): the default preset's
# fit of a dataset, one process with 2 threads against 2 ranks with 1 thread each (on 127.0.0.1),
# alternating in one run for ROUNDS rounds. Each fit is stopped (SIGTERM, which auv-fit answers as Ctrl-C) once its log
# holds EPOCHS epochs; prints per round each epoch's median seconds over epochs 2..EPOCHS (rank
# 0's, which include its wait for the other), shapes per second and the all-reduce's share.
# Usage: bench/data_parallel_cars.sh DATASET WORK [ROUNDS] [EPOCHS] [PRESET]
set -euo pipefail
dataset=$1 work=$2 rounds=${3:-3} epochs=${4:-5} preset=${5:-cpu-cars}
fit=$(dirname "$0")/../build/apps/fit/auv-fit
mkdir -p "$work"

# Starts the given fits (one per rank), stops them all once RUN's log has $epochs lines.
run_until() {
  local run=$1
  shift
  rm -rf "$run"
  local pids=()
  for command in "$@"; do
    eval "exec $command" > "$run.$((${#pids[@]})).log" 2>&1 &
    pids+=($!)
  done
  until [[ -f $run/losses.jsonl ]] && (($(wc -l < "$run/losses.jsonl") >= epochs)); do
    sleep 1
    kill -0 "${pids[0]}" 2>/dev/null || { echo "the fit into $run ended early:"; cat "$run".*.log; exit 1; }
  done
  kill -TERM "${pids[@]}"
  wait "${pids[@]}" || true
}

# "median epoch seconds, shapes per second, all-reduce share" of RUN's log, epochs 2.. on.
summary() {
  python3 - "$1/losses.jsonl" "$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['shapes']))" "$dataset/manifest.json")" <<'PY'
import json, statistics, sys
lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip()][1:]
shapes = int(sys.argv[2])
seconds = statistics.median(l["seconds"] for l in lines)
sync = statistics.median(l.get("sync_seconds", 0) / l["seconds"] for l in lines)
print(f"{seconds:.2f} s/epoch, {shapes / seconds:.2f} shapes/s, all-reduce {100 * sync:.1f} %")
PY
}

common="--dataset $dataset --preset $preset --seed 0 --threads"
for round in $(seq "$rounds"); do
  port=$((29600 + round))
  run_until "$work/one" "$fit $common 2 --out $work/one"
  echo "round $round  1 process x 2 threads: $(summary "$work/one")"
  run_until "$work/two" "$fit $common 1 --out $work/two --world-size 2 --rank 0 --master 127.0.0.1:$port" \
                        "$fit $common 1 --out $work/two --world-size 2 --rank 1 --master 127.0.0.1:$port"
  echo "round $round  2 ranks x 1 thread:     $(summary "$work/two")"
done
