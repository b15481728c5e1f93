#pragma once
// Pipeline layouts, graphics pipelines for dynamic rendering (no render pass
// objects) and compute pipelines. Viewport and scissor are always dynamic;
// so are depth bias values when depth bias is enabled.
#include <vulkan/vulkan.h>

#include <span>
#include <vector>

#include "gpu/device.h"

namespace penumbra {

// Asserts the push constant ranges fit maxPushConstantsSize.
VkPipelineLayout create_pipeline_layout(const Device& device, std::span<const VkDescriptorSetLayout> set_layouts,
                                        std::span<const VkPushConstantRange> push_constants = {});

struct GraphicsPipelineInfo {
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule geometry = VK_NULL_HANDLE;  // optional; needs the geometryShader feature
  VkShaderModule fragment = VK_NULL_HANDLE;  // optional: depth-only passes leave it null
  const VkSpecializationInfo* specialization = nullptr;  // given to every stage
  std::vector<VkVertexInputBindingDescription> vertex_bindings;
  std::vector<VkVertexInputAttributeDescription> vertex_attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;  // LINE/POINT need fillModeNonSolid
  VkCullModeFlags cull_mode = VK_CULL_MODE_BACK_BIT;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depth_test = false;
  bool depth_write = false;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  bool depth_bias = false;   // enabled; values from vkCmdSetDepthBias (dynamic state)
  bool depth_clamp = false;  // needs the depthClamp feature
  std::vector<VkFormat> color_formats;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  uint32_t view_mask = 0;    // multiview: one bit per view, at most maxMultiviewViewCount
  bool alpha_blend = false;  // src-alpha over dst on every color attachment
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // Overestimating conservative rasterization: a fragment for every pixel the
  // primitive touches. Needs VK_EXT_conservative_rasterization (asserted).
  bool conservative_overestimate = false;
};

// Asserts on misuse (a feature not enabled, too many views or attachments).
VkPipeline create_graphics_pipeline(const Device& device, VkPipelineLayout layout, const GraphicsPipelineInfo& info);

VkPipeline create_compute_pipeline(const Device& device, VkPipelineLayout layout, VkShaderModule shader,
                                   const VkSpecializationInfo* specialization = nullptr);

}  // namespace penumbra
