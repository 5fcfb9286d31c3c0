#!/usr/bin/env bash
# Texturing cars outside the training set (issue 10): train on 42 of the 47 shared cars, fit the
# other 5 with their textures removed, then score the one-shot segmentation of the fitted cars
# next to the training cars' and put training cars' textures on them.
# Usage: bench/holdout_cars.sh DATASET WORK [PRESET]
#   DATASET  the 47 cars preprocessed with --preset vdrift-cars (docs/results.md)
#   WORK     a scratch folder (created)
set -euo pipefail
DATASET=$(realpath "$1")
WORK=$2
PRESET=${3:-cpu-quick}
BUILD=$(dirname "$0")/../build
CARS=$(dirname "$0")/../../shared/data/cars-vdrift
HELD_OUT=(AX2 F40 KF1K MI TL)  # every ninth car by name, so the split is the same each time
mkdir -p "$WORK"

# The training set: the dataset's shapes less the held-out ones (their files linked, not copied).
/usr/bin/python3 - "$DATASET" "$WORK/train" "${HELD_OUT[@]}" <<'PY'
import json, os, sys
source, target, held = sys.argv[1], sys.argv[2], set(sys.argv[3:])
manifest = json.load(open(os.path.join(source, "manifest.json")))
manifest["shapes"] = [s for s in manifest["shapes"] if s["name"] not in held]
os.makedirs(os.path.join(target, "shapes"), exist_ok=True)
for s in manifest["shapes"]:
    link = os.path.join(target, "shapes", s["name"])
    if not os.path.exists(link):
        os.symlink(os.path.join(source, "shapes", s["name"]), link)
json.dump(manifest, open(os.path.join(target, "manifest.json"), "w"), indent=2)
PY
[ -f "$WORK/run/checkpoint.pt" ] || "$BUILD/apps/fit/auv-fit" --dataset "$WORK/train" --preset "$PRESET" --out "$WORK/run"
[ -d "$WORK/export" ] || "$BUILD/apps/export/auv-export" --run "$WORK/run" --out "$WORK/export"

# The held-out cars as a user's untextured meshes: the same OBJ, its materials without images.
mkdir -p "$WORK/untextured"
for car in "${HELD_OUT[@]}"; do
  sed "s/^mtllib .*/mtllib $car.mtl/" "$CARS/$car/model.obj" > "$WORK/untextured/$car.obj"
  sed -e '/^map_Kd/d' -e 's/^Kd .*/Kd 0.7 0.7 0.7/' "$CARS/$car/model.mtl" > "$WORK/untextured/$car.mtl"
done
MESHES=$(printf "$WORK/untextured/%s.obj," "${HELD_OUT[@]}")
time "$BUILD/apps/transfer/auv-transfer" --fit "${MESHES%,}" --run "$WORK/run" --exports "$WORK/export" \
    --out "$WORK/fitted" --texture 350Z,ATT,M8,RG

# One-shot segmentation with the fit's model on the 42 training cars and the 5 fitted ones
# together (exemplars: training cars), every car's labels from its parts.json.
/usr/bin/python3 - "$WORK" "$CARS" <<'PY'
import json, os, shutil, sys
work, cars = sys.argv[1], sys.argv[2]
train = json.load(open(os.path.join(work, "train", "manifest.json")))
fitted = json.load(open(os.path.join(work, "fitted", "dataset", "manifest.json")))
combined = os.path.join(work, "combined")
os.makedirs(os.path.join(combined, "shapes"), exist_ok=True)
os.makedirs(os.path.join(work, "labels"), exist_ok=True)
for folder, manifest in ((os.path.join(work, "train"), train), (os.path.join(work, "fitted", "dataset"), fitted)):
    for s in manifest["shapes"]:
        link = os.path.join(combined, "shapes", s["name"])
        if not os.path.exists(link):
            os.symlink(os.path.realpath(os.path.join(folder, "shapes", s["name"])), link)
        shutil.copy(os.path.join(cars, s["name"], "parts.json"), os.path.join(work, "labels", s["name"] + ".json"))
train["shapes"] += fitted["shapes"]
train["shapes"].sort(key=lambda s: s["name"])
json.dump(train, open(os.path.join(combined, "manifest.json"), "w"), indent=2)
PY
"$BUILD/apps/eval/auv-eval" --run "$WORK/fitted/fit" --dataset "$WORK/combined" --labels-dir "$WORK/labels" \
    --exemplars 350Z,CS,M3,RG,XS --json "$WORK/eval.json" --markdown "$WORK/eval.md"
