#include "points/splat/buffer_splat.h"

#include <algorithm>
#include <array>
#include <vector>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "points/sets/set_reads.h"

namespace penumbra::points {
namespace {

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::physical_handle;
using fg_vulkan::VulkanBackend;

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_COMPUTE_BIT;

// The copy between the buffer and the maps' V layers (the buffer tightly packed).
VkBufferImageCopy whole_maps(const fg::ImageDesc& maps) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, maps.layers};
  region.imageExtent = {maps.width, maps.height, 1};
  return region;
}

}  // namespace

Result<std::unique_ptr<BufferSplat>> BufferSplat::create(Device& device, uint32_t frames_in_flight) {
  std::unique_ptr<BufferSplat> splat(new BufferSplat(device));
  splat->buffers_.resize(frames_in_flight);
  // 0 views, 1 counters, 2 points, 3.. one binding per chunk of the maps
  // (vir_splat_buffer.comp says why not an array), as the shader declares them.
  const std::string shaders[] = {"vir_splat_buffer.comp"};
  auto descriptors = create_reflected_layout(device, shaders);
  if (!descriptors) return descriptors.error();
  splat->descriptors_ = descriptors.value();
  const VkPushConstantRange push{kStages, 0, sizeof(shader::SplatPush)};
  splat->layout_ = create_pipeline_layout(device, std::span(&splat->descriptors_.layout, 1), std::span(&push, 1));
  auto pipelines = create_splat_pipelines(device, splat->layout_, "vir_splat_buffer.comp");
  if (!pipelines) return pipelines.error();
  splat->pipelines_ = pipelines.value();
  return splat;
}

BufferSplat::~BufferSplat() {
  for (Buffer& b : buffers_)
    if (b.buffer) destroy_buffer(device_, b);
  destroy_splat_pipelines(device_, pipelines_);
  vkDestroyPipelineLayout(device_.device, layout_, nullptr);
  destroy_descriptor_layout(device_, descriptors_);
}

const Buffer& BufferSplat::buffer_for(uint32_t slot, uint64_t bytes, uint64_t chunk_bytes) {
  Buffer& buffer = buffers_.at(slot);
  if (buffer.buffer && buffer.size == bytes) return buffer;
  if (buffer.buffer) destroy_buffer(device_, buffer);  // the slot's last frame has finished
  buffer = create_buffer(device_, bytes,
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         false, chunk_bytes);
  name_object(device_, buffer.buffer, "splat_buffer");
  return buffer;
}

uint32_t BufferSplat::layers_per_chunk(uint32_t resolution) const {
  const uint64_t layer_bytes = uint64_t{resolution} * resolution * sizeof(uint32_t);
  return static_cast<uint32_t>(std::min<uint64_t>(device_.limits.maxStorageBufferRange / layer_bytes, 1u << 16));
}

bool BufferSplat::fits(uint32_t views, uint32_t resolution) const {
  const uint32_t per_chunk = layers_per_chunk(resolution);
  return per_chunk > 0 && views <= uint64_t{per_chunk} * PENUMBRA_SPLAT_BUFFER_CHUNKS;
}

namespace {

// The buffer's first contents: the kept static maps (`start`) or empty.
fg::BufferHandle add_fill(fg::FrameGraph& graph, fg::BufferHandle created, std::optional<fg::ImageHandle> start,
                          const fg::ImageDesc& maps_desc) {
  struct Fill { fg::ImageHandle from; fg::BufferHandle to; };
  const Fill& fill = graph.add_pass<Fill>(
      start ? "vir_copy_static_maps" : "vir_clear_maps",
      [&](PassBuilder& b, Fill& d) {
        if (start) d.from = b.read(*start, Use::TransferSrc);
        d.to = b.write(created, Use::TransferDst);
      },
      [maps_desc, copy = start.has_value()](const Fill& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Buffer& buffer = ctx.buffer(d.to);
        if (!copy) {
          vkCmdFillBuffer(cmd, buffer.buffer, 0, VK_WHOLE_SIZE, PENUMBRA_EMPTY_DEPTH);
          return;
        }
        const VkBufferImageCopy region = whole_maps(maps_desc);
        vkCmdCopyImageToBuffer(cmd, ctx.image(d.from).image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               buffer.buffer, 1, &region);
      });
  return fill.to;
}

}  // namespace

