#pragma once
// All the engine knows of an overlay (the demo's ImGui one): a callback that
// draws over the frame's final image as the frame graph's "overlay" pass
// (FrameOutput::overlay, FrameLoop::set_overlay). Its own header so that the
// code making the callback needs nothing else of the renderer.
#include <vulkan/vulkan.h>

#include <functional>

#include "gpu/image.h"

namespace penumbra::render {

// Called while the frame records, with `target` in COLOR_ATTACHMENT_OPTIMAL,
// which it must leave it in; it draws with its own render pass and must
// load, not clear, what the frame put there.
using OverlayRecorder = std::function<void(VkCommandBuffer cmd, const Image& target)>;

}  // namespace penumbra::render
