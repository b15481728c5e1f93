#pragma once
// Chrome Trace Event JSON of frame-graph timings, loadable in Perfetto and
// chrome://tracing: pid 1, a "CPU" track (tid 1) with each pass's execute
// callback at the time it ran, and a "GPU" track (tid 2) with the passes laid
// end to end by gpu_ms from the frame's start, each saying which clock the
// figure came from. Culled passes appear as instant events on the CPU track.
#include <string>
#include <vector>

#include "core/result.h"
#include "fg/timing.h"

namespace penumbra::fg {

class TraceWriter {
 public:
  void add_frame(const FrameTimings& frame) { frames_.push_back(frame); }
  size_t frame_count() const { return frames_.size(); }
  // {"traceEvents":[...]}; timestamps in µs from the first frame's start.
  std::string json() const;
  Status write_file(const std::string& path) const;

 private:
  std::vector<FrameTimings> frames_;
};

// A JSON string literal with quotes and escapes ("a\"b" -> "\"a\\\"b\"").
std::string json_string(std::string_view text);

}  // namespace penumbra::fg
