#pragma once
// The frame graph's backend-neutral vocabulary (fg::Format, Use, Stage,
// Layout) in Vulkan terms. Kept apart from the backend so the mapping can be
// tested on its own and read in one place.
#include <vulkan/vulkan.h>

#include "fg/compiled.h"
#include "fg/resources.h"

namespace penumbra {
struct Buffer;
}

namespace penumbra::fg_vulkan {

VkFormat to_vk_format(fg::Format format);
VkImageLayout to_vk_layout(fg::Layout layout);
VkPipelineStageFlags2 to_vk_stages(fg::Stage stages);
// The access flags of every use in `uses` (a StorageWrite is read-write).
VkAccessFlags2 to_vk_access(fg::UseMask uses);
VkImageUsageFlags to_vk_image_usage(fg::UseMask uses);
VkBufferUsageFlags to_vk_buffer_usage(fg::UseMask uses);

// The synchronization2 barriers for one batch.
VkImageMemoryBarrier2 to_vk_image_barrier(const fg::Barrier& barrier, VkImage image, VkImageAspectFlags aspect);
VkBufferMemoryBarrier2 to_vk_buffer_barrier(const fg::Barrier& barrier, const Buffer& buffer);

}  // namespace penumbra::fg_vulkan
