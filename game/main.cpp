// build/bin/penumbra: the demo. Windowed when a display exists, otherwise
// headless (renders --frames frames, optionally writes a PNG, prints per-pass
// timings and a machine-readable summary line).
#include <cstdlib>

#include "core/log.h"
#include "game/demo.h"
#include "game/options.h"

int main(int argc, char** argv) {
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
