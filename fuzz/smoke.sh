#!/usr/bin/env bash
# A short libFuzzer run for ctest (fuzz_smoke_NAME): every input in the given folders (seeds and
# kept crash inputs) first, then RUNS mutated inputs from a fixed seed: the same inputs in the
# same order on every run, so the test's verdict does not depend on the machine's load. Fails on
# any crash, leak, timeout or out-of-memory; skips (exit 77) with the reason when the fuzz tree
# has not been built.
# Usage: smoke.sh FUZZER WORK_DIR RUNS INPUT_FOLDER...
set -uo pipefail
fuzzer=$1 work=$2 runs=$3
shift 3
if [ ! -x "$fuzzer" ]; then
  echo "SKIP: $fuzzer is not built (the fuzz tree: scripts/setup.sh, or fuzz/README.md)"
  exit 77
fi
folders=()
for folder in "$@"; do
  [ -d "$folder" ] && folders+=("$folder")
done
rm -rf "$work" && mkdir -p "$work/new"
# New inputs go to $work/new, never into the source tree's folders; crash files to $work.
# libFuzzer's own error exit code is 77, ctest's skip code here: ask for 1 instead.
"$fuzzer" -seed=1 -runs="$runs" -timeout=20 -rss_limit_mb=2048 -error_exitcode=1 -timeout_exitcode=1 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/new" "${folders[@]}"
status=$?
if [ "$status" -ne 0 ]; then
  echo "FAIL: $fuzzer exited with $status; the input is in $work (crash-*, leak-*, timeout-*, oom-*)"
  exit 1
fi
