#!/usr/bin/env bash
# The tools given bad input, as a user would give it, on two of the sample cars. Each case checks
# what the tool printed (errors on stderr, naming the problem), its exit status (non-zero, never
# an abort's 134) and that nothing already written was lost or half-written.
#   cli_cases.sh APPS_DIR SOURCE_DIR WORK_DIR CASE      (CASE "setup" makes WORK_DIR/{data,run,export})
set -uo pipefail
APPS=$1 SOURCE=$2 WORK=$3 CASE=$4
PRE=$APPS/preprocess/auv-preprocess FIT=$APPS/fit/auv-fit EXPORT=$APPS/export/auv-export
TRANSFER=$APPS/transfer/auv-transfer

fail() { echo "FAIL ($CASE): $*"; exit 1; }

# run NAME CMD...: runs the command with stdout and stderr kept in $WORK/$CASE/NAME.{out,err}.
run() {
  local name=$1; shift
  "$@" >"$WORK/$CASE/$name.out" 2>"$WORK/$CASE/$name.err"
  status=$?
  echo "\$ ${*#$APPS/} -> exit $status"; sed 's/^/  stderr: /' "$WORK/$CASE/$name.err" | head -5
}
# refused NAME PATTERN CMD...: the command must fail cleanly with PATTERN on stderr, no error on stdout.
refused() {
  local name=$1 pattern=$2; shift 2
  run "$name" "$@"
  [ "$status" -ne 0 ] || fail "$name: exit status 0"
  [ "$status" -ne 134 ] && [ "$status" -lt 128 ] || fail "$name: killed by a signal ($status)"
  grep -q -- "$pattern" "$WORK/$CASE/$name.err" || fail "$name: stderr lacks '$pattern'"
  ! grep -qi "error" "$WORK/$CASE/$name.out" || fail "$name: an error on stdout"
}
no_temporaries() { [ -z "$(find "$1" -name '.*.tmp*' 2>/dev/null)" ] || fail "temporary files left in $1: $(find "$1" -name '.*.tmp*')"; }

rm -rf "${WORK:?}/$CASE"  # each case starts afresh, whatever an earlier run left
mkdir -p "$WORK/$CASE"
case $CASE in
setup)
  rm -rf "$WORK/data" "$WORK/run" "$WORK/export" "$WORK/input"
  mkdir -p "$WORK/input"
  cp -r "$SOURCE/data/samples/cars/ATT" "$SOURCE/data/samples/cars/M8" "$WORK/input/"
  cat >"$WORK/tiny.toml" <<'TOML'
[dataset]
up = "+y"
front = "+x"
source_up = "+z"
source_front = "+y"
prior = "cars-sides"
[model]
voxel_resolution = 16
encoder_channels = [4, 8]
encoder_features = 16
shape_code = 8
uv_mapper_width = 32
masker_width = 16
generators = [{ width = 32, bases = 8 }, { width = 16, bases = 4 }]
[training]
learning_rate = 1e-3
points_per_step = 512
smoothness_anchors = 64
checkpoint_every = 1
min_prior_steps = 2
[[stages]]
epochs = 1
weights = { color = 1, normal = 0.1, xyz = 10, smooth = 10, prior = 1 }
[[stages]]
epochs = 1
weights = { color = 1, normal = 0.1, xyz = 1, smooth = 10, prior = 0 }
TOML
  $PRE --input "$WORK/input" --output "$WORK/data" --preset "$WORK/tiny.toml" --points 3000 --voxels 16 --jobs 1 || exit 1
  $FIT --dataset "$WORK/data" --preset "$WORK/tiny.toml" --out "$WORK/run" --threads 1 || exit 1
  $EXPORT --run "$WORK/run" --out "$WORK/export" --size 64 --threads 1 || exit 1
  ;;
export-sizes)
  for size in 0 65536; do
    refused "size-$size" "--size" $EXPORT --run "$WORK/run" --out "$WORK/$CASE/x$size" --size $size
    [ ! -e "$WORK/$CASE/x$size" ] || fail "--size $size wrote $WORK/$CASE/x$size"
  done
  ;;
export-failure-counted)
  # One shape file with a NaN point: that shape fails, the other is exported, exit status 1.
  cp -r "$WORK/data" "$WORK/$CASE/data"
  "${PYTHON:-python3}" - "$WORK/$CASE/data/shapes/M8/vertices_normals_colors_voxels.hdf5" <<'PY' || fail "h5py"
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    f["vertices"][5, 1] = float("nan")
PY
  run export $EXPORT --run "$WORK/run" --dataset "$WORK/$CASE/data" --out "$WORK/$CASE/export" --size 32 --threads 1
  [ "$status" -eq 1 ] || fail "exit status $status, not 1"
  grep -q "M8: not exported: .*'vertices' holds NaN" "$WORK/$CASE/export.err" || fail "no failure line for M8"
  grep -q "exported 1 shapes" "$WORK/$CASE/export.out" || fail "the count of exported shapes"
  [ -f "$WORK/$CASE/export/ATT/model.glb" ] && [ ! -e "$WORK/$CASE/export/M8" ] || fail "the folders"
  ;;
