#include "fg_vulkan/vulkan_mapping.h"

#include "core/assert.h"
#include "gpu/barrier.h"
#include "gpu/buffer.h"

namespace penumbra::fg_vulkan {

using fg::Layout;
using fg::Stage;
using fg::Use;

VkFormat to_vk_format(fg::Format format) {
  switch (format) {
    case fg::Format::Undefined: return VK_FORMAT_UNDEFINED;
    case fg::Format::RGBA8Unorm: return VK_FORMAT_R8G8B8A8_UNORM;
    case fg::Format::RGBA8Srgb: return VK_FORMAT_R8G8B8A8_SRGB;
    case fg::Format::BGRA8Unorm: return VK_FORMAT_B8G8R8A8_UNORM;
    case fg::Format::BGRA8Srgb: return VK_FORMAT_B8G8R8A8_SRGB;
    case fg::Format::RGBA16F: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case fg::Format::RGBA32F: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case fg::Format::RG16F: return VK_FORMAT_R16G16_SFLOAT;
    case fg::Format::R16F: return VK_FORMAT_R16_SFLOAT;
    case fg::Format::R32F: return VK_FORMAT_R32_SFLOAT;
    case fg::Format::R32UI: return VK_FORMAT_R32_UINT;
    case fg::Format::D32F: return VK_FORMAT_D32_SFLOAT;
  }
  PENUMBRA_ASSERT(false, "unknown fg::Format");
  return VK_FORMAT_UNDEFINED;
}

VkImageLayout to_vk_layout(Layout layout) {
  switch (layout) {
    case Layout::Undefined: return VK_IMAGE_LAYOUT_UNDEFINED;
    case Layout::ColorAttachment: return VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    case Layout::DepthAttachment: return VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    case Layout::DepthReadOnly: return VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
    case Layout::ShaderReadOnly: return VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    case Layout::General: return VK_IMAGE_LAYOUT_GENERAL;
    case Layout::TransferSrc: return VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    case Layout::TransferDst: return VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    case Layout::Present: return VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  }
  PENUMBRA_ASSERT(false, "unknown fg::Layout");
  return VK_IMAGE_LAYOUT_UNDEFINED;
}

VkPipelineStageFlags2 to_vk_stages(Stage stages) {
  VkPipelineStageFlags2 flags = 0;
  if (has_stage(stages, Stage::DrawIndirect)) flags |= VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
  if (has_stage(stages, Stage::VertexInput)) flags |= VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT;
  if (has_stage(stages, Stage::Vertex)) flags |= VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
  if (has_stage(stages, Stage::Geometry)) flags |= VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT;
  if (has_stage(stages, Stage::Fragment)) flags |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  if (has_stage(stages, Stage::DepthTests))
    flags |= VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  if (has_stage(stages, Stage::ColorOutput)) flags |= VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  if (has_stage(stages, Stage::Compute)) flags |= VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  if (has_stage(stages, Stage::Transfer)) flags |= VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  if (has_stage(stages, Stage::Host)) flags |= VK_PIPELINE_STAGE_2_HOST_BIT;
  return flags;  // 0 == VK_PIPELINE_STAGE_2_NONE: nothing to wait for
}

VkAccessFlags2 to_vk_access(fg::UseMask uses) {
  VkAccessFlags2 access = 0;
  if (has_use(uses, Use::VertexBuffer)) access |= VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
  if (has_use(uses, Use::IndexBuffer)) access |= VK_ACCESS_2_INDEX_READ_BIT;
  if (has_use(uses, Use::IndirectBuffer)) access |= VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
  if (has_use(uses, Use::UniformBuffer)) access |= VK_ACCESS_2_UNIFORM_READ_BIT;
  if (has_use(uses, Use::StorageRead)) access |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
  if (has_use(uses, Use::StorageWrite))
    access |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  if (has_use(uses, Use::SampledRead)) access |= VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
  if (has_use(uses, Use::ColorAttachment))
    access |= VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  if (has_use(uses, Use::DepthAttachmentWrite))
    access |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  if (has_use(uses, Use::DepthAttachmentRead)) access |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  if (has_use(uses, Use::TransferSrc)) access |= VK_ACCESS_2_TRANSFER_READ_BIT;
  if (has_use(uses, Use::TransferDst)) access |= VK_ACCESS_2_TRANSFER_WRITE_BIT;
  if (has_use(uses, Use::HostRead)) access |= VK_ACCESS_2_HOST_READ_BIT;
  // Present: presentation engine access needs no access mask (semaphores order it).
  return access;
}

VkImageUsageFlags to_vk_image_usage(fg::UseMask uses) {
  VkImageUsageFlags usage = 0;
  if (has_use(uses, Use::SampledRead)) usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (has_use(uses, Use::StorageRead) || has_use(uses, Use::StorageWrite)) usage |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (has_use(uses, Use::ColorAttachment)) usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (has_use(uses, Use::DepthAttachmentWrite) || has_use(uses, Use::DepthAttachmentRead))
    usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  if (has_use(uses, Use::TransferSrc)) usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (has_use(uses, Use::TransferDst)) usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  return usage;
}

VkBufferUsageFlags to_vk_buffer_usage(fg::UseMask uses) {
  VkBufferUsageFlags usage = 0;
  if (has_use(uses, Use::VertexBuffer)) usage |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  if (has_use(uses, Use::IndexBuffer)) usage |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
  if (has_use(uses, Use::IndirectBuffer)) usage |= VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
  if (has_use(uses, Use::UniformBuffer)) usage |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
  if (has_use(uses, Use::StorageRead) || has_use(uses, Use::StorageWrite)) usage |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  if (has_use(uses, Use::TransferSrc)) usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  if (has_use(uses, Use::TransferDst)) usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  return usage;
}

namespace {
// Only writes need making available; read-after-read needs no source access.
VkAccessFlags2 source_access(const fg::ResourceState& src) { return src.writes() ? to_vk_access(src.uses) : 0; }
}  // namespace

VkImageMemoryBarrier2 to_vk_image_barrier(const fg::Barrier& barrier, VkImage image, VkImageAspectFlags aspect) {
  return image_barrier(image, aspect, to_vk_layout(barrier.src.layout), to_vk_layout(barrier.dst.layout),
                       to_vk_stages(barrier.src.stages), source_access(barrier.src), to_vk_stages(barrier.dst.stages),
                       to_vk_access(barrier.dst.uses));
}

VkBufferMemoryBarrier2 to_vk_buffer_barrier(const fg::Barrier& barrier, const Buffer& buffer) {
  return buffer_barrier(buffer, to_vk_stages(barrier.src.stages), source_access(barrier.src),
                        to_vk_stages(barrier.dst.stages), to_vk_access(barrier.dst.uses));
}

}  // namespace penumbra::fg_vulkan
