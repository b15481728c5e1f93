#!/bin/sh
# A soak of the demo outside the test suite: FRAMES (default 10,000) frames of
# random play (--random-input: camera and light moves, key presses, technique,
# V and R switches, resizes of the frame or the window) on the default scene,
# headless under validation, while the scene file is swapped every SWAP
# seconds between a broken copy (the reload fails, the previous scene stays)
# and the good one (it reloads). Then the same play windowed under Xvfb when
# xvfb-run is installed (SOAK_WINDOWED=0: not). It fails unless
# every frame ran, the layer counted 0 errors and the second half's highest
# resident memory is less than 2 % over the first half's (the demo's
# "memory:" line; the second half replays the first, so a run that does not
# leak reaches no new high).
#   tools/soak.sh [FRAMES] [SEED]     (from anywhere; builds build/ first)
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
FRAMES=${1:-10000}
SEED=${2:-1}
SWAP=${SWAP:-20}
WORK="$ROOT/build/soak"
cmake --build "$ROOT/build" --target penumbra >/dev/null
mkdir -p "$WORK"
cp "$ROOT/content/scene_10k.gltf" "$WORK/good.gltf"
cp "$ROOT/content/scene_10k.bin" "$WORK/scene_10k.bin"
head -c 4000 "$ROOT/content/scene_10k.gltf" > "$WORK/broken.gltf"  # cut mid-JSON
cp "$WORK/good.gltf" "$WORK/scene.gltf"

swap_files() {  # alternate broken and good until killed
  while sleep "$SWAP"; do
    cp "$WORK/broken.gltf" "$WORK/scene.tmp" && mv "$WORK/scene.tmp" "$WORK/scene.gltf"
    sleep "$SWAP"
    cp "$WORK/good.gltf" "$WORK/scene.tmp" && mv "$WORK/scene.tmp" "$WORK/scene.gltf"
  done
}

check() {  # LOG: the demo's output
  summary=$(grep '^summary:' "$1" | tail -1)
  memory=$(grep '^memory:' "$1" | tail -1)
  echo "$summary"; echo "$memory"
  echo "reloads: $(grep -c 'reload failed' "$1") failed (broken file), $(grep -c 'reloaded' "$1") good;" \
    "swapchain resizes: $(grep -c 'swapchain resized' "$1")"
  echo "$summary" | grep -q "frames=$FRAMES " || { echo "FAILED: not every frame ran"; return 1; }
  echo "$summary" | grep -q "validation_errors=0" || { echo "FAILED: validation errors"; return 1; }
  growth=$(echo "$memory" | sed -n 's/.*growth_percent=\([-0-9.]*\).*/\1/p')
  [ -n "$growth" ] || { echo "FAILED: no memory line"; return 1; }
  awk "BEGIN { exit !($growth < 2.0) }" || { echo "FAILED: resident memory grew $growth %"; return 1; }
}

run() {  # NAME COMMAND...: the demo under the file swapper
  name=$1; shift
  swap_files & swapper=$!
  status=0
  "$@" --validate --scene "$WORK/scene.gltf" --width 480 --height 270 --frames "$FRAMES" \
    --random-input "$SEED" > "$WORK/$name.log" 2>&1 || status=$?
  kill "$swapper" 2>/dev/null || true
  cp "$WORK/good.gltf" "$WORK/scene.gltf"
  echo "== $name (exit $status; log $WORK/$name.log)"
  [ "$status" -eq 0 ] || { tail -20 "$WORK/$name.log"; return 1; }
  check "$WORK/$name.log"
}

run headless "$ROOT/build/bin/penumbra" --headless
if [ "${SOAK_WINDOWED:-1}" = 1 ] && command -v xvfb-run >/dev/null; then
  run windowed xvfb-run -a -s '-screen 0 1024x768x24' "$ROOT/build/bin/penumbra"
fi
echo "soak passed"
