#pragma once
// Frame times and per-pass timings collected over a run, and the summary the
// demo prints at the end.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fg/timing.h"

namespace penumbra::game {

class FrameStats {
 public:
  void add_frame(double frame_ms, const fg::FrameTimings& timings);
  size_t frames() const { return frame_ms_.size(); }
  // "summary: frames=N median_frame_ms=X p95_frame_ms=Y fps=Z validation_errors=E"
  std::string summary_line(uint32_t validation_errors) const;
  // A table: pass, median CPU ms, median GPU ms, the clock(s) the GPU figures came from.
  std::string pass_table() const;

 private:
  struct PassSeries {
    uint32_t order = 0;
    std::vector<double> cpu_ms, gpu_ms;
    std::map<std::string, uint32_t> clocks;  // clock name -> frames
  };
  std::vector<double> frame_ms_;
  std::map<std::string, PassSeries> passes_;
  std::map<std::string, uint32_t> culled_;   // pass -> frames it was culled
  std::map<std::string, uint32_t> skipped_;  // pass -> frames it was skipped (cached output)
};

double percentile(std::vector<double> values, double p);

}  // namespace penumbra::game
