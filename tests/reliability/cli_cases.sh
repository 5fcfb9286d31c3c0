#!/usr/bin/env bash
# The tools given bad input, as a user would give it, on two of the sample cars. Each case checks
# what the tool printed (errors on stderr, naming the problem), its exit status (non-zero, never
# an abort's 134) and that nothing already written was lost or half-written.
#   cli_cases.sh APPS_DIR SOURCE_DIR WORK_DIR CASE      (CASE "setup" makes WORK_DIR/{data,run,export})
set -uo pipefail
APPS=$1 SOURCE=$2 WORK=$3 CASE=$4
PRE=$APPS/preprocess/auv-preprocess FIT=$APPS/fit/auv-fit EXPORT=$APPS/export/auv-export
TRANSFER=$APPS/transfer/auv-transfer SYNTH=$APPS/synth/auv-synth SVR=$APPS/svr/auv-svr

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

# --- Killed runs (the killed-* cases) -----------------------------------------------------------
# Each tool is stopped at seeded moments: fractions of an uninterrupted run's wall time (measured
# first, in the case itself, under the same load), one in each of KILL_MOMENTS equal slices of
# [5 %, 95 %] so that early, middle and late moments are all tried, and once as soon as a temporary
# file of the tool appears (a write in progress). AUVNET_KILL_SEED replays (or varies) the moments.
KILL_SEED=${AUVNET_KILL_SEED:-1} KILL_MOMENTS=${AUVNET_KILL_MOMENTS:-3}

# moments SECONDS WRITING: one "DELAY" line per seeded moment, then the glob WRITING.
moments() {
  local i u
  echo "kill moments of seed $KILL_SEED (AUVNET_KILL_SEED=$KILL_SEED replays them), of $1 s uninterrupted" >&2
  for ((i = 0; i < KILL_MOMENTS; i++)); do
    u=$(printf '%s %s %d' "$KILL_SEED" "$CASE" "$i" | cksum | cut -d' ' -f1)  # CRC-32: the same everywhere
    awk -v t="$1" -v i="$i" -v n="$KILL_MOMENTS" -v u="$((u % 1000))" 'BEGIN { printf "%.3f\n", t * (0.05 + 0.9 * (i + u / 1000) / n) }'
  done
  echo "$2"
}

# timed NAME CMD...: runs CMD like run, fails unless it exits 0; sets seconds to its wall time.
timed() {
  local start=$EPOCHREALTIME
  run "$@"
  [ "$status" -eq 0 ] || fail "$1: exit status $status"
  seconds=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.3f", b - a }')
}

