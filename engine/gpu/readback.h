#pragma once
// Reading images back to the host (tests, captures, image comparisons) and
// writing PNGs with stb_image_write (Debian's libstb ships the implementation).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "gpu/device.h"

namespace penumbra {

struct Image;

// Where the image is and who last wrote it, so the copy can wait for that
// and put the image back the way it found it.
struct ImageState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL;
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkAccessFlags2 access = VK_ACCESS_2_MEMORY_WRITE_BIT;
};

// Tightly packed texels of mip 0 of `layer`, row by row (width * texel size
// bytes per row). Formats with 4-, 8- or 16-byte texels (RGBA8/BGRA8, R32*,
// D32, RGBA16F, RGBA32F, ...); others assert. Waits for all submitted work,
// then blocks until the copy is done.
std::vector<uint8_t> read_image(const Device& device, const Image& image, uint32_t layer, ImageState state);

// RGBA8 pixels of an R8G8B8A8 or B8G8R8A8 (UNORM or SRGB) image; BGRA is
// swizzled to RGBA. Values are the stored bytes (no sRGB conversion).
std::vector<uint8_t> read_image_rgba8(const Device& device, const Image& image, uint32_t layer, ImageState state);

// Error naming the path when the file cannot be written.
Status write_png(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);

}  // namespace penumbra
