#pragma once
// PNGs for looking at visibility and its error, not for measuring (use PFM
// for that). RGB8, rows top to bottom.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.h"
#include "metrics/visibility_image.h"

namespace penumbra::metrics {

using Rgb8 = std::array<uint8_t, 3>;

// Non-receiver pixels in both maps: dark gray, distinct from the error map's
// white and, in the visibility map, from the black of full shadow by hue.
inline constexpr Rgb8 kErrorMapBackground{48, 48, 48};
inline constexpr Rgb8 kVisibilityBackground{64, 0, 64};

// Signed error e = test - reference as a colour: white at 0, fading linearly
// to pure red (255,0,0) at e >= +saturation (light leak) and to pure blue
// (0,0,255) at e <= -saturation (over-shadowing). saturation > 0 (asserted).
Rgb8 error_colour(float error, float saturation);

// width * height * 3 bytes. The mask comes from `reference`.
std::vector<uint8_t> error_map_rgb(const VisibilityImage& test, const VisibilityImage& reference, float saturation);

// Gray = visibility (clamped to [0,1], linear, no sRGB curve).
std::vector<uint8_t> visibility_rgb(const VisibilityImage& image);

// Error naming the path when the file cannot be written. rgb holds
// width * height * 3 bytes (asserted).
Status write_rgb_png(const std::string& path, uint32_t width, uint32_t height, std::span<const uint8_t> rgb);
Status write_error_map_png(const std::string& path, const VisibilityImage& test, const VisibilityImage& reference,
                           float saturation);
Status write_visibility_png(const std::string& path, const VisibilityImage& image);

}  // namespace penumbra::metrics
