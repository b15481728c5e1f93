// VIR's maps against MVR's of the same frame (tests/render): which texels
// MVR's rasterizer covers that VIR's points leave empty, and how far apart
// the depths are where both cover a texel.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace penumbra::render::vir_testing {

struct Coverage {
  uint64_t covered = 0;  // texels MVR's maps cover
  uint64_t holes = 0;    // of those, texels VIR leaves empty
  uint64_t both = 0;
  uint64_t far_off = 0;  // covered by both, depths further apart than the tolerance
  double max_difference = 0.0;
};

inline Coverage compare_coverage(const std::vector<float>& mvr, const std::vector<float>& vir, float tolerance) {
  Coverage c;
  for (size_t i = 0; i < mvr.size(); ++i) {
    if (!(mvr[i] < 1.0f)) continue;
    ++c.covered;
    if (!std::isfinite(vir[i])) {
      ++c.holes;
      continue;
    }
    ++c.both;
    const double d = std::abs(double{vir[i]} - mvr[i]);
    c.max_difference = std::max(c.max_difference, d);
    c.far_off += d > tolerance;
  }
  return c;
}

}  // namespace penumbra::render::vir_testing
