#!/usr/bin/env bash
# Runs every shell command of README.md, in the order the README gives them, then its Python
# blocks (where the bindings are built), and fails as soon as one fails, so that the README cannot
# drift from what the tools do. It runs after the README's
# two set-up commands (scripts/setup.sh, ctest), which it skips, in a scratch folder where
# build/ and data/ point into this checkout, so the commands' out/ stays out of the way.
#
# usage: scripts/readme_check.sh [--quick] [--build DIR] [--work DIR]
#   --quick      small settings (a few minutes on 2 cores instead of about an hour): the flags in
#                QUICK below are set to smaller values, or added, in the commands of their tool
#   --build DIR  the build tree whose tools are run (default: ./build)
#   --work DIR   scratch folder, emptied first (default: a new temporary one, removed at the end)
# Also: README_CHECK_QUICK=1 is the same as --quick. CI runs it as the ctest test
# readme_commands_run (label readme): ctest --test-dir build -L readme --output-on-failure
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
work=
quick=${README_CHECK_QUICK:-0}
while (($#)); do
  case $1 in
    --quick) quick=1 ;;
    --build) build=$(cd "$2" && pwd); shift ;;
    --work) work=$2; shift ;;
    *) echo "readme_check: unknown argument '$1' (see the usage at the top of $0)" >&2; exit 2 ;;
  esac
  shift
done

# Quick settings: "TOOL FLAG VALUE", or "TOOL:SUBCOMMAND FLAG VALUE" for one subcommand's flag
# (auv-synth train). The README's own value is replaced, or the flag added.
QUICK=(
  "auv-fit --epochs-scale 0.01"
  "auv-fit --min-prior-steps 40"
  "auv-export --size 256"
  "auv-transfer --epochs 1"
  "auv-transfer --size 256"
  "auv-transfer --cell 160"
  "auv-eval --points 4000"
  "auv-align2d --minutes 0.5"
  "auv-align2d --epochs 3"
  "auv-align2d --band-epochs 1"
  "auv-align2d --prior-epochs 1"
  "auv-synth:train --steps 20"
  "auv-svr:render --azimuths 4"
  "auv-svr:train --epochs 30"
  "auv-svr:eval --inputs 1,5"
  "auv-svr:eval --chamfer-points 2000"
)

# The README's ```sh blocks, one command per line (backslash continuations joined), without the
# set-up commands.
mapfile -t commands < <(awk '
  /^```sh[[:space:]]*$/ { inside = 1; next }
  /^```/ { inside = 0; next }
  inside {
    line = $0
    if (sub(/\\[[:space:]]*$/, "", line)) { pending = pending line; next }
    line = pending line; pending = ""
    if (line ~ /^[[:space:]]*$/ || line ~ /^[[:space:]]*(scripts\/setup\.sh|ctest)[[:space:]]/) next
    print line
  }' "$root/README.md")
if ((${#commands[@]} == 0)); then
  echo "readme_check: no commands found in $root/README.md" >&2
  exit 1
fi

# FLAG set to VALUE in command $1: replaced where the command gives it, else added. A trailing
# comment is left as it is (it may name the flag with its default).
set_flag() {
  local command=$1 flag=$2 value=$3 comment=
  if [[ $command == *" #"* ]]; then
    comment=" #${command#* #}"
    command=${command%% #*}
  fi
  if [[ $command =~ (^|[[:space:]])$flag[[:space:]]+[^[:space:]]+ ]]; then
    local given=${BASH_REMATCH[0]}
    command=${command/"$given"/${given%%$flag*}$flag $value}
  else
    command="$command $flag $value"
  fi
  printf '%s' "$command$comment"
}

if [[ -z $work ]]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
rm -rf "$work"
mkdir -p "$work"
ln -s "$build" "$work/build"
ln -s "$root/data" "$work/data"

used=()
n=0
for command in "${commands[@]}"; do
  n=$((n + 1))
  if ((quick)); then
    for rule in "${QUICK[@]}"; do
      read -r tool flag value <<<"$rule"
      if [[ $command == *"/${tool/:/ } "* ]]; then
        command=$(set_flag "$command" "$flag" "$value")
        used+=("$rule")
      fi
    done
  fi
  echo "== readme command $n/${#commands[@]}: $command"
  start=$SECONDS
  if ! (cd "$work" && bash -euo pipefail -c "$command"); then
    echo "readme_check: README command $n failed (exit status above): $command" >&2
    exit 1
  fi
  echo "== command $n done in $((SECONDS - start)) s"
done

# Then the README's ```python blocks, in order (they read out/run and out/export), where the
# Python package is built, with the interpreter it was built for.
if [[ -d $build/bindings/python/auvnet ]]; then
  python=$(sed -n 's/^Python3_EXECUTABLE:[^=]*=//p' "$build/CMakeCache.txt")
  mapfile -d '' blocks < <(awk '
    /^```python[[:space:]]*$/ { inside = 1; block = ""; next }
    inside && /^```/ { inside = 0; printf "%s%c", block, 0; next }
    inside { block = block $0 "\n" }' "$root/README.md")
  for block in "${blocks[@]}"; do
    n=$((n + 1))
    echo "== readme python block $n: $(head -c 60 <<<"$block")..."
    start=$SECONDS
    if ! (cd "$work" && PYTHONPATH="$build/bindings/python" "${python:-python3}" -c "$block"); then
      echo "readme_check: README python block $n failed (exit status above)" >&2
      exit 1
    fi
    echo "== block $n done in $((SECONDS - start)) s"
  done
fi

# A quick setting whose tool the README no longer runs means this table has drifted from it.
if ((quick)); then
  for rule in "${QUICK[@]}"; do
    if [[ " ${used[*]} " != *" $rule "* ]]; then
      echo "readme_check: the quick setting '$rule' matched no README command; update QUICK in $0" >&2
      exit 1
    fi
  done
fi
# The pages the README promises, opened from the disk in headless Chromium where it is installed:
# no error logged, every view drew its shape (tests/viewer/view_page.js; screenshots in the work folder).
pages=()
for page in out/export/index.html out/transfer/index.html out/chair-export/index.html out/chair-transfer/index.html; do
  [[ -f $work/$page ]] || { echo "readme_check: the README's commands wrote no $page" >&2; exit 1; }
  pages+=("$work/$page" "$work/$(dirname "$page" | tr / -).png")
done
if command -v chromium >/dev/null && command -v node >/dev/null; then
  node "$root/tests/viewer/view_page.js" "${pages[@]}" --timeout 300 >"$work/view_page.log" 2>&1 || {
    cat "$work/view_page.log" >&2
    echo "readme_check: the pages failed in the browser (screenshots: $work/out-*.png)" >&2
    exit 1
  }
  grep ' views, ' "$work/view_page.log"
else
  echo "readme_check: SKIP opening the pages in a browser: no chromium or node (scripts/setup.sh installs them)"
fi
echo "readme_check: all $n README commands and Python blocks ran"
