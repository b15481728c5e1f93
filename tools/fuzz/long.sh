#!/bin/sh
# A long run of the glTF import fuzzer (tests/fuzz: clang, ASan + UBSan,
# libFuzzer), its corpus kept and growing under build/fuzz-corpus between
# runs. CI runs the 60 s form (tests/fuzz/run_fuzz.sh from tools/dev.sh test).
#   tools/fuzz/long.sh [SECONDS]      (default 3600; from anywhere)
# Exit status non-zero on any crash, leak or timeout; the input that caused it
# is left in build-fuzz/ (crash-*, leak-*, timeout-*). The last lines give the
# executions run ("stat::number_of_executed_units") and the corpus size.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$ROOT/build/fuzz-corpus"
FUZZ_SECONDS=${1:-3600} FUZZ_CORPUS="$ROOT/build/fuzz-corpus" sh "$ROOT/tests/fuzz/run_fuzz.sh"
echo "corpus: $(ls "$ROOT/build/fuzz-corpus" | wc -l) files in build/fuzz-corpus"
