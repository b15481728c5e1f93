#pragma once
// Image checks for the hard shadow: find, from the frame packet alone, one
// ground pixel that must be in shadow (straight below an occluder along the
// light direction) and one that must be lit (its ray to the light misses every
// occluder, with a margin), then compare their brightness in the image.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "render/components.h"

namespace penumbra::render {

struct ShadowProbe {
  glm::vec2 shadowed_pixel{0.0f};
  glm::vec2 lit_pixel{0.0f};
};

// Empty when the scene has no occluder above the ground or no lit ground in
// view. With `caster`, the shadowed point must lie below that draw (for
// example a skinned character, to check its shadow follows its animation).
std::optional<ShadowProbe> find_shadow_probe(const FramePacket& packet, uint32_t width, uint32_t height,
                                             std::optional<size_t> caster = std::nullopt);

struct ShadowContrast {
  float shadowed_luminance = 0.0f;  // mean over a (2r+1)^2 window, 0..1
  float lit_luminance = 0.0f;
  float ratio() const { return lit_luminance > 0.0f ? shadowed_luminance / lit_luminance : 1.0f; }
};

ShadowContrast measure_shadow_contrast(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height,
                                       const ShadowProbe& probe, int radius = 2);

}  // namespace penumbra::render
