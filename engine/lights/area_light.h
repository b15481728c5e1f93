#pragma once
// A rectangular area light and the stratified sample positions its many shadow
// views are rendered from. Conventions (README.md): the rectangle lies in the
// light's local XY plane, centred on its origin, and emits along local -Z, as
// glTF lights point down -Z.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace penumbra::lights {

struct AreaLightShape {
  glm::vec3 center{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
  float width = 0.0f;   // along axis_u()
  float height = 0.0f;  // along axis_v()

  glm::vec3 axis_u() const { return orientation * glm::vec3(1.0f, 0.0f, 0.0f); }
  glm::vec3 axis_v() const { return orientation * glm::vec3(0.0f, 1.0f, 0.0f); }
  // The direction the light shines (local -Z), the way every shadow view looks.
  glm::vec3 normal() const { return orientation * glm::vec3(0.0f, 0.0f, -1.0f); }
};

struct LightSamplingSettings {
  uint32_t views = 32;
  uint64_t seed = 0;
  // Shift the jitter of every stratum by a per-frame offset (Cranley-Patterson
  // rotation), so accumulating frames sees new positions while each frame
  // stays stratified.
  bool rotate_per_frame = false;
};

// How the unit square [0,1]^2 of the light is cut into exactly `views` strata:
// `rows` rows of equal height, row r split into columns_per_row[r] equal cells.
struct StratumGrid {
  uint32_t rows = 1;
  std::vector<uint32_t> columns_per_row;
  uint32_t stratum_count() const;
  // The stratum holding a point of [0,1)^2, numbered row by row.
  uint32_t stratum_of(glm::dvec2 unit) const;
};

// rows = round(sqrt(views * height / width)), clamped to [1, views], then
// views spread over the rows as evenly as possible (row counts differ by at
// most one), so strata are close to square on the light.
StratumGrid stratum_grid(float width, float height, uint32_t views);

// One jittered point per stratum of `grid` in [0,1)^2, in stratum order.
std::vector<glm::dvec2> stratified_unit_samples(const StratumGrid& grid, const LightSamplingSettings& settings,
                                                uint64_t frame_index);

// World-space sample positions on the light: settings.views of them, or exactly
// one at the centre for a zero-size light (a hard shadow needs one view), so
// callers must use the returned count, not settings.views.
std::vector<glm::vec3> sample_light(const AreaLightShape& shape, const LightSamplingSettings& settings,
                                    uint64_t frame_index);

}  // namespace penumbra::lights
