#include "lights/area_light.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"
#include "lights/hash.h"

namespace penumbra::lights {

uint32_t StratumGrid::stratum_count() const {
  uint32_t count = 0;
  for (uint32_t columns : columns_per_row) count += columns;
  return count;
}

uint32_t StratumGrid::stratum_of(glm::dvec2 unit) const {
  const auto clamp_index = [](double scaled, uint32_t n) {
    return std::min(static_cast<uint32_t>(std::max(scaled, 0.0)), n - 1);
  };
  const uint32_t row = clamp_index(unit.y * rows, rows);
  uint32_t first = 0;
  for (uint32_t r = 0; r < row; ++r) first += columns_per_row[r];
  return first + clamp_index(unit.x * columns_per_row[row], columns_per_row[row]);
}

StratumGrid stratum_grid(float width, float height, uint32_t views) {
  PENUMBRA_ASSERT(views >= 1, "stratum_grid needs at least one view");
  PENUMBRA_ASSERT(width >= 0.0f && height >= 0.0f, "stratum_grid: negative light size");
  StratumGrid grid;
  if (width <= 0.0f && height <= 0.0f) {
    grid.rows = 1;
  } else if (width <= 0.0f) {
    grid.rows = views;  // a vertical line light: stack the strata along it
  } else {
    const double ideal = std::sqrt(static_cast<double>(views) * height / width);
    grid.rows = static_cast<uint32_t>(std::clamp(std::lround(ideal), 1l, static_cast<long>(views)));
  }
  // Bresenham split: row r gets floor((r+1)V/rows) - floor(rV/rows), so the
  // longer rows are spread through the light instead of bunched on one side.
  grid.columns_per_row.resize(grid.rows);
  for (uint32_t r = 0; r < grid.rows; ++r) {
    const uint64_t begin = uint64_t{r} * views / grid.rows;
    const uint64_t end = uint64_t{r + 1} * views / grid.rows;
    grid.columns_per_row[r] = static_cast<uint32_t>(end - begin);
  }
  return grid;
}

std::vector<glm::dvec2> stratified_unit_samples(const StratumGrid& grid, const LightSamplingSettings& settings,
                                                uint64_t frame_index) {
  // The per-frame toroidal shift is applied to the jitter inside each stratum,
  // so every stratum still holds exactly one sample after the shift.
  glm::dvec2 shift{0.0};
  if (settings.rotate_per_frame) {
    const uint64_t frame_key = hash_combine(settings.seed ^ 0x6672616d65ull, frame_index);
    shift = {unit_open(mix64(frame_key)), unit_open(mix64(frame_key + 1))};
  }
  std::vector<glm::dvec2> samples;
  samples.reserve(grid.stratum_count());
  uint32_t stratum = 0;
  for (uint32_t row = 0; row < grid.rows; ++row) {
    const uint32_t columns = grid.columns_per_row[row];
    for (uint32_t column = 0; column < columns; ++column, ++stratum) {
      const uint64_t key = hash_combine(settings.seed, stratum);
      glm::dvec2 jitter{unit_open(mix64(key)), unit_open(mix64(key ^ 0x5bd1e995ull))};
      jitter = glm::fract(jitter + shift);
      samples.emplace_back((column + jitter.x) / columns, (row + jitter.y) / grid.rows);
    }
  }
  return samples;
}

std::vector<glm::vec3> sample_light(const AreaLightShape& shape, const LightSamplingSettings& settings,
                                    uint64_t frame_index) {
  PENUMBRA_ASSERT(settings.views >= 1, "sample_light needs at least one view");
  if (shape.width <= 0.0f && shape.height <= 0.0f) return {shape.center};
  const StratumGrid grid = stratum_grid(shape.width, shape.height, settings.views);
  const glm::vec3 u = shape.axis_u();
  const glm::vec3 v = shape.axis_v();
  std::vector<glm::vec3> positions;
  positions.reserve(grid.stratum_count());
  for (const glm::dvec2& unit : stratified_unit_samples(grid, settings, frame_index)) {
    const auto x = static_cast<float>((unit.x - 0.5) * shape.width);
    const auto y = static_cast<float>((unit.y - 0.5) * shape.height);
    positions.push_back(shape.center + x * u + y * v);
  }
  return positions;
}

}  // namespace penumbra::lights
