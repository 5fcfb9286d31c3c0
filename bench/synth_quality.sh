#!/usr/bin/env bash
# Texture synthesis figures (issue 18, docs/results.md "Texture synthesis"): every fourth texture
# by name (from the second) held out, the linear model and the generator trained on the rest with
# auv-synth, then bench/synth_quality scores their samples against the held-out textures.
# Usage: bench/synth_quality.sh --exports EXPORTS|--images FOLDER WORK [GENERATOR_STEPS]
#   EXPORTS  an auv-export folder (the 47 cars: auv-export --size 128 of a cpu-cars run)
#   FOLDER   aligned images (auv-align2d's OUT/aligned: the 400 faces)
#   WORK     scratch folder for the model files (created); GENERATOR_STEPS 0 skips the generator
set -euo pipefail
kind=$1 source=$(realpath "$2") work=$3 steps=${4:-5000}
build=$(dirname "$0")/../build
mkdir -p "$work"
if [[ $kind == --exports ]]; then
  names=$(find "$source" -mindepth 2 -maxdepth 2 -name model.obj -printf '%h\n' | xargs -n1 basename | sort)
else
  names=$(find "$source" -maxdepth 1 -name '*.png' -printf '%f\n' | sed 's/\.png$//' | sort)
fi
holdout=$(awk 'NR % 4 == 2' <<<"$names" | paste -sd,)
models=(--model "$work/linear.pt")
"$build/apps/synth/auv-synth" train "$kind" "$source" --model linear --holdout "$holdout" --out "$work/linear.pt"
if ((steps > 0)); then
  [[ -f $work/generator.pt ]] || "$build/apps/synth/auv-synth" train "$kind" "$source" --model generator \
      --channels 32 --steps "$steps" --threads 1 --holdout "$holdout" --out "$work/generator.pt"
  models+=(--model "$work/generator.pt")
fi
"$build/bench/synth_quality" "$kind" "$source" --holdout "$holdout" "${models[@]}" --sheet "$work/renders.png"
