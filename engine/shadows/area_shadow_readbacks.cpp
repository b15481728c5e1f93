// Readbacks for tests and tools: the maps and the sampling-rate view.
#include "shadows/area_shadows.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/vk_check.h"
#include "lights/poisson_disk.h"
#include "render/depth_rendering.h"
#include "render/mesh_shapes.h"
#include "render/readback_pass.h"
#include "shadows/area_shadows_detail.h"

namespace penumbra::render {

using namespace detail;

void AreaShadows::add_maps_readback(fg::FrameGraph& graph, uint32_t slot, fg::ImageHandle maps, bool splatted) {
  const fg::ImageDesc desc = graph.desc(maps);
  maps_readback_desc_ = desc;
  ensure_readback_buffer(device_, slots_.at(slot).maps_readback,
                         VkDeviceSize{desc.width} * desc.height * desc.layers * sizeof(float), "shadow_maps_readback");
  // Float bits either way: D32 depths, or VIR's depth bits in r32ui texels.
  add_image_readback(graph, "shadow_maps_readback", maps, slots_.at(slot).maps_readback,
                     splatted ? VK_IMAGE_ASPECT_COLOR_BIT : VK_IMAGE_ASPECT_DEPTH_BIT);
}

std::vector<float> AreaShadows::read_maps(uint32_t slot) const {
  const Slot& s = slots_.at(slot);
  if (!s.maps_read || !s.maps_readback.buffer) return {};
  const size_t count = size_t{maps_readback_desc_.width} * maps_readback_desc_.height * maps_readback_desc_.layers;
  std::vector<float> depths(count);
  std::memcpy(depths.data(), s.maps_readback.mapped, count * sizeof(float));  // float bits either way
  return depths;
}

// The sampling-rate view (Fig. 5.4): view 0 rasterized for its coverage, then
// coloured against the point counts, then read back.
void AreaShadows::add_sampling_view(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                    const SceneInputs& scene, const DrawScene& draw, fg::ImageHandle counts) {
  const uint32_t resolution = packet.area.settings.resolution;
  const uint32_t mode = packet.area.settings.vir.sampling_view;
  const Buffer* view_buffer = &slots_.at(slot).views;
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(slot);
  struct Coverage { SceneInputs scene; fg::ImageHandle depth; };
  const Coverage& coverage = graph.add_pass<Coverage>(
      "vir_sampling_coverage",
      [&](PassBuilder& b, Coverage& d) {
        d.scene = read_scene(b, scene, Stage::Vertex);
        d.depth = b.write(b.create_image("sampling_coverage", {resolution, resolution, 1, fg::Format::D32F}),
                          Use::DepthAttachmentWrite);
      },
      [this, view_buffer, arena, resolution, draw](const Coverage& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, serial_);
        vkCmdSetDepthBias(cmd, 0.0f, 0.0f, 0.0f);
        const DescriptorWrite write = buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *view_buffer);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_layout_, 0, draw_descriptors_,
                         std::span(&write, 1), arena);
        begin_depth_rendering(cmd, ctx.image(d.depth).view, resolution, 1);
        draw(cmd, draw_layout_, skinned_buffers(d.scene, ctx), glm::uvec4(0u), 1, {});
        vkCmdEndRendering(cmd);
      });
  struct Colour { fg::ImageHandle counts, depth, view; };
  const Colour& colour = graph.add_pass<Colour>(
      "vir_sampling_view",
      [&](PassBuilder& b, Colour& d) {
        d.counts = b.read(counts, Use::StorageRead, Stage::Compute);
        d.depth = b.read(coverage.depth, Use::SampledRead, Stage::Compute);
        d.view = b.write(b.create_image("sampling_view", {resolution, resolution, 1, fg::Format::RGBA8Unorm}),
                         Use::StorageWrite, Stage::Compute);
      },
      [this, arena, mode, resolution](const Colour& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const std::array<DescriptorWrite, 3> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.counts).view,
                             VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest_),
            image_descriptor(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.view).view,
                             VK_IMAGE_LAYOUT_GENERAL)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, sampling_view_);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, sampling_layout_, 0, sampling_descriptors_,
                         writes, arena);
        vkCmdPushConstants(cmd, sampling_layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(mode), &mode);
        vkCmdDispatch(cmd, (resolution + 7) / 8, (resolution + 7) / 8, 1);
      });
  debug_sources_.sampling_view = colour.view;
  Slot& s = slots_.at(slot);
  ensure_readback_buffer(device_, s.sampling_view_readback, VkDeviceSize{resolution} * resolution * 4,
                         "sampling_view_readback");
  s.sampling_view_read = true;
  s.sampling_view_size = resolution;
  add_image_readback(graph, "sampling_view_readback", colour.view, s.sampling_view_readback);
}

std::vector<uint8_t> AreaShadows::read_sampling_view(uint32_t slot, uint32_t* size) const {
  const Slot& s = slots_.at(slot);
  if (size) *size = s.sampling_view_read ? s.sampling_view_size : 0;
  if (!s.sampling_view_read) return {};
  const size_t bytes = size_t{s.sampling_view_size} * s.sampling_view_size * 4;
  const auto* data = static_cast<const uint8_t*>(s.sampling_view_readback.mapped);
  return std::vector<uint8_t>(data, data + bytes);
}


}  // namespace penumbra::render
