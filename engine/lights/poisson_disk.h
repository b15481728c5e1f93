#pragma once
// Poisson-disk sample sets for PCSS (the single-map soft-shadow baseline): the
// blocker search and the filter each take a fixed set of offsets in the unit
// disk, scaled per pixel by the search / penumbra radius.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace penumbra::lights {

struct PcssSettings {
  uint32_t blocker_samples = 16;
  uint32_t filter_samples = 16;
};

// `count` points inside the unit disk, deterministic for a seed. Dart throwing
// with a decreasing radius: start near the densest random packing
// (1.6 / sqrt(count)) and shrink by 5% whenever 2000 darts in a row miss, so
// the set always completes and stays well spread (min distance above
// 0.5 / sqrt(count) in practice; see min_pairwise_distance).
std::vector<glm::vec2> poisson_disk(uint32_t count, uint64_t seed);

// The smallest distance between two points of the set (+infinity below two).
float min_pairwise_distance(std::span<const glm::vec2> points);

}  // namespace penumbra::lights
