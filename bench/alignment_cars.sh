#!/usr/bin/env bash
# Alignment quality on the 47 shared cars (issue 16): preprocess with the preset's prior, fit one
# run per seed, and score the one-shot part segmentation of each run with two exemplar sets (the
# five drawn with seed 0, and the fixed set 350Z CS M3 RG XS), next to the prior-only and
# nearest-neighbour baselines. Prints each evaluation's tables and the fit's wall time.
# Usage: bench/alignment_cars.sh WORK [PRESET] [SEEDS...]     e.g. bench/alignment_cars.sh /tmp/align cpu-cars 0 1
#   Reruns skip what WORK already holds (a finished fit, a written evaluation).
set -euo pipefail
WORK=$1
PRESET=${2:-cpu-cars}
shift $(( $# > 1 ? 2 : 1 ))
SEEDS=("${@:-0}")
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
CARS=$ROOT/../shared/data/cars-vdrift
[ -d "$CARS" ] || { echo "needs the shared cars at $CARS" >&2; exit 1; }
mkdir -p "$WORK"

DATASET=$WORK/ds-$PRESET
[ -f "$DATASET/manifest.json" ] || "$BUILD/apps/preprocess/auv-preprocess" --input "$CARS/index.txt" --output "$DATASET" --preset "$PRESET"
for seed in "${SEEDS[@]}"; do
  RUN=$WORK/run-$PRESET-seed$seed
  if [ ! -f "$RUN/done" ]; then
    start=$(date +%s)
    if [ -f "$RUN/checkpoint.pt" ]; then
      "$BUILD/apps/fit/auv-fit" --out "$RUN" --resume
    else
      "$BUILD/apps/fit/auv-fit" --dataset "$DATASET" --preset "$PRESET" --out "$RUN" --seed "$seed"
    fi
    echo "fit wall time (this invocation): $(( $(date +%s) - start )) s" | tee "$RUN/done"
  fi
  for exemplars in seed0 fixed; do
    out=$RUN/eval-$exemplars
    [ -f "$out.md" ] && { cat "$out.md"; continue; }
    extra=()
    [ "$exemplars" = fixed ] && extra=(--exemplars 350Z,CS,M3,RG,XS)
    "$BUILD/apps/eval/auv-eval" --run "$RUN" "${extra[@]}" --json "$out.json" --markdown "$out.md" --images "$out-images" >/dev/null
    echo "== $PRESET seed $seed, exemplars $exemplars"; cat "$out.md"
  done
done
