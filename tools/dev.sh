#!/usr/bin/env bash
# The two entry points of the README:
#   bash tools/dev.sh demo [ARGS...]   install what is missing, build, play the demo
#   bash tools/dev.sh test             install what is missing, build, run the whole suite
#                                      (normal build, then the ASan+UBSan build)
# Both work as root on a fresh Debian 12 machine (apt-get installs what is
# missing; `apt-get update` runs once, only when something is missing) and are
# incremental: a second run only rebuilds what changed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

# Debian 12 packages the build, the demo and the tests need.
packages=(
  cmake ninja-build g++ pkg-config make
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev libtinygltf-dev libembree-dev libosd-dev libimgui-dev
  nlohmann-json3-dev libcli11-dev libstb-dev libmeshoptimizer-dev libtbb-dev
  libspirv-cross-c-shared-dev   # SPIRV-Cross: descriptor layouts reflected from the shaders (gpu/shader_reflection.h)
  python3                       # tools/bench/scripts (the VIR ratio check in CI)
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth
  clang-14 libclang-rt-14-dev   # the libFuzzer target of the glTF importer
)
# The Khronos glTF validator runs on node; Debian 12's nodejs + npm do, and so
# does a node installed some other way (whose npm is not the Debian package).
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

install_missing_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# configure BUILD_DIR [cmake args...]: configure once; later runs reuse the cache.
configure() {
  local dir="$1"; shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$root" -B "$dir" -G Ninja "$@"
  fi
}

jobs="$(nproc 2>/dev/null || echo 2)"

run_demo() {
  configure build -DCMAKE_BUILD_TYPE=RelWithDebInfo
  cmake --build build --target penumbra -j "$jobs"
  # Without a display the demo runs headless; unless told otherwise, keep its
  # last frame as a picture next to the summary.
  if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [[ " $* " != *" --capture"* ]]; then
    set -- "$@" --capture build/demo.png
  fi
  exec build/bin/penumbra "$@"
}

run_tests() {
  configure build -DCMAKE_BUILD_TYPE=RelWithDebInfo
  cmake --build build -j "$jobs"
  bash tools/contentgen/install_validator.sh  # into build/node; quick when already there
  echo "== test suite (RelWithDebInfo) =="
  ctest --test-dir build --output-on-failure -j "$jobs"

  # The sanitizer build covers the unit and GPU tests (not the benchmarks).
  configure build-sanitize -DCMAKE_BUILD_TYPE=Debug -DPENUMBRA_SANITIZE=ON -DPENUMBRA_BENCHMARKS=OFF
  cmake --build build-sanitize -j "$jobs"
  echo "== test suite (ASan + UBSan) =="
  # Synchronization validation runs in the normal build only: the layer's own
  # sync-validation state leaks at exit, which LeakSanitizer would report.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j "$jobs" -L "unit|gpu" -E "sync_validation"

  # The glTF importer under libFuzzer (clang, ASan + UBSan): replay the seed
  # corpus (every shared glTF file), then fuzz for FUZZ_SECONDS (default 60).
  echo "== glTF import fuzzing =="
  FUZZ_SECONDS="${FUZZ_SECONDS:-60}" bash tests/fuzz/run_fuzz.sh
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
install_missing_packages
case "$cmd" in
  demo) run_demo "$@" ;;
  test) run_tests ;;
  *) echo "usage: bash tools/dev.sh demo [demo arguments...] | bash tools/dev.sh test" >&2; exit 64 ;;
esac
