#include "render/depth_rendering.h"

namespace penumbra::render {

void begin_depth_rendering(VkCommandBuffer cmd, VkImageView view, uint32_t resolution, uint32_t layers,
                           uint32_t view_mask) {
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, {resolution, resolution}};
  info.layerCount = view_mask ? 0 : layers;  // multiview: the view mask names the layers
  info.viewMask = view_mask;
  info.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &info);
  set_square_viewport(cmd, resolution);
}

void set_square_viewport(VkCommandBuffer cmd, uint32_t resolution) {
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(resolution), static_cast<float>(resolution), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {resolution, resolution}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace penumbra::render
