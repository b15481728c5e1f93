#include "gpu/image.h"

#include "gpu/buffer.h"
#include "gpu/vk_check.h"

namespace penumbra {
namespace {

VkImageView create_view(const Device& device, const Image& image, VkImageViewType type, uint32_t first_layer,
                        uint32_t layer_count) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image.image;
  info.viewType = type;
  info.format = image.format;
  info.subresourceRange = {image.aspect, 0, image.mip_levels, first_layer, layer_count};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(device.device, &info, nullptr, &view));
  return view;
}

}  // namespace

VkImageAspectFlags aspect_of(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT: return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    case VK_FORMAT_S8_UINT: return VK_IMAGE_ASPECT_STENCIL_BIT;
    default: return VK_IMAGE_ASPECT_COLOR_BIT;
  }
}

Status check_image_limits(const Device& device, const ImageCreateInfo& info) {
  const DeviceLimits& limits = device.limits;
  const std::string size = std::to_string(info.extent.width) + "x" + std::to_string(info.extent.height);
  if (info.extent.width == 0 || info.extent.height == 0) return Error{"image extent " + size + " is empty"};
  if (info.extent.width > limits.maxImageDimension2D || info.extent.height > limits.maxImageDimension2D)
    return Error{"image of " + size + " exceeds maxImageDimension2D (" + std::to_string(limits.maxImageDimension2D) + ")"};
  if (info.layers == 0 || info.layers > limits.maxImageArrayLayers)
    return Error{"image with " + std::to_string(info.layers) + " layers is outside 1..maxImageArrayLayers (" +
                 std::to_string(limits.maxImageArrayLayers) + ")"};
  if (info.usage == 0) return Error{"image usage is empty"};
  VkImageFormatProperties properties;
  const VkResult result = vkGetPhysicalDeviceImageFormatProperties(device.physical_device, info.format, VK_IMAGE_TYPE_2D,
                                                                    VK_IMAGE_TILING_OPTIMAL, info.usage, 0, &properties);
  if (result == VK_ERROR_FORMAT_NOT_SUPPORTED)
    return Error{"format " + std::to_string(info.format) + " does not support usage " + std::to_string(info.usage) +
                 " on this device"};
  VK_CHECK(result);
  if (info.layers > properties.maxArrayLayers || info.mip_levels > properties.maxMipLevels ||
      !(properties.sampleCounts & info.samples))
    return Error{"format " + std::to_string(info.format) + " allows at most " + std::to_string(properties.maxArrayLayers) +
                 " layers, " + std::to_string(properties.maxMipLevels) + " mips and sample counts " +
                 std::to_string(properties.sampleCounts)};
  return Ok{};
}

Image create_unbound_image(const Device& device, const ImageCreateInfo& info) {
  Status fits = check_image_limits(device, info);
  PENUMBRA_ASSERT(fits.ok(), "create_image: " + fits.error().message);
  const VkImageViewType view_type = info.view_type != VK_IMAGE_VIEW_TYPE_MAX_ENUM
                                        ? info.view_type
                                        : (info.layers == 1 ? VK_IMAGE_VIEW_TYPE_2D : VK_IMAGE_VIEW_TYPE_2D_ARRAY);
  PENUMBRA_ASSERT(view_type == VK_IMAGE_VIEW_TYPE_2D_ARRAY || (view_type == VK_IMAGE_VIEW_TYPE_2D && info.layers == 1),
                  "create_image: view type must be 2D (one layer) or 2D_ARRAY");

  Image image;
  image.format = info.format;
  image.extent = info.extent;
  image.layers = info.layers;
  image.mip_levels = info.mip_levels;
  image.aspect = aspect_of(info.format);
  image.view_type = view_type;
  image.usage = info.usage;

  VkImageCreateInfo create{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  create.imageType = VK_IMAGE_TYPE_2D;
  create.format = info.format;
  create.extent = {info.extent.width, info.extent.height, 1};
  create.mipLevels = info.mip_levels;
  create.arrayLayers = info.layers;
  create.samples = info.samples;
  create.tiling = VK_IMAGE_TILING_OPTIMAL;
  create.usage = info.usage;
  create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device.device, &create, nullptr, &image.image));
  return image;
}

void bind_image_memory(const Device& device, Image& image, VkDeviceMemory memory, VkDeviceSize offset) {
  VK_CHECK(vkBindImageMemory(device.device, image.image, memory, offset));
  // Views exist only for usages that take one; a transfer-only image has none.
  const VkImageUsageFlags viewed = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                   VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
  if (image.usage & viewed) image.view = create_view(device, image, image.view_type, 0, image.layers);
}

Image create_image(const Device& device, const ImageCreateInfo& info) {
  Image image = create_unbound_image(device, info);
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device.device, image.image, &requirements);
  image.memory = allocate_memory(device, requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  bind_image_memory(device, image, image.memory.memory, 0);
  return image;
}

VkSampler create_sampler(const Device& device, VkFilter filter, bool compare) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = filter;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.compareEnable = compare ? VK_TRUE : VK_FALSE;
  info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(device.device, &info, nullptr, &sampler));
  return sampler;
}

void destroy_image(const Device& device, Image& image) {
  if (image.view) vkDestroyImageView(device.device, image.view, nullptr);
  if (image.image) vkDestroyImage(device.device, image.image, nullptr);
  free_memory(device, image.memory);
  image = {};
}

VkImageView create_layer_view(const Device& device, const Image& image, uint32_t layer) {
  PENUMBRA_ASSERT(image.view, "create_layer_view: the image's usage takes no views");
  PENUMBRA_ASSERT(layer < image.layers, "create_layer_view: layer " + std::to_string(layer) + " of an image with " +
                                            std::to_string(image.layers) + " layers");
  return create_view(device, image, VK_IMAGE_VIEW_TYPE_2D, layer, 1);
}

}  // namespace penumbra
