// The passes that read a point set: clearing the maps, splatting into
// images or storage buffers, and the point-count debug view.
#include "points/vir_points.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/log.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/barrier.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/vk_check.h"
#include "lights/hash.h"
#include "lights/light_view.h"
#include "points/generation/draw_windows.h"
#include "points/sets/set_reads.h"
#include "points/sets/static_maps.h"
#include "points/generation/vir_graphics.h"
#include "points/vir_points_detail.h"


namespace penumbra::points {

using namespace detail;

fg::ImageHandle VirPoints::add_clear(fg::FrameGraph& graph, const char* name, fg::ImageHandle maps) {
  struct Clear { fg::ImageHandle maps; };
  const Clear& clear = graph.add_pass<Clear>(
      name, [&](PassBuilder& b, Clear& d) { d.maps = b.write(maps, Use::TransferDst); },
      [](const Clear& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkClearColorValue empty{};
        empty.uint32[0] = PENUMBRA_EMPTY_DEPTH;
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS};
        vkCmdClearColorImage(ctx.cmd(), ctx.image(d.maps).image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &empty, 1, &all);
      });
  return clear.maps;
}

namespace {

// The accumulation methods' scratch, emptied before a traversal splats into it.
void clear_scratch(VkCommandBuffer cmd, const Image& scratch) {
  VkClearColorValue empty{};
  empty.uint32[0] = PENUMBRA_EMPTY_DEPTH;
  const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS};
  vkCmdClearColorImage(cmd, scratch.image, VK_IMAGE_LAYOUT_GENERAL, &empty, 1, &all);
  compute_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

// A traversal's `count` scratch layers into the maps' layers from `first`.
void copy_scratch_layers(VkCommandBuffer cmd, const Image& scratch, const Image& maps, uint32_t first, uint32_t count,
                         uint32_t resolution) {
  compute_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkImageCopy region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, count};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, first, count};
  region.extent = {resolution, resolution, 1};
  vkCmdCopyImage(cmd, scratch.image, VK_IMAGE_LAYOUT_GENERAL, maps.image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
  compute_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

}  // namespace

fg::ImageHandle VirPoints::add_splat(fg::FrameGraph& graph, const char* name, const std::vector<SetRead>& reads,
                                     fg::ImageHandle into, const VirFrame& frame, const shader::SplatPush& base,
                                     const BufferRange& views, DescriptorArena* arena, bool keep) {
  const VirSettings& vir = frame.vir;
  const auto view_count = static_cast<uint32_t>(frame.views.size());
  // Views per traversal of the points, by method (add_splat_passes made the scratch).
  const uint32_t group = views_per_traversal(vir, view_count);
  const bool gs = vir.splat == SplatMethod::GeometryShader;
  const bool accumulate = vir.accumulate && !gs && group < view_count;
  const VkPipeline pipeline = splat_.pick(reads_before_min(vir.splat_read, device_));
  const BufferRange view_buffer = views;  // by value: the ring's piece outlives the call, not the reference
  struct Splat {
    std::vector<SetRead> sets;
    fg::ImageHandle maps;
  };
  Image* scratch = accumulate ? &scratch_ : nullptr;
  const bool scratch_fresh = accumulate && scratch_fresh_;
  if (accumulate) scratch_fresh_ = false;
  const Splat& splat = graph.add_pass<Splat>(
      name,
      [&](PassBuilder& b, Splat& d) {
        for (const SetRead& r : reads) d.sets.push_back(read_point_set(b, r, gs ? Stage::Vertex : Stage::Compute));
        d.maps = b.write(into, Use::StorageWrite, gs ? Stage::Fragment : Stage::Compute);
        if (keep) b.side_effect();  // the kept maps serve later frames, which the graph cannot see
      },
      [this, pipeline, view_buffer, arena, base, group, view_count, scratch, scratch_fresh, gs](const Splat& d,
                                                                                              PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Image& maps = ctx.image(d.maps);
        const VkPipelineBindPoint bind_point = gs ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE;
        if (!gs) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        if (scratch_fresh) {
          const VkImageMemoryBarrier2 to_general =
              image_barrier(*scratch, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
          pipeline_barrier(cmd, std::span(&to_general, 1));
        }
        if (scratch)  // the maps' transition (by the graph, for compute) before the copies write them
          compute_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkImageView target = scratch ? scratch->view : maps.view;
        for (uint32_t first = 0; first < view_count; first += group) {
          const uint32_t count = std::min(group, view_count - first);
          if (scratch) clear_scratch(cmd, *scratch);  // the accumulation methods: a cleared scratch per traversal
          const uint32_t level = base.source.x;
          for (const SetRead& r : d.sets) {
            const std::array<DescriptorWrite, 4> writes = {
                buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, view_buffer),
                buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, r.set->counters),
                level_descriptor(2, *r.set, level),
                image_descriptor(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, target, VK_IMAGE_LAYOUT_GENERAL)};
            bind_descriptors(device_, cmd, bind_point, splat_layout_, 0, splat_descriptors_, writes, arena);
            shader::SplatPush push = base;
            push.offset = glm::vec4(r.offset, base.offset.w);
            push.views.x = first;
            push.views.y = count;
            push.source.z = scratch ? 0u : first;
            vkCmdPushConstants(cmd, splat_layout_, kVirStages, 0, sizeof(push), &push);
            if (gs)
              graphics_->splat(cmd, r.set->counters.buffer, level, base.views.z);
            else
              vkCmdDispatchIndirect(cmd, r.set->counters.buffer,
                                    (PENUMBRA_COUNTER_SPLAT_DISPATCH + 4 * level) * sizeof(uint32_t));
          }
          if (scratch) copy_scratch_layers(cmd, *scratch, maps, first, count, scratch_resolution_);
        }
      });
  return splat.maps;
}

