#pragma once
// 2D images and 2D arrays with one view over all layers; one VkDeviceMemory
// each (see buffer.h for why that is fine here).
#include <vulkan/vulkan.h>

#include <cstdint>

#include "core/result.h"
#include "gpu/device.h"
#include "gpu/memory.h"

namespace penumbra {

struct ImageCreateInfo {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  uint32_t layers = 1;
  uint32_t mip_levels = 1;
  VkImageUsageFlags usage = 0;
  // VK_IMAGE_VIEW_TYPE_MAX_ENUM: 2D for one layer, 2D_ARRAY for several.
  // Ask for 2D_ARRAY explicitly for a one-layer array that shaders index.
  VkImageViewType view_type = VK_IMAGE_VIEW_TYPE_MAX_ENUM;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;  // all layers and mips; null for transfer-only usage
  Allocation memory;  // counted in Device::memory_use
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  uint32_t layers = 1;
  uint32_t mip_levels = 1;
  VkImageAspectFlags aspect = 0;  // color, depth, or depth|stencil
  VkImageViewType view_type = VK_IMAGE_VIEW_TYPE_2D;
  VkImageUsageFlags usage = 0;
};

// COLOR, DEPTH, or DEPTH|STENCIL as the format has them.
VkImageAspectFlags aspect_of(VkFormat format);

// Error when the image breaks maxImageDimension2D or maxImageArrayLayers, or
// the device cannot make this format with this usage. For sizes that come
// from user input; create_image asserts the same.
Status check_image_limits(const Device& device, const ImageCreateInfo& info);

Image create_image(const Device& device, const ImageCreateInfo& info);
// The image without memory (Image::memory stays empty), for memory it shares
// with others (fg's memory groups); bind_image_memory binds it and makes its
// view. destroy_image then frees no memory: the sharer owns it.
Image create_unbound_image(const Device& device, const ImageCreateInfo& info);
void bind_image_memory(const Device& device, Image& image, VkDeviceMemory memory, VkDeviceSize offset);
void destroy_image(const Device& device, Image& image);

// A sampler of level 0 with `filter`, clamped to the edge; `compare` makes it
// a depth comparison (lit when the reference <= the stored depth). The caller
// destroys it with vkDestroySampler.
VkSampler create_sampler(const Device& device, VkFilter filter, bool compare);

// A 2D view of one layer (for rendering into one slice of an array).
// The caller destroys it with vkDestroyImageView.
VkImageView create_layer_view(const Device& device, const Image& image, uint32_t layer);

}  // namespace penumbra
