#!/usr/bin/env bash
# Content tests (CTest label `content`), one mode per test:
#   content_test.sh MODE GENERATOR REPO_ROOT WORK_DIR
#   validate    generate the 10k scene (.gltf + .bin and .glb) and run the Khronos validator on both
#   committed   validate content/scene_10k.gltf and check that it is what the generator writes now
#   determinism generate twice, compare bytes
#   counts      the triangle counts of 10k and 100k are within +-20% (counted from the files)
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

# within TARGET COUNT: +-20%
within() {
  local target="$1" count="$2"
  if [ "$count" -lt $((target * 8 / 10)) ] || [ "$count" -gt $((target * 12 / 10)) ]; then
    echo "FAILED: $count triangles is not within 20% of $target"
    exit 1
  fi
  echo "ok: $count triangles for a target of $target"
}

case "$mode" in
  validate)
    need_validator
    "$gen" --out "$work/scene_10k.gltf" --complexity 10k
    "$gen" --out "$work/scene_10k.glb" --complexity 10k
    node "$validator" "$work/scene_10k.gltf" "$work/scene_10k.glb"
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
    done
    for f in scene.gltf scene.bin scene.glb; do cmp "$work/a/$f" "$work/b/$f"; done
    echo "ok: two generations are byte-identical"
    ;;
  counts)
    need_validator
    for level in 10k:10000 100k:100000; do
      "$gen" --out "$work/scene_${level%%:*}.glb" --complexity "${level%%:*}"
      count="$(node "$validator" --triangles "$work/scene_${level%%:*}.glb" | sed -n 's/^triangles: //p')"
      within "${level##*:}" "$count"
    done
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
