#include "metrics/error_stats.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/assert.h"

namespace penumbra::metrics {
namespace {

RegionStats summarize(std::vector<double>& errors, double bad_threshold) {
  RegionStats stats;
  stats.pixel_count = errors.size();
  if (errors.empty()) return stats;
  double sum_sq = 0.0, sum_abs = 0.0;
  size_t bad = 0, leaks = 0, over = 0;
  for (double e : errors) {
    sum_sq += e * e;
    sum_abs += std::abs(e);
    if (e > bad_threshold) ++leaks;
    if (e < -bad_threshold) ++over;
  }
  bad = leaks + over;
  const double n = static_cast<double>(errors.size());
  stats.rmse = std::sqrt(sum_sq / n);
  stats.mae = sum_abs / n;
  for (double& e : errors) e = std::abs(e);
  const size_t rank = static_cast<size_t>(std::ceil(0.99 * n));  // 1-based nearest rank
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(rank - 1), errors.end());
  stats.p99_abs = errors[rank - 1];
  stats.max_abs = *std::max_element(errors.begin(), errors.end());
  stats.bad_rate = static_cast<double>(bad) / n;
  stats.light_leak_rate = static_cast<double>(leaks) / n;
  stats.over_shadow_rate = static_cast<double>(over) / n;
  return stats;
}

}  // namespace

ErrorStats compare_visibility(uint32_t width, uint32_t height, std::span<const float> test,
                              std::span<const float> reference, std::span<const uint8_t> mask,
                              const ErrorOptions& options) {
  const size_t count = size_t{width} * height;
  PENUMBRA_ASSERT(test.size() == count && reference.size() == count && mask.size() == count,
                  "compare_visibility: " + std::to_string(width) + "x" + std::to_string(height) + " image but " +
                      std::to_string(test.size()) + " test, " + std::to_string(reference.size()) +
                      " reference and " + std::to_string(mask.size()) + " mask values");
  std::vector<double> all, penumbra;
  all.reserve(count);
  const double lo = options.penumbra_epsilon, hi = 1.0 - options.penumbra_epsilon;
  for (size_t i = 0; i < count; ++i) {
    if (!mask[i]) continue;
    const double e = double{test[i]} - double{reference[i]};
    all.push_back(e);
    if (reference[i] > lo && reference[i] < hi) penumbra.push_back(e);
  }
  return ErrorStats{summarize(all, options.bad_threshold), summarize(penumbra, options.bad_threshold)};
}

ErrorStats compare_visibility(const VisibilityImage& test, const VisibilityImage& reference,
                              const ErrorOptions& options) {
  PENUMBRA_ASSERT(test.width == reference.width && test.height == reference.height,
                  "compare_visibility: test is " + std::to_string(test.width) + "x" + std::to_string(test.height) +
                      ", reference " + std::to_string(reference.width) + "x" + std::to_string(reference.height));
  return compare_visibility(reference.width, reference.height, test.visibility, reference.visibility,
                            reference.receiver_mask, options);
}

}  // namespace penumbra::metrics
