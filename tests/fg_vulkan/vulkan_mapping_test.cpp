// The frame graph's vocabulary in Vulkan terms: checked without a device.
#include <gtest/gtest.h>

#include "fg_vulkan/vulkan_mapping.h"
#include "gpu/buffer.h"

namespace penumbra::fg_vulkan {
namespace {

using fg::Layout;
using fg::ResourceState;
using fg::Stage;
using fg::Use;

TEST(VulkanMapping, StorageWriteIsReadWriteAccess) {
  const VkAccessFlags2 access = to_vk_access(fg::use_bit(Use::StorageWrite));
  EXPECT_TRUE(access & VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  EXPECT_TRUE(access & VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

TEST(VulkanMapping, LayoutsAndUsages) {
  EXPECT_EQ(to_vk_layout(Layout::DepthReadOnly), VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
  EXPECT_EQ(to_vk_layout(Layout::Present), VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  EXPECT_EQ(to_vk_format(fg::Format::D32F), VK_FORMAT_D32_SFLOAT);
  const fg::UseMask depth_sampled = fg::use_bit(Use::DepthAttachmentWrite) | fg::use_bit(Use::SampledRead);
  EXPECT_EQ(to_vk_image_usage(depth_sampled),
            VkImageUsageFlags{VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
  EXPECT_EQ(to_vk_buffer_usage(fg::use_bit(Use::IndirectBuffer) | fg::use_bit(Use::StorageWrite)),
            VkBufferUsageFlags{VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT});
  EXPECT_EQ(to_vk_stages(Stage::DepthTests),
            VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT);
  EXPECT_EQ(to_vk_stages(Stage::None), VkPipelineStageFlags2{VK_PIPELINE_STAGE_2_NONE});
}

TEST(VulkanMapping, WriteToReadBarrierMakesTheWriteVisibleAndTransitions) {
  fg::Barrier b;
  b.src = ResourceState::of(Use::DepthAttachmentWrite);
  b.dst = ResourceState::of(Use::SampledRead, Stage::Fragment);
  const VkImageMemoryBarrier2 vk = to_vk_image_barrier(b, VK_NULL_HANDLE, VK_IMAGE_ASPECT_DEPTH_BIT);
  EXPECT_EQ(vk.oldLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(vk.newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_TRUE(vk.srcAccessMask & VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  EXPECT_EQ(vk.dstAccessMask, VkAccessFlags2{VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  EXPECT_EQ(vk.dstStageMask, VkPipelineStageFlags2{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT});
  EXPECT_EQ(vk.subresourceRange.aspectMask, VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT});
}

TEST(VulkanMapping, ReadAfterReadNeedsNoSourceAccess) {
  fg::Barrier b;
  b.is_image = false;
  b.src = ResourceState::of(Use::TransferSrc);
  b.dst = ResourceState::of(Use::StorageRead, Stage::Compute);
  Buffer buffer;
  const VkBufferMemoryBarrier2 vk = to_vk_buffer_barrier(b, buffer);
  EXPECT_EQ(vk.srcAccessMask, VkAccessFlags2{0});
  EXPECT_EQ(vk.srcStageMask, VkPipelineStageFlags2{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT});
  EXPECT_EQ(vk.size, VK_WHOLE_SIZE);
}

}  // namespace
}  // namespace penumbra::fg_vulkan
