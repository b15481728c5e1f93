#!/bin/sh
# Builds the glTF import fuzzer with clang 14 (ASan + UBSan + libFuzzer),
# replays a seed corpus made of every shared glTF/GLB file, then fuzzs for
# FUZZ_SECONDS (default 60), growing the corpus in FUZZ_CORPUS (default
# build-fuzz/corpus). Exit status non-zero on any crash.
#   tests/fuzz/run_fuzz.sh            (from the repository root or anywhere)
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${FUZZ_BUILD:-$ROOT/build-fuzz}
SECONDS_TO_FUZZ=${FUZZ_SECONDS:-60}
SHARED=${PENUMBRA_SHARED:-$ROOT/../shared}

cmake -S "$ROOT/tests/fuzz" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$BUILD"

SEEDS="$BUILD/seeds"
CORPUS=${FUZZ_CORPUS:-$BUILD/corpus}  # tools/fuzz/long.sh keeps its own under build/
mkdir -p "$SEEDS" "$CORPUS"
find "$SHARED/gltf-conformance" "$SHARED/gltf-samples" -type f \( -name '*.gltf' -o -name '*.glb' \) |
  while read -r f; do cp "$f" "$SEEDS/$(echo "$f" | sed "s|$SHARED/||; s|/|_|g")"; done

echo "== replaying $(ls "$SEEDS" | wc -l) seed files"
"$BUILD/gltf_import_fuzz" -runs=0 -artifact_prefix="$BUILD/" "$SEEDS"
echo "== fuzzing for ${SECONDS_TO_FUZZ}s"
# -rss_limit_mb and -malloc_limit_mb make an unbounded allocation a failure.
"$BUILD/gltf_import_fuzz" -max_total_time="$SECONDS_TO_FUZZ" -max_len=65536 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -dict="$ROOT/tests/fuzz/gltf.dict" -artifact_prefix="$BUILD/" -print_final_stats=1 "$CORPUS" "$SEEDS"
