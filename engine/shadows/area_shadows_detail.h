#pragma once
// Internal to shadows/: what the techniques' files share.
#include <algorithm>
#include <cmath>

#include <vulkan/vulkan.h>

#include "fg/frame_graph.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/descriptors.h"
#include "gpu/image.h"
#include "gpu/vk_check.h"
#include "render/components.h"
#include "shared/shadow_types.h"

namespace penumbra::render::detail {

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::VulkanBackend;

constexpr VkFormat kShadowFormat = VK_FORMAT_D32_SFLOAT;

// The resolves' views (binding 2, a uniform buffer: resolve_common.glsl),
// bound as far as this frame's views reach.
inline DescriptorWrite views_descriptor(const Device& device, const BufferRange& views, size_t view_count) {
  return buffer_descriptor(device, 2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *views.buffer, views.offset,
                           std::max<size_t>(view_count, 1) * sizeof(shader::ShadowView));
}

// The light's radius for PCSS's disk model of a rectangle: the radius of the
// disk of the same area.
inline float equal_area_radius(const lights::AreaLightShape& shape) {
  return std::sqrt(std::max(shape.width * shape.height, 0.0f) / 3.14159265f);
}

}  // namespace penumbra::render::detail
