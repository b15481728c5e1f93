#include "image_compare.h"

#include <cmath>
#include <limits>

#include <stb_image.h>

namespace penumbra::testing {

Result<RgbaImage> load_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return Error{path + ": cannot load PNG (" + std::string(stbi_failure_reason()) + ")"};
  RgbaImage image{static_cast<uint32_t>(w), static_cast<uint32_t>(h),
                  std::vector<uint8_t>(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 4)};
  stbi_image_free(data);
  return image;
}

double rgb_rmse(const RgbaImage& a, const RgbaImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
    return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    for (size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.pixels[i + c]) - static_cast<double>(b.pixels[i + c]);
      sum += d * d;
      ++count;
    }
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

}  // namespace penumbra::testing