fg::ImageHandle BufferSplat::add_passes(fg::FrameGraph& graph, uint32_t slot, const std::vector<SplatSource>& sources,
                                        std::optional<fg::ImageHandle> start, const fg::ImageDesc& maps_desc,
                                        uint32_t group, const shader::SplatPush& base, const BufferRange& views,
                                        DescriptorArena* arena, bool read_first) {
  const VkPipeline pipeline = pipelines_.pick(read_first);
  const uint64_t layer_bytes = uint64_t{maps_desc.width} * maps_desc.height * sizeof(uint32_t);
  const uint32_t per_chunk = layers_per_chunk(maps_desc.width);
  const Buffer& owned = buffer_for(slot, layer_bytes * maps_desc.layers, layer_bytes * per_chunk);
  const fg::BufferHandle created =
      graph.import_buffer("splat_buffer", {owned.size}, physical_handle(owned), fg::ResourceState::undefined());
  const fg::BufferHandle filled = add_fill(graph, created, start, maps_desc);

  struct Splat { std::vector<SplatSource> sources; fg::BufferHandle maps; };
  const Splat& splat = graph.add_pass<Splat>(
      "vir_splat",
      [&](PassBuilder& b, Splat& d) {
        for (const SplatSource& s : sources) d.sources.push_back(read_point_set(b, s, Stage::Compute));
        d.maps = b.write(filled, Use::StorageWrite, Stage::Compute);
      },
      [this, pipeline, view_buffer = views, arena, base, group, per_chunk, maps_desc, layer_bytes](
          const Splat& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Buffer& maps = ctx.buffer(d.maps);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        const uint32_t level = base.source.x;
        // Bindings 3..: every chunk bound (the unused ones alias the last layer), so none is left undefined.
        std::array<DescriptorWrite, 3 + PENUMBRA_SPLAT_BUFFER_CHUNKS> writes{};
        const uint64_t chunk_bytes = layer_bytes * per_chunk;
        for (uint32_t c = 0; c < PENUMBRA_SPLAT_BUFFER_CHUNKS; ++c) {
          const uint64_t offset = std::min<uint64_t>(c * chunk_bytes, maps.size - layer_bytes);
          writes[3 + c] = buffer_descriptor(device_, 3 + c, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, maps, offset,
                                            std::min(chunk_bytes, maps.size - offset));
        }
        writes[0] = buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, view_buffer);
        for (uint32_t first = 0; first < maps_desc.layers; first += group) {
          const uint32_t count = std::min(group, maps_desc.layers - first);
          for (const SplatSource& s : d.sources) {
            writes[1] = buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *s.counter_buffer);
            writes[2] = s.points_binding;
            bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, descriptors_, writes, arena);
            shader::SplatPush push = base;
            push.offset = glm::vec4(s.offset, base.offset.w);
            push.views.x = first;
            push.views.y = count;
            push.source.z = first;
            push.source.w = per_chunk;
            vkCmdPushConstants(cmd, layout_, kStages, 0, sizeof(push), &push);
            vkCmdDispatchIndirect(cmd, s.counter_buffer->buffer,
                                  (PENUMBRA_COUNTER_SPLAT_DISPATCH + 4 * level) * sizeof(uint32_t));
          }
        }
      });

  struct ToMaps { fg::BufferHandle from; fg::ImageHandle to; };
  const ToMaps& to_maps = graph.add_pass<ToMaps>(
      "vir_buffer_to_maps",
      [&](PassBuilder& b, ToMaps& d) {
        d.from = b.read(splat.maps, Use::TransferSrc);
        d.to = b.write(graph.create_image("splat_maps", maps_desc), Use::TransferDst);
      },
      [maps_desc](const ToMaps& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        const VkBufferImageCopy region = whole_maps(maps_desc);
        vkCmdCopyBufferToImage(ctx.cmd(), ctx.buffer(d.from).buffer,
                               ctx.image(d.to).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      });
  return to_maps.to;
}

}  // namespace penumbra::points