export-killed)
  # A killed export leaves its unfinished folder under a temporary name (a dead writer's): the next
  # export removes it and says so, and only complete folders stand under the shapes' names.
  cp -r "$WORK/export" "$WORK/$CASE/export"
  (exit 0) & dead=$!; wait $dead
  mkdir -p "$WORK/$CASE/export/.M8.tmp$dead-0" && echo "half" >"$WORK/$CASE/export/.M8.tmp$dead-0/model.obj"
  run export $EXPORT --run "$WORK/run" --out "$WORK/$CASE/export" --size 32 --threads 1 --shapes M8
  [ "$status" -eq 0 ] || fail "exit status $status"
  grep -q "removed .*\.M8\.tmp$dead-0, left by an export that did not finish" "$WORK/$CASE/export.out" || fail "not reported"
  no_temporaries "$WORK/$CASE/export"
  for f in model.obj model.mtl model_atlas.obj atlas.png model.glb chart-0.png chart-1.png; do
    [ -f "$WORK/$CASE/export/M8/$f" ] || fail "M8/$f missing"
  done
  ;;
damaged-checkpoint)
  cp -r "$WORK/run" "$WORK/$CASE/run"
  size=$(stat -c %s "$WORK/$CASE/run/checkpoint.pt")
  head -c 1024 /dev/zero | tr '\0' 'Z' | dd of="$WORK/$CASE/run/checkpoint.pt" bs=1 seek=$((size / 2)) conv=notrunc status=none
  cp "$WORK/$CASE/run/checkpoint.pt" "$WORK/$CASE/damaged.pt"
  refused resume "fails its CRC-32 checksum" $FIT --out "$WORK/$CASE/run" --resume --threads 1
  refused export "fails its CRC-32 checksum" $EXPORT --run "$WORK/$CASE/run" --out "$WORK/$CASE/export" --size 32
  cmp -s "$WORK/$CASE/run/checkpoint.pt" "$WORK/$CASE/damaged.pt" || fail "the checkpoint was changed"
  [ ! -e "$WORK/$CASE/export" ] || fail "auv-export wrote files from a damaged checkpoint"
  ;;
full-disk)
  # A file size limit stands in for a full disk (writes past it fail with EFBIG; SIGXFSZ ignored).
  refused fit "cannot write" bash -c "trap '' XFSZ; ulimit -f 48; exec $FIT --dataset $WORK/data --preset $WORK/tiny.toml --out $WORK/$CASE/run --threads 1"
  no_temporaries "$WORK/$CASE/run"
  ;;
fit-twice)
  # The second auv-fit on one --out is refused while the first runs; the first is not disturbed.
  $FIT --dataset "$WORK/data" --preset "$WORK/tiny.toml" --out "$WORK/$CASE/run" --threads 1 --epochs-scale 200 \
    >"$WORK/$CASE/first.out" 2>&1 &
  first=$!
  for _ in $(seq 100); do grep -q "^epoch" "$WORK/$CASE/first.out" && break; sleep 0.1; done
  refused second "another process is training in this run folder" \
    $FIT --dataset "$WORK/data" --preset "$WORK/tiny.toml" --out "$WORK/$CASE/run" --threads 1
  refused resume "another process is training in this run folder" $FIT --out "$WORK/$CASE/run" --resume --threads 1
  kill -0 $first 2>/dev/null || fail "the first fit ended early: $(tail -3 "$WORK/$CASE/first.out")"
  kill -TERM $first; wait $first
  ;;
transfer-cell)
  refused cell "--cell" $TRANSFER --exports "$WORK/export" --grid 2 --cell 0 --out "$WORK/$CASE/t"
  [ ! -e "$WORK/$CASE/t" ] || fail "auv-transfer --cell 0 wrote $WORK/$CASE/t"
  ;;
preprocess-counts)
  for option in "--jobs 0" "--jobs -3" "--neighbours 0" "--points 0"; do
    refused "${option// /}" "${option%% *}" $PRE --input "$WORK/input" --output "$WORK/$CASE/data" $option
    [ ! -e "$WORK/$CASE/data" ] || fail "$option: wrote $WORK/$CASE/data"
  done
  ;;
valid-glb)
  # Khronos's validator on every GLB the tools wrote from the sample cars: zero errors.
  [ -n "${GLTF_VALIDATOR:-}" ] && [ -f "$GLTF_VALIDATOR/index.js" ] || { echo "SKIP: gltf-validator not installed (scripts/setup.sh)"; exit 77; }
  $TRANSFER --exports "$WORK/export" --grid 2 --cell 32 --out "$WORK/$CASE/transfer" || fail "auv-transfer"
  node "$SOURCE/tests/reliability/validate_glb.js" "$WORK"/export/*/model.glb "$WORK/$CASE/transfer/transfer.glb" || fail "validator"
  ;;
*) fail "unknown case" ;;
esac
echo "ok: $CASE"
