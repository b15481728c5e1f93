#pragma once
// Copying a frame-graph image into a host-visible buffer: the colour readback,
// the visibility and shadow-map readbacks, VIR's sampling-rate view.
#include <vulkan/vulkan.h>

#include "fg/frame_graph.h"
#include "gpu/buffer.h"
#include "gpu/device.h"

namespace penumbra::render {

// `buffer` as a host-visible transfer target of exactly `size` bytes, made
// again (after the GPU is idle) only when the size changes.
void ensure_readback_buffer(Device& device, Buffer& buffer, VkDeviceSize size, const char* name);

// Adds pass `pass` copying every layer of `image` (aspect: colour or depth)
// into `host`, layer after layer, and marks the copy as read back so the
// graph keeps it. `host` must hold the whole image.
void add_image_readback(fg::FrameGraph& graph, const char* pass, fg::ImageHandle image, const Buffer& host,
                        VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);

}  // namespace penumbra::render
