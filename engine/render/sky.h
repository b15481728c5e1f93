#pragma once
// The colour the shade pass clears to where no geometry is: the sky. The
// bench and the tests tell receivers from sky by it in the RGBA8 image.
#include <array>
#include <cstdint>

namespace penumbra::render {

inline constexpr std::array<float, 4> kSkyColor = {0.55f, 0.68f, 0.85f, 1.0f};

// The sky's channel as an RGBA8 UNORM target stores it (round to nearest: 140, 173, 217).
constexpr uint8_t sky_rgba8(size_t channel) { return static_cast<uint8_t>(kSkyColor.at(channel) * 255.0f + 0.5f); }

static_assert(sky_rgba8(0) == 140 && sky_rgba8(1) == 173 && sky_rgba8(2) == 217);

// Whether an RGBA8 pixel is the sky (its colour channels within `tolerance` of it).
inline bool is_sky_rgba8(const uint8_t* rgba, int tolerance = 0) {
  for (size_t c = 0; c < 3; ++c) {
    const int d = static_cast<int>(rgba[c]) - static_cast<int>(sky_rgba8(c));
    if (d > tolerance || d < -tolerance) return false;
  }
  return true;
}

}  // namespace penumbra::render
