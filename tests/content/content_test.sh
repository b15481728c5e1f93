#!/usr/bin/env bash
# Content tests (CTest label `content`), one mode per test:
#   content_test.sh MODE GENERATOR REPO_ROOT WORK_DIR
#   validate    generate the 10k scene (.gltf + .bin and .glb) of both ladders and run the Khronos validator
#   committed   validate content/scene_10k.gltf and check that it is what the generator writes now
#   determinism generate twice, compare bytes
#   counts      the triangle counts of 10k and 100k of both ladders are within +-1% (counted from the files,
#               as content/README.md states)
# Exits 77 (CTest SKIP_RETURN_CODE) when node is not installed.
set -euo pipefail
mode="$1" gen="$2" root="$3" work="$4"
validator="$root/tools/contentgen/validate_gltf.js"
rm -rf "$work" && mkdir -p "$work"

need_validator() {
  if ! command -v node >/dev/null 2>&1; then
    echo "SKIPPED: node is not installed (Debian 12: apt-get install nodejs npm), so the glTF validator cannot run"
    exit 77
  fi
  local prefix="${GLTF_VALIDATOR_PREFIX:-}"
  if [ ! -d "$prefix/node_modules/gltf-validator" ] && [ ! -d "$root/build/node/node_modules/gltf-validator" ]; then
    echo "FAILED: gltf-validator is not installed; run: bash tools/contentgen/install_validator.sh"
    exit 1
  fi
}

# within TARGET COUNT: +-1%
within() {
  local target="$1" count="$2"
  if [ "$count" -lt $((target * 99 / 100)) ] || [ "$count" -gt $((target * 101 / 100)) ]; then
    echo "FAILED: $count triangles is not within 1% of $target"
    exit 1
  fi
  echo "ok: $count triangles for a target of $target"
}

case "$mode" in
  validate)
    need_validator
    "$gen" --out "$work/scene_10k.gltf" --complexity 10k
    "$gen" --out "$work/scene_10k.glb" --complexity 10k
    "$gen" --out "$work/scene_10k_shape.gltf" --complexity 10k --ladder shape
    "$gen" --out "$work/scene_10k_shape.glb" --complexity 10k --ladder shape
    node "$validator" "$work/scene_10k.gltf" "$work/scene_10k.glb" "$work/scene_10k_shape.gltf" \
      "$work/scene_10k_shape.glb"
    ;;
  committed)
    need_validator
    node "$validator" "$root/content/scene_10k.gltf"
    "$gen" --out "$work/scene_10k.gltf" --complexity 10k
    for f in scene_10k.gltf scene_10k.bin; do
      if ! cmp "$root/content/$f" "$work/$f"; then
        echo "FAILED: content/$f is stale; regenerate it as content/README.md says"
        exit 1
      fi
    done
    echo "ok: content/scene_10k.gltf and .bin match the generator's output"
    ;;
  determinism)
    for run in a b; do
      mkdir -p "$work/$run"
      "$gen" --out "$work/$run/scene.gltf" --complexity 10k --seed 7 >/dev/null
      "$gen" --out "$work/$run/scene.glb" --complexity 100k --seed 7 >/dev/null
      "$gen" --out "$work/$run/shape.glb" --complexity 100k --seed 7 --ladder shape >/dev/null
    done
    for f in scene.gltf scene.bin scene.glb shape.glb; do cmp "$work/a/$f" "$work/b/$f"; done
    echo "ok: two generations are byte-identical"
    ;;
  counts)
    need_validator
    for ladder in synthetic shape; do
      for level in 10k:10000 100k:100000; do
        file="$work/scene_${level%%:*}_$ladder.glb"
        "$gen" --out "$file" --complexity "${level%%:*}" --ladder "$ladder"
        count="$(node "$validator" --triangles "$file" | sed -n 's/^triangles: //p')"
        within "${level##*:}" "$count"
      done
    done
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
