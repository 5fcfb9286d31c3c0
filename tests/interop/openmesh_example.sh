#!/usr/bin/env bash
# apps/examples/openmesh_aligned_uvs on a real export: one sample car preprocessed, fitted for a
# few steps at tiny sizes and exported, then handed to OpenMesh by the example. Checks that every
# chart's faces arrive with the UVs the export wrote and that OpenMesh writes them per corner.
#   openmesh_example.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
BUILD=$1 SOURCE=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK/input"
cp -r "$SOURCE/data/samples/cars/M8" "$WORK/input/"
PRESET=$SOURCE/tests/interop/example_run.toml
"$BUILD/apps/preprocess/auv-preprocess" --input "$WORK/input" --output "$WORK/data" --preset "$PRESET" \
    --points 2000 --voxels 16 --jobs 1 >/dev/null
"$BUILD/apps/fit/auv-fit" --dataset "$WORK/data" --preset "$PRESET" --out "$WORK/run" --threads 1 >/dev/null
"$BUILD/apps/export/auv-export" --run "$WORK/run" --out "$WORK/export" --size 32 --threads 1 >/dev/null

"$BUILD/apps/examples/openmesh_aligned_uvs/openmesh_aligned_uvs" "$WORK/export/M8" "$WORK/M8-openmesh.obj" | tee "$WORK/example.out"
fail() { echo "FAIL: $*"; exit 1; }
faces=$(grep -c '^f ' "$WORK/export/M8/model.obj")
grep -q "^[0-9]* vertices, $faces faces in OpenMesh" "$WORK/example.out" || fail "not all $faces faces reached OpenMesh"
# Each chart's faces and UV box as OpenMesh saw them must be those of auv-export's file itself.
awk '/^vt / { n++; u[n] = $2; v[n] = $3 }
     /^usemtl / { m = $2 }
     /^f / { faces[m]++
             for (i = 2; i <= 4; i++) { split($i, c, "/"); t = c[2]
               if (!(m in lo_u) || u[t] < lo_u[m]) lo_u[m] = u[t]; if (!(m in hi_u) || u[t] > hi_u[m]) hi_u[m] = u[t]
               if (!(m in lo_v) || v[t] < lo_v[m]) lo_v[m] = v[t]; if (!(m in hi_v) || v[t] > hi_v[m]) hi_v[m] = v[t] } }
     END { for (m in faces) printf "%s %d faces, uv [%.3f, %.3f] x [%.3f, %.3f]\n", m, faces[m], lo_u[m], hi_u[m], lo_v[m], hi_v[m] }' \
    "$WORK/export/M8/model.obj" | sort >"$WORK/exported.txt"
sed -n 's/^material \([^ ]*\) ([^)]*): /\1 /p' "$WORK/example.out" | sort >"$WORK/seen.txt"
[ "$(wc -l <"$WORK/exported.txt")" -ge 2 ] || fail "the export has fewer than two charts"
diff "$WORK/exported.txt" "$WORK/seen.txt" || fail "OpenMesh saw other charts or UVs than auv-export wrote"
# OpenMesh's file: a texture coordinate per face corner, on every face.
[ "$(grep -c '^vt ' "$WORK/M8-openmesh.obj")" -ge 3 ] || fail "no texture coordinates written"
[ "$(grep -cE '^f [0-9]+/[0-9]+ [0-9]+/[0-9]+ [0-9]+/[0-9]+' "$WORK/M8-openmesh.obj")" -eq "$faces" ] ||
  fail "not every face written with its corners' texture coordinates"
echo "ok"
