#include "gpu/swapchain.h"

#include <GLFW/glfw3.h>

#include <algorithm>

#include "gpu/commands.h"
#include "gpu/vk_check.h"

namespace penumbra {
namespace {

VkExtent2D framebuffer_extent(GLFWwindow* window) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  return {static_cast<uint32_t>(std::max(width, 0)), static_cast<uint32_t>(std::max(height, 0))};
}

VkSurfaceFormatKHR choose_format(const Device& device, bool srgb) {
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical_device, device.surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical_device, device.surface, &count, formats.data()));
  PENUMBRA_ASSERT(!formats.empty(), "the surface reports no formats");
  const VkFormat preferred[] = {srgb ? VK_FORMAT_B8G8R8A8_SRGB : VK_FORMAT_B8G8R8A8_UNORM,
                                srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM};
  for (VkFormat want : preferred)
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  return formats[0];
}

VkPresentModeKHR choose_present_mode(const Device& device, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // the only mode every driver has
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical_device, device.surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical_device, device.surface, &count, modes.data()));
  for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::find(modes.begin(), modes.end(), want) != modes.end()) return want;
  return VK_PRESENT_MODE_FIFO_KHR;
}

void destroy_image_resources(const Device& device, Swapchain& swapchain) {
  for (VkImageView view : swapchain.views) vkDestroyImageView(device.device, view, nullptr);
  for (VkSemaphore semaphore : swapchain.render_finished) vkDestroySemaphore(device.device, semaphore, nullptr);
  swapchain.views.clear();
  swapchain.render_finished.clear();
  swapchain.images.clear();
}

// Builds swapchain.swapchain and its per-image resources for `extent`,
// handing the old swapchain to the driver for reuse.
Status build(const Device& device, Swapchain& swapchain, VkExtent2D extent) {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK_RESULT(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical_device, device.surface, &caps));
  if (caps.currentExtent.width != UINT32_MAX) extent = caps.currentExtent;  // the surface decides
  extent.width = std::clamp(extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
  extent.height = std::clamp(extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  uint32_t image_count = caps.minImageCount + 1;  // one spare so acquire rarely blocks
  if (caps.maxImageCount) image_count = std::min(image_count, caps.maxImageCount);
  swapchain.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) swapchain.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  const VkCompositeAlphaFlagBitsKHR alpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                                                ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                                                : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = device.surface;
  info.minImageCount = image_count;
  info.imageFormat = swapchain.surface_format.format;
  info.imageColorSpace = swapchain.surface_format.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = swapchain.usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = alpha;
  info.presentMode = swapchain.present_mode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain.swapchain;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VK_CHECK_RESULT(vkCreateSwapchainKHR(device.device, &info, nullptr, &created));
  destroy_image_resources(device, swapchain);
  if (swapchain.swapchain) vkDestroySwapchainKHR(device.device, swapchain.swapchain, nullptr);
  swapchain.swapchain = created;
  swapchain.extent = extent;

  uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device.device, created, &count, nullptr));
  swapchain.images.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device.device, created, &count, swapchain.images.data()));
  for (VkImage image : swapchain.images) {
    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = swapchain.surface_format.format;
    view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device.device, &view_info, nullptr, &view));
    swapchain.views.push_back(view);
    swapchain.render_finished.push_back(create_binary_semaphore(device));
  }
  swapchain.needs_recreate = false;
  return Ok{};
}

}  // namespace

Result<Swapchain> create_swapchain(const Device& device, bool vsync, bool srgb) {
  PENUMBRA_ASSERT(device.surface && device.window, "create_swapchain: the device is headless (no window was given)");
  const VkExtent2D extent = framebuffer_extent(device.window);
  if (extent.width == 0 || extent.height == 0) return Error{"cannot create a swapchain for a 0x0 window"};
  Swapchain swapchain;
  swapchain.vsync = vsync;
  swapchain.srgb = srgb;
  swapchain.surface_format = choose_format(device, srgb);
  swapchain.present_mode = choose_present_mode(device, vsync);
  if (Status s = build(device, swapchain, extent); !s) return s.error();
  return swapchain;
}

void destroy_swapchain(const Device& device, Swapchain& swapchain) {
  if (!swapchain.swapchain) return;
  VK_CHECK(vkDeviceWaitIdle(device.device));  // presentation may still read the images
  destroy_image_resources(device, swapchain);
  vkDestroySwapchainKHR(device.device, swapchain.swapchain, nullptr);
  swapchain = {};
}

Status recreate_swapchain(const Device& device, Swapchain& swapchain) {
  const VkExtent2D extent = framebuffer_extent(device.window);
  if (extent.width == 0 || extent.height == 0) {
    swapchain.needs_recreate = true;
    return Ok{};
  }
  VK_CHECK(vkDeviceWaitIdle(device.device));  // nothing may still use the old images or semaphores
  if (Status s = build(device, swapchain, extent); !s) return s;
  ++swapchain.generation;
  return Ok{};
}

Result<AcquiredImage> acquire_swapchain_image(const Device& device, Swapchain& swapchain, VkSemaphore image_available) {
  const VkExtent2D extent = framebuffer_extent(device.window);
  if (extent.width == 0 || extent.height == 0) return AcquiredImage{true, 0};
  if (swapchain.needs_recreate || extent.width != swapchain.extent.width || extent.height != swapchain.extent.height)
    if (Status s = recreate_swapchain(device, swapchain); !s) return s.error();

  for (int attempt = 0; attempt < 2; ++attempt) {
    uint32_t index = 0;
    const VkResult result =
        vkAcquireNextImageKHR(device.device, swapchain.swapchain, UINT64_MAX, image_available, VK_NULL_HANDLE, &index);
    if (result == VK_SUCCESS) return AcquiredImage{false, index};
    if (result == VK_SUBOPTIMAL_KHR) {  // the image is acquired and the semaphore will signal: use it
      swapchain.needs_recreate = true;
      return AcquiredImage{false, index};
    }
    if (result != VK_ERROR_OUT_OF_DATE_KHR) VK_CHECK_RESULT(result);
    if (Status s = recreate_swapchain(device, swapchain); !s) return s.error();
    if (swapchain.needs_recreate) break;  // minimized meanwhile
  }
  return AcquiredImage{true, 0};
}

Status present_swapchain_image(const Device& device, Swapchain& swapchain, uint32_t index) {
  PENUMBRA_ASSERT(index < swapchain.images.size(), "present_swapchain_image: image index out of range");
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &swapchain.render_finished[index];
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain.swapchain;
  info.pImageIndices = &index;
  const VkResult result = vkQueuePresentKHR(device.queue, &info);
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) {
    swapchain.needs_recreate = true;
    return Ok{};
  }
  VK_CHECK_RESULT(result);
  return Ok{};
}

}  // namespace penumbra
