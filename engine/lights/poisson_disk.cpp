#include "lights/poisson_disk.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lights/hash.h"

namespace penumbra::lights {

std::vector<glm::vec2> poisson_disk(uint32_t count, uint64_t seed) {
  std::vector<glm::vec2> points;
  points.reserve(count);
  SplitMix64 rng(hash_combine(seed, 0x706f6973736f6eull));
  double radius = count > 1 ? 1.6 / std::sqrt(static_cast<double>(count)) : 0.0;
  constexpr int kMissesBeforeShrink = 2000;
  int misses = 0;
  while (points.size() < count) {
    // A uniform point in the disk, by rejection from the enclosing square.
    const glm::dvec2 candidate{2.0 * rng.next_unit() - 1.0, 2.0 * rng.next_unit() - 1.0};
    if (glm::dot(candidate, candidate) > 1.0) continue;
    bool far_enough = true;
    for (const glm::vec2& p : points) {
      if (glm::distance(glm::dvec2(p), candidate) < radius) {
        far_enough = false;
        break;
      }
    }
    if (far_enough) {
      points.emplace_back(candidate);
      misses = 0;
    } else if (++misses == kMissesBeforeShrink) {
      radius *= 0.95;
      misses = 0;
    }
  }
  return points;
}

float min_pairwise_distance(std::span<const glm::vec2> points) {
  float best = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = i + 1; j < points.size(); ++j) best = std::min(best, glm::distance(points[i], points[j]));
  }
  return best;
}

}  // namespace penumbra::lights
