#pragma once
// The currency of the shadow comparisons: one visibility value per pixel
// (1 = fully lit by the light, 0 = fully shadowed) and which pixels see a
// receiver surface at all. Rows run top to bottom in memory (row 0 is the top
// of the screen, like a Vulkan framebuffer); PFM files flip on write/read.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace penumbra::metrics {

struct VisibilityImage {
  uint32_t width = 0;
  uint32_t height = 0;
  // width * height values; 0 where receiver_mask is 0 (by convention, so
  // images that went through a file compare bit for bit).
  std::vector<float> visibility;
  // width * height, 1 = the pixel shows a receiver, 0 = background.
  std::vector<uint8_t> receiver_mask;

  size_t pixel_count() const { return size_t{width} * height; }
  size_t index(uint32_t x, uint32_t y) const { return size_t{y} * width + x; }
};

}  // namespace penumbra::metrics
