#!/usr/bin/env bash
# The results pages in a real browser (issue 24): auv-export, auv-transfer, auv-synth sample and
# auv-eval --images on the tiny run of tests/reliability (two sample cars; its setup fixture fits it)
# write their index.html, and
# headless Chromium opens each from the file system (view_page.js): no error logged, every view
# drew a car, every image loaded, and each hybrid of the transfer table wears its texture's colours. Screenshots
# stay in WORK. Skips (exit 77) where chromium or node is missing.
#
# usage: page_in_browser.sh APPS_DIR TINY_RUN WORK
set -uo pipefail
apps=$1 run=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
chromium=${CHROMIUM:-$(command -v chromium || true)}
if [[ -z $chromium ]] || ! command -v node >/dev/null; then
  echo "SKIP: needs chromium and node (scripts/setup.sh installs them)"
  exit 77
fi
[[ -f $run/checkpoint.pt ]] || { echo "no tiny run in $run (the reliability_cli_setup fixture makes it)"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$apps/export/auv-export" --run "$run" --out "$work/export" --size 64 --threads 1 >"$work/export.log" 2>&1 ||
  fail "auv-export: $(cat "$work/export.log")"
"$apps/transfer/auv-transfer" --exports "$work/export" --grid 2 --cell 64 --out "$work/transfer" \
  >"$work/transfer.log" 2>&1 || fail "auv-transfer: $(cat "$work/transfer.log")"
# Textures drawn from a linear model of the exported charts, worn by the exported cars.
"$apps/synth/auv-synth" train --exports "$work/export" --size 16 --out "$work/linear.pt" --threads 1 \
  >"$work/synth.log" 2>&1 || fail "auv-synth train: $(cat "$work/synth.log")"
"$apps/synth/auv-synth" sample --model "$work/linear.pt" --exports "$work/export" --count 2 --cell 32 \
  --out "$work/synth" --threads 1 >>"$work/synth.log" 2>&1 || fail "auv-synth sample: $(cat "$work/synth.log")"
# auv-eval's label images (the sample cars' parts.json) on a page of their own.
"$apps/eval/auv-eval" --run "$run" --points 2000 --images "$work/eval" --threads 1 >"$work/eval.log" 2>&1 ||
  fail "auv-eval: $(cat "$work/eval.log")"
for page in export transfer synth eval; do
  [[ -f $work/$page/index.html ]] || fail "auv-$page wrote no $work/$page/index.html"
done
grep -q 'M8-learned-chart-0.png' "$work/eval/index.html" || fail "the eval page does not show M8's label images"
grep -q 'data-geometry="M8"' "$work/export/index.html" || fail "the export page has no view of M8"

# One browser for the four pages: its start is a good part of the time.
node "$here/view_page.js" --chromium "$chromium" --check-transfer "$work/export/index.html" "$work/export.png" \
  "$work/transfer/index.html" "$work/transfer.png" "$work/synth/index.html" "$work/synth.png" \
  "$work/eval/index.html" "$work/eval.png" ||
  fail "a page in the browser (screenshots: $work/{export,transfer,synth,eval}.png)"
echo "the four pages drew every view and image: $work/{export,transfer,synth,eval}.png"
