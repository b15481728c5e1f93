#pragma once
// Per-pass timings of one executed frame. The graph measures CPU time around
// each execute callback; the backend fills in GPU time afterwards and says
// where it came from, because some drivers' timestamps cannot be trusted (on
// lavapipe, compute timestamps read ~0 once anything has been drawn).
#include <cstdint>
#include <string>
#include <vector>

#include "fg/compiled.h"

namespace penumbra::fg {

enum class GpuClock : uint8_t {
  None,          // no GPU figure (gpu_ms is 0)
  GpuTimestamp,  // from timestamp queries around the pass
  CpuFallback,   // host clock around a submit-and-wait of the pass alone
};
const char* to_string(GpuClock clock);  // "none", "gpu-timestamp", "cpu-fallback"

struct PassTiming {
  std::string name;
  double cpu_ms = 0.0;  // host time of the execute callback (command recording)
  double gpu_ms = 0.0;
  GpuClock gpu_clock = GpuClock::None;
  double cpu_start_ms = 0.0;  // when the callback started, from the start of execute()
};

struct FrameTimings {
  uint64_t frame_index = 0;
  double cpu_begin_ms = 0.0;  // steady_clock at the start of execute(), in ms
  std::vector<PassTiming> passes;  // execution order
  std::vector<CulledPass> culled;
  std::vector<CulledPass> skipped;  // FrameGraph::skip_pass
};

}  // namespace penumbra::fg
