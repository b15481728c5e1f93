// build/bin/penumbra: the demo. Windowed when a display exists, otherwise
// headless (renders --frames frames, optionally writes a PNG, prints per-pass
// timings and a machine-readable summary line).
#include <malloc.h>

#include <cstdlib>

#include "core/log.h"
#include "game/demo.h"
#include "game/options.h"

namespace {

// glibc returns freed heap memory to the OS eagerly; lavapipe allocates and
// frees large blocks every draw, and the resulting page faults slowed raster-
// heavy work 3-4x in DESIGN.md's measurements. Keep freed memory in the
// process. (On the small first frame it makes no measurable difference:
// 7.2 ms median either way, docs/BENCHMARKS.md.) 32 MiB is glibc's largest
// mmap threshold on 64-bit.
void keep_freed_memory_in_process() {
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory_in_process();
  penumbra::game::DemoOptions options;
  if (auto exit_code = penumbra::game::parse_options(argc, argv, options)) return *exit_code;
  const bool has_display = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
  if (!options.headless && has_display) {
    const int result = penumbra::game::run_windowed(options);
    if (result >= 0) return result;
    PENUMBRA_WARN("no window could be opened; running headless");
  }
  return penumbra::game::run_headless(options);
}
