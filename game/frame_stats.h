#pragma once
// Frame times and per-pass timings collected over a run, and the summary the
// demo prints at the end.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fg/timing.h"

namespace penumbra::game {

// Samples of one quantity over a run in bounded memory: every sample until
// kMaxSamples are kept, then every second of those and of those to come, and
// so on. An hour-long session keeps as many as a two-minute one (it kept all,
// 16 bytes a pass a frame: 100 MB an hour at 60 fps), and the percentiles
// still describe the whole run.
class SampleSeries {
 public:
  static constexpr size_t kMaxSamples = 8192;
  void add(double value);
  uint64_t count() const { return count_; }
  const std::vector<double>& kept() const { return kept_; }

 private:
  std::vector<double> kept_;
  uint64_t count_ = 0, stride_ = 1;
};

class FrameStats {
 public:
  void add_frame(double frame_ms, const fg::FrameTimings& timings);
  uint64_t frames() const { return frame_ms_.count(); }
  // "summary: frames=N median_frame_ms=X p95_frame_ms=Y fps=Z validation_errors=E"
  std::string summary_line(uint32_t validation_errors) const;
  // A table: pass, median CPU ms, median GPU ms, the clock(s) the GPU figures came from.
  std::string pass_table() const;

 private:
  struct PassSeries {
    uint32_t order = 0;
    SampleSeries cpu_ms, gpu_ms;
    std::map<std::string, uint32_t> clocks;  // clock name -> frames
  };
  SampleSeries frame_ms_;
  std::map<std::string, PassSeries> passes_;
  std::map<std::string, uint32_t> culled_;   // pass -> frames it was culled
  std::map<std::string, uint32_t> skipped_;  // pass -> frames it was skipped (cached output)
};

double percentile(std::vector<double> values, double p);

}  // namespace penumbra::game
