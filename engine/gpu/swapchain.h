#pragma once
// The swapchain of a windowed Device (DeviceOptions::window). A frame:
//   auto acquired = acquire_swapchain_image(device, swapchain, image_available);
//   if (!acquired) -> error (surface lost); if (acquired.value().skip_frame) -> draw nothing this frame
//   record into swapchain.images[i] (layout UNDEFINED -> ... -> PRESENT_SRC_KHR),
//   submit waiting on image_available, signalling swapchain.render_finished[i]
//   present_swapchain_image(device, swapchain, i);
// Resizes, VK_ERROR_OUT_OF_DATE_KHR and VK_SUBOPTIMAL_KHR recreate the
// swapchain inside acquire (after a device wait idle); `generation` counts
// recreations so callers can rebuild size-dependent targets. A minimized
// window (framebuffer 0x0) reports skip_frame until it has a size again.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "core/result.h"
#include "gpu/device.h"

namespace penumbra {

struct Swapchain {
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkSurfaceFormatKHR surface_format{};
  VkExtent2D extent{};
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
  VkImageUsageFlags usage = 0;  // COLOR_ATTACHMENT | TRANSFER_DST (+ TRANSFER_SRC where supported)
  bool vsync = true;
  bool srgb = true;
  std::vector<VkImage> images;
  std::vector<VkImageView> views;
  // One per image: binary semaphores are reused only once that image comes
  // back from presentation, which a per-frame semaphore cannot guarantee.
  std::vector<VkSemaphore> render_finished;
  bool needs_recreate = false;
  uint32_t generation = 0;
};

// vsync: FIFO. Otherwise MAILBOX, else IMMEDIATE, else FIFO. srgb: prefer a
// *_SRGB format (shaders write linear colour). Error when the window is 0x0
// or the surface refuses; a headless device asserts.
Result<Swapchain> create_swapchain(const Device& device, bool vsync = true, bool srgb = true);
void destroy_swapchain(const Device& device, Swapchain& swapchain);

// Waits for the device to go idle and rebuilds for the window's current
// size. Does nothing (leaves needs_recreate set) while the window is 0x0.
Status recreate_swapchain(const Device& device, Swapchain& swapchain);

struct AcquiredImage {
  bool skip_frame = false;  // minimized or still out of date: record nothing, present nothing
  uint32_t index = 0;
};
// `image_available` is signalled when the image may be written (unless skip_frame).
Result<AcquiredImage> acquire_swapchain_image(const Device& device, Swapchain& swapchain, VkSemaphore image_available);

// Presents image `index` once swapchain.render_finished[index] is signalled.
// Out of date or suboptimal marks the swapchain for recreation at the next acquire.
Status present_swapchain_image(const Device& device, Swapchain& swapchain, uint32_t index);

}  // namespace penumbra
