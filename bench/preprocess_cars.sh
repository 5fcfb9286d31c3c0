#!/usr/bin/env bash
# Times auv-preprocess over all 47 shared VDrift cars, from scratch, with 1 and with 2 jobs.
# Prints the per-stage seconds per shape and the wall time of each run.
# Usage: bench/preprocess_cars.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
cars="$root/../shared/data/cars-vdrift"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for jobs in 1 2; do
  echo "== $jobs job(s)"
  "$build/apps/preprocess/auv-preprocess" --input "$cars" --output "$out/j$jobs" --preset vdrift-cars \
    --jobs "$jobs" | tail -2
done
echo "== re-run (every shape complete: all skipped)"
"$build/apps/preprocess/auv-preprocess" --input "$cars" --output "$out/j2" --preset vdrift-cars --jobs 2 | tail -1
du -sh "$out/j2"
