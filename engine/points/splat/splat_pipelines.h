#pragma once
// The compute splat's two forms (shaders/points/vir_splat_main.glsl,
// specialization constant 0): each texel a point passes is read before its
// atomic min, which spares a GPU the atomics of the points behind; or the
// atomic min alone, which is faster on lavapipe, where the read and the
// atomic are each a loop over the SIMD lanes (docs/BENCHMARKS.md, "What
// bounds the large splat"). The same maps either way: the min of the same bits.
#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/device.h"
#include "points/vir_settings.h"

namespace penumbra::points {

struct SplatPipelines {
  VkPipeline read_first = VK_NULL_HANDLE;   // read, then atomic min only where nearer
  VkPipeline atomic_only = VK_NULL_HANDLE;  // every passing texel straight to the atomic min

  VkPipeline pick(bool read_before_min) const { return read_before_min ? read_first : atomic_only; }
};

// Both forms of the compute splat in `shader_file` (vir_splat.comp or vir_splat_buffer.comp).
Result<SplatPipelines> create_splat_pipelines(const Device& device, VkPipelineLayout layout, const char* shader_file);
void destroy_splat_pipelines(const Device& device, SplatPipelines& pipelines);

// Whether the splat reads before its atomic min on this device (SplatRead::Auto:
// everywhere but on CPU devices).
bool reads_before_min(SplatRead read, const Device& device);

}  // namespace penumbra::points
