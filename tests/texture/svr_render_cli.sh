#!/usr/bin/env bash
# auv-svr render as a user runs it, on two sample cars at small settings (a few seconds): the files
# and cameras it writes, the same bytes on a second run, bad arguments refused before anything is
# written, and a shape that fails reported by name while the other is still rendered.
#   svr_render_cli.sh APPS_DIR CARS_DIR WORK_DIR
set -uo pipefail
APPS=$1 CARS=$2 WORK=$3
PRE=$APPS/preprocess/auv-preprocess SVR=$APPS/svr/auv-svr

fail() { echo "FAIL: $*"; exit 1; }
# run NAME ARGS...: auv-svr with stdout and stderr kept in $WORK/NAME.{out,err}; sets status.
run() {
  local name=$1; shift
  "$SVR" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err"
  status=$?
  echo "\$ auv-svr ${*#$WORK/} -> exit $status"; sed 's/^/  stderr: /' "$WORK/$name.err" | head -3
}
# refused NAME PATTERN ARGS...: a clean failure (no signal) with PATTERN on stderr, OUT not made.
refused() {
  local name=$1 pattern=$2; shift 2
  run "$name" render --dataset "$WORK/data" --out "$WORK/$name" "$@"
  [ "$status" -ne 0 ] && [ "$status" -lt 128 ] || fail "$name: exit status $status"
  grep -q -- "$pattern" "$WORK/$name.err" || fail "$name: stderr lacks '$pattern'"
  [ ! -e "$WORK/$name" ] || fail "$name: wrote $WORK/$name"
}

rm -rf "${WORK:?}" && mkdir -p "$WORK/input"
cp -r "$CARS/ATT" "$CARS/M8" "$WORK/input/"
"$PRE" --input "$WORK/input" --output "$WORK/data" --preset cpu-cars --points 3000 --voxels 16 --jobs 1 \
  >"$WORK/preprocess.out" 2>&1 || fail "auv-preprocess: $(tail -3 "$WORK/preprocess.out")"

run views render --dataset "$WORK/data" --out "$WORK/views" --size 32 --azimuths 3 --elevations 20
[ "$status" -eq 0 ] || fail "exit status $status"
grep -q "^1/2 ATT .* 3 views" "$WORK/views.out" || fail "no progress line for ATT"
for car in ATT M8; do
  for view in 00 01 02; do
    # The PNG header's width and height (32, 32), bit depth 8 and colour type 6: RGBA.
    [ "$(od -An -tx1 -j16 -N10 "$WORK/views/$car/view_$view.png" | tr -d ' \n')" = 00000020000000200806 ] ||
      fail "$car/view_$view.png: not a 32 x 32 RGBA PNG"
  done
done
[ ! -e "$WORK/views/ATT/view_03.png" ] || fail "more views than cameras"
python3 - "$WORK/views/cameras.json" <<'PY' || fail "cameras.json"
import json, math, sys
cameras = json.load(open(sys.argv[1]))["cameras"]
assert [c["file"] for c in cameras] == ["view_00.png", "view_01.png", "view_02.png"], cameras
for c in cameras:
    assert c["size"] == 32 and c["fov_degrees"] == 40 and c["target"] == [0, 0, 0] and c["up"] == [0, 1, 0], c
    assert abs(math.dist(c["eye"], [0, 0, 0]) - 2.2) < 1e-12, c
    # The origin, which every camera looks at, lands at the image centre at depth 2.2.
    x, y, depth = (sum(p * q for p, q in zip(row, [0, 0, 0, 1])) for row in c["projection"])
    assert abs(x / depth - 16) < 1e-9 and abs(y / depth - 16) < 1e-9 and abs(depth - 2.2) < 1e-12, c
assert cameras[0]["eye"][0] > 2 and cameras[0]["eye"][2] == 0, cameras[0]  # azimuth 0: in front, on +x
PY

run again render --dataset "$WORK/data" --out "$WORK/again" --size 32 --azimuths 3 --elevations 20
[ "$status" -eq 0 ] || fail "the second run: exit status $status"
diff -r "$WORK/views" "$WORK/again" >/dev/null || fail "a second run wrote other bytes"

refused size-0 "the side must be from 1 to 16384" --size 0
refused fov-180 "strictly between 0 and 180" --fov 180
refused elevation-90 "strictly between -90 and 90" --elevations 15,90
refused distance-0 "positive and finite" --distance 0
refused unknown-shape "shape 'Z4' is not among" --shapes Z4
cp -r "$WORK/views" "$WORK/before"
run other-cameras render --dataset "$WORK/data" --out "$WORK/views" --size 48
[ "$status" -eq 2 ] || fail "other cameras: exit status $status"
grep -q "cameras.json holds other cameras" "$WORK/other-cameras.err" || fail "other cameras: not refused"
diff -r "$WORK/before" "$WORK/views" >/dev/null || fail "other cameras: the earlier views were changed"

# M8's source mesh gone, and a dead run's unfinished folder left: that folder is removed and said
# so, M8 is reported with the reason, ATT rendered, M8's earlier views kept, exit status 1.
rm "$WORK/input/M8/model.obj"
(exit 0) & dead=$!; wait $dead
mkdir -p "$WORK/views/.M8.tmp$dead-0"
run failing render --dataset "$WORK/data" --out "$WORK/views" --size 32 --azimuths 3 --elevations 20
[ "$status" -eq 1 ] || fail "a failing shape: exit status $status, not 1"
grep -q "removed .*\.M8\.tmp$dead-0, left by a run that did not finish" "$WORK/failing.out" || fail "not reported"
grep -q "error: M8: not rendered: .*model.obj" "$WORK/failing.err" || fail "no failure line for M8"
grep -q "1 shapes not rendered" "$WORK/failing.err" || fail "the count of failed shapes"
grep -q "rendered 1 shapes" "$WORK/failing.out" || fail "the count of rendered shapes"
diff -r "$WORK/before" "$WORK/views" >/dev/null || fail "the views changed"
echo "ok"
