#pragma once
// Pipelines shared by the GPU tests: fill.comp (compute, one storage buffer)
// and triangle.vert + color.frag (one green triangle, depth tested).
#include <vulkan/vulkan.h>

#include <cstdint>

#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "gpu/image.h"

namespace penumbra::test {

struct FillPush {
  uint32_t count;
  uint32_t seed;
  uint32_t iterations;
};
uint32_t expected_fill(uint32_t i, uint32_t seed, uint32_t iterations);

struct FillPipeline {
  DescriptorLayout set_layout;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;  // null if the shader failed to load (test already failed)
};
FillPipeline create_fill_pipeline(const Device& device);
void destroy_fill_pipeline(const Device& device, FillPipeline& fill);
void record_fill(const Device& device, VkCommandBuffer cmd, const FillPipeline& fill, const Buffer& buffer,
                 FillPush push, DescriptorArena* arena);

struct TrianglePipeline {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};
TrianglePipeline create_triangle_pipeline(const Device& device, VkFormat color_format, VkFormat depth_format);
void destroy_triangle_pipeline(const Device& device, TrianglePipeline& triangle);
// Transitions color (and depth) from UNDEFINED, renders a green triangle on
// blue; leaves color in COLOR_ATTACHMENT_OPTIMAL.
void record_triangle(VkCommandBuffer cmd, const TrianglePipeline& triangle, const Image& color, const Image& depth);

}  // namespace penumbra::test