# stop_at NAME SIGNAL WHEN CMD...: starts CMD (output in NAME.{out,err}) and sends SIGNAL after
# WHEN seconds, or, when WHEN is a glob, as soon as a file matches it. Sets stopped to 1 when the
# signal found the process running, to 0 when it had ended first (that moment then tests nothing).
stop_at() {
  local name=$1 signal=$2 when=$3 pid; shift 3
  "$@" >"$WORK/$CASE/$name.out" 2>"$WORK/$CASE/$name.err" &
  pid=$!
  if [[ $when == /* ]]; then
    while kill -0 "$pid" 2>/dev/null && ! compgen -G "$when" >/dev/null; do :; done
  else
    sleep "$when"
  fi
  kill "-$signal" "$pid" 2>/dev/null
  { wait "$pid"; } 2>/dev/null  # the shell's own "Killed" notice is not the tool's output
  # Told by the exit status (a kill "succeeds" on a process that ended but is not reaped yet):
  # 137 is SIGKILL's, 143 SIGTERM's before auv-fit handles it, 130 auv-fit's own "stopped".
  case $? in 137) stopped=$([ "$signal" = KILL ] && echo 1 || echo 0) ;; 130 | 143) stopped=1 ;; *) stopped=0 ;; esac
}

# kill_moment NAME SIGNAL WHEN PREPARE CMD...: stop_at after PREPARE (a command that sets up the
# output folder). A run faster than the measured one (the machine less loaded) may end before a
# late moment: then the moment is tried again at half its delay, up to three times. Leaves the
# delay used in `when`.
kill_moment() {
  local name=$1 signal=$2 prepare=$4 try
  when=$3
  shift 4
  for try in 1 2 3; do
    $prepare
    stop_at "$name" "$signal" "$when" "$@"
    [ "$stopped" -eq 1 ] || [[ $when == /* ]] || [ "$try" -eq 3 ] || { when=$(awk -v t="$when" 'BEGIN { printf "%.3f", t / 2 }'); continue; }
    break
  done
}

# readable killed|--finished [--same-parameters RUN_A RUN_B] PATH...: every file under a final name
# reads back (after a kill, the dead writer's temporaries and a torn last log line are allowed;
# --finished allows neither); with --same-parameters, the two runs' parameters are equal bit for bit.
readable() {
  local mode=$1; shift
  "$CHECK_OUTPUTS" ${mode#killed} "$@" >"$WORK/$CASE/check.out" 2>&1 || fail "$(cat "$WORK/$CASE/check.out")"
}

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
  # A killed export may also leave the chart frames' temporary file in the run folder.
  cp -r "$WORK/export" "$WORK/$CASE/export" && cp -r "$WORK/run" "$WORK/$CASE/run"
  (exit 0) & dead=$!; wait $dead
  mkdir -p "$WORK/$CASE/export/.M8.tmp$dead-0" && echo "half" >"$WORK/$CASE/export/.M8.tmp$dead-0/model.obj"
  echo '{"charts": [' >"$WORK/$CASE/run/.chart_frames.json.tmp$dead-0"
  run export $EXPORT --run "$WORK/$CASE/run" --out "$WORK/$CASE/export" --size 32 --threads 1 --shapes M8
  [ "$status" -eq 0 ] || fail "exit status $status"
  grep -q "removed .*\.M8\.tmp$dead-0, left by an export that did not finish" "$WORK/$CASE/export.out" || fail "not reported"
  grep -q "removed .*\.chart_frames\.json\.tmp$dead-0, left by a process that was killed" "$WORK/$CASE/export.out" ||
    fail "the chart frames' temporary file: not reported"
  no_temporaries "$WORK/$CASE/export"
  no_temporaries "$WORK/$CASE/run"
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
  # A file size limit stands in for a full disk (writes past it fail with EFBIG; SIGXFSZ ignored),
  # set between the sizes of a tool's files so that the largest write fails: each tool must name
  # the file (its final name), leave nothing half-written and keep what was there before.
  limited() { local kb=$1; shift; (trap '' XFSZ && ulimit -f "$kb" && exec "$@"); }  # limited KIB CMD...
  kb() { echo $(($(stat -c %s "$1") / 1024 / 2)); }  # half the file's size, in ulimit's KiB
  # auv-fit, a new run: 48 KiB holds the previews (16 KiB), not the first checkpoint (400 KiB).
  refused fit "$WORK/$CASE/run/checkpoint.pt: cannot write the checkpoint" \
    limited 48 "$FIT" --dataset "$WORK/data" --preset "$WORK/tiny.toml" --out "$WORK/$CASE/run" --threads 1
  readable --finished "$WORK/$CASE/run"
  # auv-fit --resume of a run stopped mid-way: the next checkpoint cannot be written, the last one
  # stays as it was, and a resume with room finishes the run.
  stop_at stopped TERM "$WORK/$CASE/resumed/checkpoint.pt" \
    "$FIT" --dataset "$WORK/data" --preset "$WORK/tiny.toml" --out "$WORK/$CASE/resumed" --threads 1 --epochs-scale 5
  cp "$WORK/$CASE/resumed/checkpoint.pt" "$WORK/$CASE/before.pt"
  refused resume "$WORK/$CASE/resumed/checkpoint.pt: cannot write the checkpoint" \
    limited "$(kb "$WORK/$CASE/before.pt")" "$FIT" --out "$WORK/$CASE/resumed" --resume --threads 1
  cmp "$WORK/$CASE/before.pt" "$WORK/$CASE/resumed/checkpoint.pt" || fail "the last checkpoint was changed"
  readable --finished "$WORK/$CASE/resumed"
  run resume-with-room "$FIT" --out "$WORK/$CASE/resumed" --resume --threads 1
  [ "$status" -eq 0 ] || fail "the resume with room exited $status"
  # auv-export over an earlier export: the OBJs (250 KiB and more) cannot be written; the earlier
  # shape folders stay whole.
  cp -r "$WORK/export" "$WORK/$CASE/export"
  refused export "$WORK/$CASE/export/M8/model.obj: cannot write" \
    limited "$(kb "$WORK/export/ATT/model.obj")" "$EXPORT" --run "$WORK/run" --out "$WORK/$CASE/export" --size 64 --threads 1
  diff -r "$WORK/export" "$WORK/$CASE/export" || fail "the earlier export was changed"
  # auv-preprocess adding M8 to a dataset that holds ATT: M8's shape file cannot be written (once
  # SIGSEGV at exit, in HDF5's clean-up of the file its failed close left open).
  cp -r "$WORK/data" "$WORK/$CASE/data" && rm -r "$WORK/$CASE/data/shapes/M8"
  refused preprocess "$WORK/$CASE/data/shapes/M8/vertices_normals_colors_voxels.hdf5: cannot write" \
    limited "$(kb "$WORK/data/shapes/M8/vertices_normals_colors_voxels.hdf5")" "$PRE" --input "$WORK/input" \
      --output "$WORK/$CASE/data" --preset "$WORK/tiny.toml" --points 3000 --voxels 16 --jobs 1
  cmp "$WORK/data/shapes/ATT/vertices_normals_colors_voxels.hdf5" "$WORK/$CASE/data/shapes/ATT/vertices_normals_colors_voxels.hdf5" ||
    fail "ATT's shape file was changed"
  [ ! -e "$WORK/$CASE/data/shapes/M8/vertices_normals_colors_voxels.hdf5" ] || fail "M8's shape file stands"
  readable --finished "$WORK/$CASE/data"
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
  $SYNTH train --exports "$WORK/export" --size 16 --out "$WORK/$CASE/linear.pt" || fail "auv-synth train"
  $SYNTH sample --model "$WORK/$CASE/linear.pt" --exports "$WORK/export" --count 2 --cell 32 --out "$WORK/$CASE/synth" \
    || fail "auv-synth sample"
  node "$SOURCE/tests/reliability/validate_glb.js" "$WORK"/export/*/model.glb "$WORK/$CASE/transfer/transfer.glb" \
    "$WORK/$CASE"/synth/*/sample-*/model.glb || fail "validator"
  ;;
svr)
  # auv-svr's whole path on the tiny run: views of both cars, a model trained on ATT alone, a
  # textured mesh predicted from one view of M8 (the held-out car) and the texture put on M8's own
  # mesh, the evaluation against the nearest-texture baseline; then bad input at each step.
  C=$WORK/$CASE
  run render $SVR render --dataset "$WORK/data" --out "$C/views" --size 64 --azimuths 4 --elevations 20
  [ "$status" -eq 0 ] || fail "render: exit status $status"
  run train $SVR train --run "$WORK/run" --views "$C/views" --exports "$WORK/export" --out "$C/svr.pt" --exclude M8 \
    --epochs 30 --batch 4 --points 512 --threads 1
  [ "$status" -eq 0 ] || fail "train: exit status $status"
  grep -q "training on 1 shapes x 4 views, 30 epochs" "$C/train.out" || fail "train: no summary line"
  grep -q "^epoch 30/30 " "$C/train.out" || fail "train: no line for the last epoch"
  run predict $SVR predict --run "$WORK/run" --model "$C/svr.pt" --image "$C/views/M8/view_01.png" --out "$C/predicted" \
    --resolution 32 --threads 1
  [ "$status" -eq 0 ] || fail "predict: exit status $status"
  run on-mesh $SVR predict --run "$WORK/run" --model "$C/svr.pt" --image "$C/views/M8/view_01.png" --out "$C/on-mesh" \
    --mesh "$WORK/input/M8/model.obj" --threads 1
  [ "$status" -eq 0 ] || fail "predict --mesh: exit status $status"
  for out in predicted on-mesh; do
    for f in model.obj model.mtl model.glb chart-0.png chart-1.png; do [ -s "$C/$out/$f" ] || fail "$out/$f missing"; done
  done
  if [ -n "${GLTF_VALIDATOR:-}" ] && [ -f "$GLTF_VALIDATOR/index.js" ]; then
    node "$SOURCE/tests/reliability/validate_glb.js" "$C/predicted/model.glb" "$C/on-mesh/model.glb" || fail "validator"
  fi
  run eval $SVR eval --run "$WORK/run" --model "$C/svr.pt" --views "$C/views" --exports "$WORK/export" --out "$C/eval" \
    --inputs 1 --resolution 32 --chamfer-points 500 --cell 48 --threads 1
  [ "$status" -eq 0 ] || fail "eval: exit status $status"
  grep -q "^1/1 M8 camera 1: SSIM 0\.[0-9]* (baseline 0\.[0-9]*, nearest ATT)" "$C/eval.out" || fail "eval: no line for M8"
  grep -q "| SSIM, input view (higher is better) | 0\.[0-9]* | 0\.[0-9]* |" "$C/eval/svr.md" || fail "eval: svr.md"
  [ "$(od -An -tx1 -j1 -N3 "$C/eval/svr_sheet.png" | tr -d ' \n')" = 504e47 ] || fail "eval: svr_sheet.png is no PNG"

  echo "not an image" >"$C/note.png"
  refused image-missing "$C/none.png: no such file" $SVR predict --run "$WORK/run" --model "$C/svr.pt" --image "$C/none.png" --out "$C/x"
  refused image-text "$C/note.png: not an image OpenCV can read" \
    $SVR predict --run "$WORK/run" --model "$C/svr.pt" --image "$C/note.png" --out "$C/x"
  cp "$C/svr.pt" "$C/damaged.pt"
  size=$(stat -c %s "$C/damaged.pt")
  head -c 512 /dev/zero | tr '\0' 'Z' | dd of="$C/damaged.pt" bs=1 seek=$((size / 2)) conv=notrunc status=none
  refused model-damaged "fails its CRC-32 checksum" \
    $SVR predict --run "$WORK/run" --model "$C/damaged.pt" --image "$C/views/M8/view_01.png" --out "$C/x"
  refused model-foreign "not an SVR model" \
    $SVR predict --run "$WORK/run" --model "$WORK/run/checkpoint.pt" --image "$C/views/M8/view_01.png" --out "$C/x"
  [ ! -e "$C/x" ] || fail "a refused prediction wrote $C/x"
  cp -r "$C/predicted" "$C/predicted-before"
  refused out-kept "note.png" \
    $SVR predict --run "$WORK/run" --model "$C/svr.pt" --image "$C/note.png" --out "$C/predicted"
  diff -r "$C/predicted-before" "$C/predicted" >/dev/null || fail "a refused prediction changed the earlier one"
  refused all-excluded "no shapes left to train on" $SVR train --run "$WORK/run" --views "$C/views" \
    --exports "$WORK/export" --out "$C/y.pt" --exclude ATT,M8
  refused no-views "cameras.json: no such file" $SVR train --run "$WORK/run" --views "$C/predicted" --exports "$WORK/export" \
    --out "$C/y.pt"
  cp -r "$C/views" "$C/views-short" && rm "$C/views-short/ATT/view_02.png"
  refused view-missing "views-short/ATT/view_02.png: no such view" $SVR train --run "$WORK/run" --views "$C/views-short" \
    --exports "$WORK/export" --out "$C/y.pt"
  refused eval-camera "input camera 9 is not one of the 4 cameras" $SVR eval --run "$WORK/run" --model "$C/svr.pt" \
    --views "$C/views" --exports "$WORK/export" --out "$C/e" --inputs 9
  [ ! -e "$C/y.pt" ] && [ ! -e "$C/e" ] || fail "a refused command wrote its output"
  ;;
killed-preprocess)
  # One shape after the other, 20000 points each so that the writes are a good part of the run. A
  # shape file that stood complete after the kill must be skipped by the re-run, not redone; the
  # finished dataset is byte-identical to the reference.
  pre() { echo "$PRE" --input "$WORK/input" --output "$WORK/$CASE/$1" --preset "$WORK/tiny.toml" --points 20000 --voxels 16 --jobs 1; }
  timed reference $(pre reference)
  n=0
  for when in $(moments "$seconds" "$WORK/$CASE/out/shapes/*/.*.tmp*"); do
    n=$((n + 1))
    kill_moment "killed-$n" KILL "$when" "rm -rf $WORK/$CASE/out" $(pre out)
    readable killed "$WORK/$CASE/out"
    kept=$(cd "$WORK/$CASE/out/shapes" 2>/dev/null && ls -d */vertices_normals_colors_voxels.hdf5 2>/dev/null | cut -d/ -f1)
    echo "moment $n: SIGKILL at ${when/#\/*/a write} of ${seconds} s (killed: $stopped): complete after it: ${kept:-none}; $(head -1 "$WORK/$CASE/check.out")"
    run "rerun-$n" $(pre out)
    [ "$status" -eq 0 ] || fail "moment $n: the re-run exited $status"
    for name in $kept; do
      grep -q "^$name: already done, skipped" "$WORK/$CASE/rerun-$n.out" || fail "moment $n: the complete $name was redone"
    done
    readable --finished "$WORK/$CASE/out"
    diff -r "$WORK/$CASE/reference" "$WORK/$CASE/out" || fail "moment $n: the dataset differs from the uninterrupted run's"
  done
  ;;
killed-fit)
  # 40 epochs (--epochs-scale 20), a checkpoint after each: the moments fall in training, not only
  # in LibTorch's start. After a SIGKILL the run is resumed from its last checkpoint (or started
  # again when it has none); after a SIGTERM auv-fit stops mid-epoch and writes one. The finished
  # run must hold the reference's parameters bit for bit (one thread both), the same previews and
  # the same log (but for each epoch's seconds).
  fit_new() { echo "$FIT" --dataset "$WORK/data" --preset "$WORK/tiny.toml" --out "$WORK/$CASE/$1" --threads 1 --epochs-scale 20; }
  untimed_log() { sed 's/"seconds":[-0-9.e+]*,//' "$1"; }
  timed reference $(fit_new reference)
  n=0
  for when in $(moments "$seconds" "$WORK/$CASE/out/.checkpoint.pt.tmp") TERM; do
    n=$((n + 1))
    signal=KILL
    if [ "$when" = TERM ]; then  # Ctrl-C's path, in the middle of the run
      signal=TERM when=$(awk -v t="$seconds" 'BEGIN { printf "%.3f", t / 2 }')
    fi
    kill_moment "killed-$n" $signal "$when" "rm -rf $WORK/$CASE/out" $(fit_new out)
    readable killed "$WORK/$CASE/out"
    # An epoch auv-fit reported is never lost: its line is printed after its checkpoint is written.
    reported=$(grep -c "^epoch" "$WORK/$CASE/killed-$n.out")
    kept=$(sed -n 's/.*checkpoint.pt: epoch //p' "$WORK/$CASE/check.out")
    [ "${kept:-0}" -ge "$reported" ] || fail "moment $n: $reported epochs reported, the checkpoint holds ${kept:-none}"
    echo "moment $n: SIG$signal at ${when/#\/*/a checkpoint write} of ${seconds} s (stopped: $stopped): $reported epochs reported, checkpoint at epoch ${kept:-none}; $(head -1 "$WORK/$CASE/check.out")"
    if [ -f "$WORK/$CASE/out/checkpoint.pt" ]; then
      run "resume-$n" "$FIT" --out "$WORK/$CASE/out" --resume --threads 1
    else
      run "resume-$n" $(fit_new out)
    fi
    [ "$status" -eq 0 ] || fail "moment $n: the resumed fit exited $status"
    echo "  then: $(grep -o 'resuming at .*' "$WORK/$CASE/resume-$n.out" || echo 'started again (no checkpoint)')"
    readable --finished --same-parameters "$WORK/$CASE/reference" "$WORK/$CASE/out" "$WORK/$CASE/out"
    diff -r "$WORK/$CASE/reference/previews" "$WORK/$CASE/out/previews" || fail "moment $n: other previews"
    for f in run.json preset.toml; do cmp "$WORK/$CASE/reference/$f" "$WORK/$CASE/out/$f" || fail "moment $n: $f"; done
    cmp <(untimed_log "$WORK/$CASE/reference/losses.jsonl") <(untimed_log "$WORK/$CASE/out/losses.jsonl") ||
      fail "moment $n: another loss log"
  done
  ;;