std::optional<fg::ImageHandle> VirPoints::add_buffer_splat(fg::FrameGraph& graph, const std::vector<SetRead>& reads,
                                                           std::optional<fg::ImageHandle> start,
                                                           const fg::ImageDesc& maps_desc, const VirFrame& frame,
                                                           const shader::SplatPush& base, const BufferRange& views,
                                                           uint32_t slot, DescriptorArena* arena) {
  if (!frame.vir.splat_buffer) return std::nullopt;
  if (!buffer_splat_->fits(maps_desc.layers, maps_desc.width)) {
    if (!buffer_fallback_said_)
      PENUMBRA_WARN("vir: %u views at %u^2 exceed the storage-buffer splat's %d bindings of %u layers; "
                    "splatting into the image array instead", maps_desc.layers, maps_desc.width,
                    PENUMBRA_SPLAT_BUFFER_CHUNKS, buffer_splat_->layers_per_chunk(maps_desc.width));
    buffer_fallback_said_ = true;
    return std::nullopt;
  }
  std::vector<SplatSource> sources;
  const uint32_t level = base.source.x;
  for (const SetRead& r : reads)
    sources.push_back({r.counters, r.points, &r.set->counters, level_descriptor(2, *r.set, level), r.offset});
  const uint32_t group = views_per_traversal(frame.vir, maps_desc.layers);
  return buffer_splat_->add_passes(graph, slot, sources, start, maps_desc, group, base, views, arena,
                                   reads_before_min(frame.vir.splat_read, device_));
}

fg::ImageHandle VirPoints::add_counts(fg::FrameGraph& graph, const std::vector<SetRead>& reads, const BufferRange& views,
                                      const shader::SplatPush& base, DescriptorArena* arena) {
  const uint32_t resolution = base.views.z;
  struct Clear { fg::ImageHandle counts; };
  const Clear& clear = graph.add_pass<Clear>(
      "vir_clear_counts",
      [&](PassBuilder& b, Clear& d) {
        fg::ImageDesc desc{resolution, resolution, 1, fg::Format::R32UI};
        desc.array_view = true;
        d.counts = b.write(b.create_image("sampling_counts", desc), Use::TransferDst);
      },
      [](const Clear& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        const VkClearColorValue zero{};
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(ctx.cmd(), ctx.image(d.counts).image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &all);
      });
  struct Count { std::vector<SetRead> sets; fg::ImageHandle counts; };
  const BufferRange view_buffer = views;  // by value: the ring's piece outlives the call, not the reference
  const Count& count = graph.add_pass<Count>(
      "vir_sampling_count",
      [&](PassBuilder& b, Count& d) {
        for (const SetRead& r : reads) d.sets.push_back(read_point_set(b, r, Stage::Compute));
        d.counts = b.write(clear.counts, Use::StorageWrite, Stage::Compute);
      },
      [this, view_buffer, base, arena](const Count& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, count_);
        const uint32_t level = base.source.x;
        for (const SetRead& r : d.sets) {
          const std::array<DescriptorWrite, 4> writes = {
              buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, view_buffer),
              buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, r.set->counters),
              level_descriptor(2, *r.set, level),
              image_descriptor(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.counts).view,
                               VK_IMAGE_LAYOUT_GENERAL)};
          bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, splat_layout_, 0, splat_descriptors_, writes,
                           arena);
          shader::SplatPush push = base;
          push.offset = glm::vec4(r.offset, 0.0f);
          push.views.x = 0u;  // view 0
          vkCmdPushConstants(cmd, splat_layout_, kVirStages, 0, sizeof(push), &push);
          vkCmdDispatchIndirect(cmd, r.set->counters.buffer, (PENUMBRA_COUNTER_SPLAT_DISPATCH + 4 * level) * sizeof(uint32_t));
        }
      });
  return count.counts;
}


}  // namespace penumbra::points
