#include "gpu/readback.h"

#include <stb_image_write.h>

#include <cstring>
#include <utility>

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/commands.h"
#include "gpu/image.h"

namespace penumbra {
namespace {

uint32_t texel_size(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SINT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_UINT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R64_UINT: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT: return 16;
    default: return 0;
  }
}

bool is_bgra8(VkFormat format) { return format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB; }
bool is_rgba8(VkFormat format) { return format == VK_FORMAT_R8G8B8A8_UNORM || format == VK_FORMAT_R8G8B8A8_SRGB; }

}  // namespace

std::vector<uint8_t> read_image(const Device& device, const Image& image, uint32_t layer, ImageState state) {
  const uint32_t texel = texel_size(image.format);
  PENUMBRA_ASSERT(texel != 0, "read_image: format " + std::to_string(image.format) + " is not supported for readback");
  PENUMBRA_ASSERT(layer < image.layers, "read_image: layer " + std::to_string(layer) + " of an image with " +
                                            std::to_string(image.layers) + " layers");
  // Depth: copy the depth aspect only (D32 has 4 bytes a texel in the buffer).
  const VkImageAspectFlags aspect =
      (image.aspect & VK_IMAGE_ASPECT_DEPTH_BIT) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  const VkDeviceSize size = VkDeviceSize{image.extent.width} * image.extent.height * texel;
  Buffer staging = create_buffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

  VkCommandBuffer cmd = begin_one_time_commands(device);
  VkImageMemoryBarrier2 to_copy =
      image_barrier(image, state.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, state.stages, state.access,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  pipeline_barrier(cmd, {&to_copy, 1});

  VkBufferImageCopy region{};
  region.imageSubresource = {aspect, 0, layer, 1};
  region.imageExtent = {image.extent.width, image.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);

  // Back to the caller's layout; later work on the queue waits for the copy.
  VkImageMemoryBarrier2 back = image_barrier(image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, state.layout,
                                             VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                                             VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE);
  if (state.layout == VK_IMAGE_LAYOUT_UNDEFINED) back.newLayout = VK_IMAGE_LAYOUT_GENERAL;  // UNDEFINED is not a target
  VkMemoryBarrier2 to_host = memory_barrier(VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  pipeline_barrier(cmd, {&back, 1}, {}, {&to_host, 1});
  submit_and_wait(device, cmd);

  std::vector<uint8_t> bytes(size);
  std::memcpy(bytes.data(), staging.mapped, size);
  destroy_buffer(device, staging);
  return bytes;
}

std::vector<uint8_t> read_image_rgba8(const Device& device, const Image& image, uint32_t layer, ImageState state) {
  PENUMBRA_ASSERT(is_rgba8(image.format) || is_bgra8(image.format),
                  "read_image_rgba8: format " + std::to_string(image.format) + " is not RGBA8 or BGRA8");
  std::vector<uint8_t> pixels = read_image(device, image, layer, state);
  if (is_bgra8(image.format))
    for (size_t i = 0; i + 3 < pixels.size(); i += 4) std::swap(pixels[i], pixels[i + 2]);
  return pixels;
}

Status write_png(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  PENUMBRA_ASSERT(rgba.size() == size_t{width} * height * 4,
                  "write_png: " + std::to_string(rgba.size()) + " bytes for a " + std::to_string(width) + "x" +
                      std::to_string(height) + " RGBA8 image");
  const int stride = static_cast<int>(width * 4);
  if (!stbi_write_png(path.c_str(), static_cast<int>(width), static_cast<int>(height), 4, rgba.data(), stride))
    return Error{"cannot write PNG " + path};
  return Ok{};
}

}  // namespace penumbra