killed-export)
  # Into a folder holding an earlier export of the same run (the setup's): after every kill each
  # of its entries (the shape folders, index.html) is still there and whole (the earlier one or its
  # finished replacement, which are byte-identical), so nothing earlier is lost. The run's chart
  # frames are fitted again each time (removed from the copy), so kills land in that step too. The
  # reference is written where the killed runs write, then moved aside (the results page shows the
  # folder's path).
  fresh_run() { rm -rf "$WORK/$CASE/run" && cp -r "$WORK/run" "$WORK/$CASE/run" && rm "$WORK/$CASE/run/chart_frames.json"; }
  earlier_export() { rm -rf "$WORK/$CASE/export" && cp -r "$WORK/export" "$WORK/$CASE/export" && fresh_run; }
  fresh_run
  timed reference "$EXPORT" --run "$WORK/$CASE/run" --out "$WORK/$CASE/export" --size 64 --threads 1
  mv "$WORK/$CASE/export" "$WORK/$CASE/reference" && mv "$WORK/$CASE/run" "$WORK/$CASE/run-reference"
  n=0
  for when in $(moments "$seconds" "$WORK/$CASE/export/.*.tmp*"); do
    n=$((n + 1))
    kill_moment "killed-$n" KILL "$when" earlier_export "$EXPORT" --run "$WORK/$CASE/run" --out "$WORK/$CASE/export" --size 64 --threads 1
    readable killed "$WORK/$CASE/export" "$WORK/$CASE/run"
    for name in $(ls "$WORK/export"); do  # the earlier one (another folder's page) or the finished one
      diff -r "$WORK/export/$name" "$WORK/$CASE/export/$name" >/dev/null ||
        diff -r "$WORK/$CASE/reference/$name" "$WORK/$CASE/export/$name" >/dev/null || fail "moment $n: $name lost or changed by the kill"
    done
    left=$(cd "$WORK/$CASE/export" && ls -d .*.tmp* 2>/dev/null)
    echo "moment $n: SIGKILL at ${when/#\/*/a write} of ${seconds} s (killed: $stopped): left ${left:-no temporaries}; $(head -1 "$WORK/$CASE/check.out")"
    run "rerun-$n" "$EXPORT" --run "$WORK/$CASE/run" --out "$WORK/$CASE/export" --size 64 --threads 1
    [ "$status" -eq 0 ] || fail "moment $n: the re-run exited $status"
    for stale in $left; do
      grep -q "removed .*/$stale, left by an export that did not finish" "$WORK/$CASE/rerun-$n.out" || fail "moment $n: $stale not reported"
    done
    readable --finished "$WORK/$CASE/export" "$WORK/$CASE/run"
    diff -r "$WORK/$CASE/reference" "$WORK/$CASE/export" || fail "moment $n: the export differs from the uninterrupted run's"
    cmp "$WORK/$CASE/run-reference/chart_frames.json" "$WORK/$CASE/run/chart_frames.json" || fail "moment $n: other chart frames"
  done
  ;;
*) fail "unknown case" ;;
esac
echo "ok: $CASE"
