#pragma once
// synchronization2 barrier builders. The frame graph computes its own batches;
// these are for uploads, readbacks, the swapchain and tests.
#include <vulkan/vulkan.h>

#include <span>

namespace penumbra {

struct Buffer;
struct Image;

VkMemoryBarrier2 memory_barrier(VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                                VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);

VkBufferMemoryBarrier2 buffer_barrier(const Buffer& buffer, VkPipelineStageFlags2 src_stages,
                                      VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages,
                                      VkAccessFlags2 dst_access);

// Every mip level and layer of the image.
VkImageMemoryBarrier2 image_barrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout old_layout,
                                    VkImageLayout new_layout, VkPipelineStageFlags2 src_stages,
                                    VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages,
                                    VkAccessFlags2 dst_access);
VkImageMemoryBarrier2 image_barrier(const Image& image, VkImageLayout old_layout, VkImageLayout new_layout,
                                    VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                                    VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);

// One vkCmdPipelineBarrier2 with all of them (nothing recorded when all are empty).
void pipeline_barrier(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                      std::span<const VkBufferMemoryBarrier2> buffers = {},
                      std::span<const VkMemoryBarrier2> memory = {});

}  // namespace penumbra
