#include "gpu/pipeline.h"

#include <bit>
#include <string>

#include "gpu/vk_check.h"

namespace penumbra {
namespace {

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits stage_bit, VkShaderModule module,
                                      const VkSpecializationInfo* specialization) {
  VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage = stage_bit;
  info.module = module;
  info.pName = "main";
  info.pSpecializationInfo = specialization;
  return info;
}

void check_graphics_info(const Device& device, const GraphicsPipelineInfo& info) {
  const DeviceFeatures& f = device.features;
  PENUMBRA_ASSERT(info.vertex, "create_graphics_pipeline: no vertex shader");
  PENUMBRA_ASSERT(!info.geometry || f.core.geometryShader, "create_graphics_pipeline: geometryShader is not enabled");
  PENUMBRA_ASSERT(info.polygon_mode == VK_POLYGON_MODE_FILL || f.core.fillModeNonSolid,
                  "create_graphics_pipeline: fillModeNonSolid is not enabled");
  PENUMBRA_ASSERT(!info.depth_clamp || f.core.depthClamp, "create_graphics_pipeline: depthClamp is not enabled");
  PENUMBRA_ASSERT(info.color_formats.size() <= device.limits.maxColorAttachments,
                  "create_graphics_pipeline: " + std::to_string(info.color_formats.size()) +
                      " color attachments exceed maxColorAttachments (" +
                      std::to_string(device.limits.maxColorAttachments) + ")");
  const int views = std::popcount(info.view_mask);
  PENUMBRA_ASSERT(info.view_mask == 0 || f.vulkan11.multiview, "create_graphics_pipeline: multiview is not enabled");
  PENUMBRA_ASSERT(static_cast<uint32_t>(32 - std::countl_zero(info.view_mask)) <= device.limits.maxMultiviewViewCount,
                  "create_graphics_pipeline: view mask with " + std::to_string(views) +
                      " views reaches past maxMultiviewViewCount (" +
                      std::to_string(device.limits.maxMultiviewViewCount) + ")");
  // Without attachments only a fragment shader's storage writes have effect.
  PENUMBRA_ASSERT(!info.color_formats.empty() || info.depth_format != VK_FORMAT_UNDEFINED || info.fragment,
                  "create_graphics_pipeline: no color or depth attachment format and no fragment shader");
}

// Every color attachment writes RGBA; alpha_blend: "over" blending.
VkPipelineColorBlendAttachmentState color_attachment(bool alpha_blend) {
  VkPipelineColorBlendAttachmentState attachment{};
  attachment.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (!alpha_blend) return attachment;
  attachment.blendEnable = VK_TRUE;
  attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
  attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  attachment.colorBlendOp = VK_BLEND_OP_ADD;
  attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  return attachment;
}

}  // namespace

VkPipelineLayout create_pipeline_layout(const Device& device, std::span<const VkDescriptorSetLayout> set_layouts,
                                        std::span<const VkPushConstantRange> push_constants) {
  for (const VkPushConstantRange& range : push_constants)
    PENUMBRA_ASSERT(range.offset + range.size <= device.limits.maxPushConstantsSize,
                    "create_pipeline_layout: push constants up to byte " + std::to_string(range.offset + range.size) +
                        " exceed maxPushConstantsSize (" + std::to_string(device.limits.maxPushConstantsSize) + ")");
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = static_cast<uint32_t>(set_layouts.size());
  info.pSetLayouts = set_layouts.data();
  info.pushConstantRangeCount = static_cast<uint32_t>(push_constants.size());
  info.pPushConstantRanges = push_constants.data();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device.device, &info, nullptr, &layout));
  return layout;
}

VkPipeline create_graphics_pipeline(const Device& device, VkPipelineLayout layout, const GraphicsPipelineInfo& info) {
  check_graphics_info(device, info);
  std::vector<VkPipelineShaderStageCreateInfo> stages{stage(VK_SHADER_STAGE_VERTEX_BIT, info.vertex, info.specialization)};
  if (info.geometry) stages.push_back(stage(VK_SHADER_STAGE_GEOMETRY_BIT, info.geometry, info.specialization));
  if (info.fragment) stages.push_back(stage(VK_SHADER_STAGE_FRAGMENT_BIT, info.fragment, info.specialization));

  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(info.vertex_bindings.size());
  vertex_input.pVertexBindingDescriptions = info.vertex_bindings.data();
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(info.vertex_attributes.size());
  vertex_input.pVertexAttributeDescriptions = info.vertex_attributes.data();

  VkPipelineInputAssemblyStateCreateInfo input_assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  input_assembly.topology = info.topology;

  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.depthClampEnable = info.depth_clamp;
  raster.polygonMode = info.polygon_mode;
  raster.cullMode = info.cull_mode;
  raster.frontFace = info.front_face;
  raster.depthBiasEnable = info.depth_bias;
  raster.lineWidth = 1.0f;
  VkPipelineRasterizationConservativeStateCreateInfoEXT conservative{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_CONSERVATIVE_STATE_CREATE_INFO_EXT};
  if (info.conservative_overestimate) {
    PENUMBRA_ASSERT(device.extensions.conservative_rasterization,
                    "create_graphics_pipeline: conservative rasterization needs VK_EXT_conservative_rasterization");
    conservative.conservativeRasterizationMode = VK_CONSERVATIVE_RASTERIZATION_MODE_OVERESTIMATE_EXT;
    conservative.extraPrimitiveOverestimationSize = 0.0f;
    raster.pNext = &conservative;
  }

  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = info.samples;

  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = info.depth_test;
  depth.depthWriteEnable = info.depth_write;
  depth.depthCompareOp = info.depth_compare;

  std::vector<VkPipelineColorBlendAttachmentState> attachments(info.color_formats.size(),
                                                               color_attachment(info.alpha_blend));
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = static_cast<uint32_t>(attachments.size());
  blend.pAttachments = attachments.data();

  std::vector<VkDynamicState> dynamic_states{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  if (info.depth_bias) dynamic_states.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = static_cast<uint32_t>(dynamic_states.size());
  dynamic.pDynamicStates = dynamic_states.data();

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.viewMask = info.view_mask;
  rendering.colorAttachmentCount = static_cast<uint32_t>(info.color_formats.size());
  rendering.pColorAttachmentFormats = info.color_formats.data();
  rendering.depthAttachmentFormat = info.depth_format;

  VkGraphicsPipelineCreateInfo create{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  create.pNext = &rendering;
  create.stageCount = static_cast<uint32_t>(stages.size());
  create.pStages = stages.data();
  create.pVertexInputState = &vertex_input;
  create.pInputAssemblyState = &input_assembly;
  create.pViewportState = &viewport;
  create.pRasterizationState = &raster;
  create.pMultisampleState = &multisample;
  create.pDepthStencilState = &depth;
  create.pColorBlendState = &blend;
  create.pDynamicState = &dynamic;
  create.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(device.device, VK_NULL_HANDLE, 1, &create, nullptr, &pipeline));
  return pipeline;
}

VkPipeline create_compute_pipeline(const Device& device, VkPipelineLayout layout, VkShaderModule shader,
                                   const VkSpecializationInfo* specialization) {
  PENUMBRA_ASSERT(shader, "create_compute_pipeline: no shader module");
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = stage(VK_SHADER_STAGE_COMPUTE_BIT, shader, specialization);
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(device.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return pipeline;
}

}  // namespace penumbra
