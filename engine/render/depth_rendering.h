#pragma once
// The depth-only render passes of the shadow maps (MVR's, PCSS's and VIR's
// raster meshes): one attachment cleared to the far plane, the whole square
// as viewport and scissor.
#include <vulkan/vulkan.h>

#include <cstdint>

namespace penumbra::render {

// Begins dynamic rendering into `view` (a depth image view of `layers`
// layers, or with a view mask the multiview layers it names).
void begin_depth_rendering(VkCommandBuffer cmd, VkImageView view, uint32_t resolution, uint32_t layers,
                           uint32_t view_mask = 0);

// The whole resolution x resolution square as viewport (depth 0 to 1) and scissor.
void set_square_viewport(VkCommandBuffer cmd, uint32_t resolution);

}  // namespace penumbra::render
