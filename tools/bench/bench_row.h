#pragma once
// One measured configuration of the soft-shadow benchmark: a scene, a
// technique at some view count and shadow-map resolution, its frame times and
// its error against the ground truth. The schema is in README.md.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace penumbra::bench {

// NaN marks a value that was not measured (e.g. errors without a ground truth).
inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

using NamedValues = std::vector<std::pair<std::string, double>>;

struct BenchRow {
  std::string scene;
  uint64_t triangles = 0;
  std::string technique;
  uint32_t views = 0;
  uint32_t res = 0;
  uint32_t frames = 0;
  double total_ms_median = kNotMeasured;
  double total_ms_min = kNotMeasured;
  double total_ms_max = kNotMeasured;
  double rmse = kNotMeasured;
  double mae = kNotMeasured;
  double p99 = kNotMeasured;
  double max_err = kNotMeasured;
  double bad_px_rate = kNotMeasured;
  // Median GPU time per frame-graph pass, in the order the passes ran.
  NamedValues pass_ms_median;
  // Further named columns (noise_floor, leak_rate, pcss_samples, ...).
  NamedValues extra;
};

}  // namespace penumbra::bench
