#pragma once
// Image comparison for the render tests: RGBA8 images against a reference PNG
// with a stated tolerance (RMSE over all channels, 0..255 scale).
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace penumbra::testing {

struct RgbaImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;
};

Result<RgbaImage> load_png(const std::string& path);
// Root-mean-square difference of the RGB channels; infinity when the sizes differ.
double rgb_rmse(const RgbaImage& a, const RgbaImage& b);

}  // namespace penumbra::testing
