#include "test_pipelines.h"

#include <gtest/gtest.h>

#include "gpu/barrier.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"

namespace penumbra::test {

uint32_t expected_fill(uint32_t i, uint32_t seed, uint32_t iterations) {
  uint32_t v = i * 3u + seed;
  for (uint32_t k = 0; k < iterations; ++k) v = v * 1664525u + 1013904223u;
  return v;
}

FillPipeline create_fill_pipeline(const Device& device) {
  FillPipeline fill;
  const DescriptorBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT, 1};
  fill.set_layout = create_descriptor_layout(device, {&binding, 1});
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(FillPush)};
  fill.layout = create_pipeline_layout(device, {&fill.set_layout.layout, 1}, {&push, 1});
  auto shader = load_shader(device, "fill.comp");
  EXPECT_TRUE(shader.ok()) << shader.error().message;
  if (!shader.ok()) return fill;
  fill.pipeline = create_compute_pipeline(device, fill.layout, shader.value());
  vkDestroyShaderModule(device.device, shader.value(), nullptr);
  return fill;
}

void destroy_fill_pipeline(const Device& device, FillPipeline& fill) {
  vkDestroyPipeline(device.device, fill.pipeline, nullptr);
  vkDestroyPipelineLayout(device.device, fill.layout, nullptr);
  destroy_descriptor_layout(device, fill.set_layout);
  fill = {};
}

void record_fill(const Device& device, VkCommandBuffer cmd, const FillPipeline& fill, const Buffer& buffer,
                 FillPush push, DescriptorArena* arena) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fill.pipeline);
  const DescriptorWrite write = buffer_descriptor(device, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer);
  bind_descriptors(device, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fill.layout, 0, fill.set_layout, {&write, 1}, arena);
  vkCmdPushConstants(cmd, fill.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cmd, (push.count + 63) / 64, 1, 1);
}

TrianglePipeline create_triangle_pipeline(const Device& device, VkFormat color_format, VkFormat depth_format) {
  TrianglePipeline triangle;
  auto vertex = load_shader(device, "triangle.vert");
  auto fragment = load_shader(device, "color.frag");
  EXPECT_TRUE(vertex.ok()) << vertex.error().message;
  EXPECT_TRUE(fragment.ok()) << fragment.error().message;
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 16};
  triangle.layout = create_pipeline_layout(device, {}, {&push, 1});
  if (vertex.ok() && fragment.ok()) {
    GraphicsPipelineInfo info;
    info.vertex = vertex.value();
    info.fragment = fragment.value();
    info.cull_mode = VK_CULL_MODE_NONE;
    info.depth_test = info.depth_write = true;
    info.depth_bias = true;
    info.color_formats = {color_format};
    info.depth_format = depth_format;
    triangle.pipeline = create_graphics_pipeline(device, triangle.layout, info);
  }
  if (vertex.ok()) vkDestroyShaderModule(device.device, vertex.value(), nullptr);
  if (fragment.ok()) vkDestroyShaderModule(device.device, fragment.value(), nullptr);
  return triangle;
}

void destroy_triangle_pipeline(const Device& device, TrianglePipeline& triangle) {
  vkDestroyPipeline(device.device, triangle.pipeline, nullptr);
  vkDestroyPipelineLayout(device.device, triangle.layout, nullptr);
  triangle = {};
}

void record_triangle(VkCommandBuffer cmd, const TrianglePipeline& triangle, const Image& color, const Image& depth) {
  const VkImageMemoryBarrier2 to_render[] = {
      image_barrier(color, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                    VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT),
      image_barrier(depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                    VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT)};
  pipeline_barrier(cmd, to_render);

  VkRenderingAttachmentInfo color_attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color_attachment.imageView = color.view;
  color_attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color_attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color_attachment.clearValue.color = {{0.0f, 0.0f, 1.0f, 1.0f}};
  VkRenderingAttachmentInfo depth_attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_attachment.imageView = depth.view;
  depth_attachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_attachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth_attachment.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, color.extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color_attachment;
  rendering.pDepthAttachment = &depth_attachment;
  vkCmdBeginRendering(cmd, &rendering);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, triangle.pipeline);
  const VkViewport viewport{0, 0, static_cast<float>(color.extent.width), static_cast<float>(color.extent.height), 0, 1};
  const VkRect2D scissor{{0, 0}, color.extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdSetDepthBias(cmd, 0.0f, 0.0f, 0.0f);
  const float green[4] = {0.0f, 1.0f, 0.0f, 1.0f};
  vkCmdPushConstants(cmd, triangle.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(green), green);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace penumbra::test
