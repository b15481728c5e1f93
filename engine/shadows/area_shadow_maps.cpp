// The passes that make and read the shadow maps: the multiview depth pass
// (MVR and PCSS) and the VIR resolve.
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

fg::ImageHandle AreaShadows::add_shadow_map_pass(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                                 const SceneInputs& scene, const DrawScene& draw) {
  const AreaShadowPacket& area = packet.area;
  const auto views = static_cast<uint32_t>(area.views.size());
  const uint32_t resolution = area.settings.resolution;
  const bool layered = area.technique == ShadowTechnique::MvrLayered;
  const bool multiview = area.technique == ShadowTechnique::MvrMultiview;
  const char* name = area.technique == ShadowTechnique::Pcss ? "pcss_shadow_map"
                     : layered                               ? "mvr_layered"
                     : multiview                             ? "mvr_multiview"
                                                             : "mvr_shadow_maps";
  const VkPipeline pipeline = multiview ? multiview_pipeline(views) : layered ? layered_ : serial_;
  struct MapPass { SceneInputs scene; fg::ImageHandle maps; };
  const Buffer* view_buffer = &slots_.at(slot).views;
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(slot);
  const ShadowSettings settings = area.settings;
  // mvr_outline draws the outline levels the hybrid would (the same views pick them).
  const points::HybridViews outline_views =
      settings.vir.outline_levels ? hybrid_views_of(area.views, glm::dvec3(packet.world.camera_position), resolution,
                                                    settings.vir.outline_texels)
                                  : points::HybridViews{};
  const MapPass& pass = graph.add_pass<MapPass>(
      name,
      [&](PassBuilder& b, MapPass& d) {
        d.scene = read_scene(b, scene, Stage::Vertex);
        fg::ImageDesc desc{resolution, resolution, views, fg::Format::D32F};
        desc.array_view = true;  // the resolve indexes layers, also when there is one
        d.maps = b.write(b.create_image("shadow_maps", desc), Use::DepthAttachmentWrite);
      },
      [this, slot_views = &slots_.at(slot).layer_views, view_buffer, arena, settings, views, resolution, layered,
       multiview, pipeline, draw, outline_views](const MapPass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Image& maps = ctx.image(d.maps);
        const std::vector<VkBuffer> skinned = skinned_buffers(d.scene, ctx);
        const DrawSubset subset{{}, settings.mvr_outlines, &outline_views};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdSetDepthBias(cmd, settings.raster_constant_bias, 0.0f, settings.slope_bias);
        const DescriptorWrite write = buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *view_buffer);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_layout_, 0, draw_descriptors_,
                         std::span(&write, 1), arena);
        if (multiview) {
          // One render pass, each draw broadcast to views 0..V-1 by the driver.
          begin_depth_rendering(cmd, maps.view, resolution, views, (1u << views) - 1u);
          draw(cmd, draw_layout_, skinned, glm::uvec4(0u), 1, subset);
          vkCmdEndRendering(cmd);
          return;
        }
        if (layered) {
          // One render pass over every layer; instance v of each draw goes to layer v.
          begin_depth_rendering(cmd, maps.view, resolution, views);
          draw(cmd, draw_layout_, skinned, glm::uvec4(0u), views, subset);
          vkCmdEndRendering(cmd);
          return;
        }
        // MVR as the baseline defines it: one depth-only render pass per view.
        for (uint32_t v = 0; v < views; ++v) {
          // (The pool may hand out another image next frame, so layer views
          // live for one frame; they are cheap beside the pass.)
          slot_views->push_back(create_layer_view(device_, maps, v));
          begin_depth_rendering(cmd, slot_views->back(), resolution, 1);
          draw(cmd, draw_layout_, skinned, glm::uvec4(0u, v, 0u, 0u), 1, subset);
          vkCmdEndRendering(cmd);
        }
      });
  return pass.maps;
}


void AreaShadows::record_vir_resolve(const VirResolveResources& d, const VirResolveFrame& frame,
                                     const fg_vulkan::VkPass& ctx, VkPipeline pipeline, VirResolveDispatch dispatch) {
  VkCommandBuffer cmd = ctx.cmd();
  const Slot& uniforms = slots_.at(frame.slot);
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(frame.slot);
  const VkImageView maps_view = ctx.image(d.maps).view;
  // Binding 5 is the PCSS blocker search's; VIR reads it only for the
  // raster depth maps (resolve_vir_raster.comp), and binds its maps there
  // otherwise (resolve_vir.comp never reads it).
  const VkImageView raster_view = d.raster_depth.valid() ? ctx.image(d.raster_depth).view : maps_view;
  const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  // Every form binds the same eight: the edge count and list (6, 7) are the
  // trace's too, which resets the count for the fill (at stride 1 it touches
  // neither and they alias the count, a 16-byte buffer).
  const Buffer& count = ctx.buffer(d.count);
  const Buffer& edges = d.edges.valid() ? ctx.buffer(d.edges) : count;
  const std::array<DescriptorWrite, 8> writes = {
      image_descriptor(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view, read, nearest_),
      image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maps_view, read, nearest_),
      views_descriptor(device_, uniforms.views, frame.view_count),
      buffer_descriptor(device_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uniforms.resolve),
      image_descriptor(4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.visibility).view, VK_IMAGE_LAYOUT_GENERAL),
      image_descriptor(5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, raster_view, read, nearest_),
      buffer_descriptor(device_, 6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, count),
      buffer_descriptor(device_, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, edges)};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, vir_resolve_layout_, 0, vir_resolve_descriptors_,
                   writes, arena);
  VirResolvePush push;
  push.blend_spread = frame.blend_spread;
  push.same_surface = frame.same_surface;
  vkCmdPushConstants(cmd, vir_resolve_layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  if (dispatch == VirResolveDispatch::Edges) {
    vkCmdDispatchIndirect(cmd, count.buffer, 0);
    return;
  }
  // The grid's pixels and the cells are both every stride-th pixel.
  const uint32_t columns = (frame.width + frame.stride - 1) / frame.stride;
  const uint32_t rows = (frame.height + frame.stride - 1) / frame.stride;
  vkCmdDispatch(cmd, (columns + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE,
                (rows + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE, 1);
}

fg::ImageHandle AreaShadows::add_vir_resolve(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                             fg::ImageHandle depth, const HybridRaster::Maps& maps,
                                             uint32_t width, uint32_t height) {
  const VirSettings& vir = packet.area.settings.vir;
  VirResolveFrame frame;
  frame.slot = slot;
  frame.view_count = packet.area.views.size();
  frame.blend_spread = vir.resolve_blend_spread;
  frame.same_surface = vir.resolve_same_surface;
  frame.stride = points::resolve_stride(vir, height);
  frame.width = width;
  frame.height = height;
  const VirResolvePipelines& forms = vir_resolve_pipelines(frame.stride, maps.raster_depth.valid());
  using Resolve = VirResolveResources;
  // Every form reads the camera's depth and the maps.
  auto read_maps = [&](PassBuilder& b, Resolve& d) {
    d.depth = b.read(depth, Use::SampledRead, Stage::Compute);
    d.maps = b.read(maps.points, Use::SampledRead, Stage::Compute);
    if (maps.raster_depth.valid()) d.raster_depth = b.read(maps.raster_depth, Use::SampledRead, Stage::Compute);
  };
  auto recorder = [this, frame](VkPipeline pipeline, VirResolveDispatch dispatch) {
    return [this, frame, pipeline, dispatch](const Resolve& d, PassContext& pass_ctx) {
      record_vir_resolve(d, frame, fg_vulkan::VkPass(pass_ctx), pipeline, dispatch);
    };
  };
  const bool fill_in = frame.stride > 1;
  const Resolve& trace = graph.add_pass<Resolve>(
      fill_in ? "shadow_resolve_trace" : "shadow_resolve",
      [&](PassBuilder& b, Resolve& d) {
        read_maps(b, d);
        d.visibility = b.write(b.create_image("visibility", {width, height, 1, fg::Format::R32F}), Use::StorageWrite,
                               Stage::Compute);
        d.count = b.write(b.create_buffer("vir_resolve_edge_count", {sizeof(glm::uvec4)}), Use::StorageWrite,
                          Stage::Compute);
      },
      recorder(forms.trace, VirResolveDispatch::Grid));
  if (!fill_in) return trace.visibility;
  const Resolve& fill = graph.add_pass<Resolve>(
      "shadow_resolve",
      [&](PassBuilder& b, Resolve& d) {
        read_maps(b, d);
        d.visibility = b.write(trace.visibility, Use::StorageWrite, Stage::Compute);
        d.count = b.write(trace.count, Use::StorageWrite, Stage::Compute);
        d.edges = b.write(b.create_buffer("vir_resolve_edges", {uint64_t{width} * height * sizeof(uint32_t)}),
                          Use::StorageWrite, Stage::Compute);
      },
      recorder(forms.fill, VirResolveDispatch::Cells));
  const Resolve& edges = graph.add_pass<Resolve>(
      "shadow_resolve_edges",
      [&](PassBuilder& b, Resolve& d) {
        read_maps(b, d);
        d.visibility = b.write(fill.visibility, Use::StorageWrite, Stage::Compute);
        b.read(fill.count, Use::IndirectBuffer, Stage::DrawIndirect);
        d.count = b.read(fill.count, Use::StorageRead, Stage::Compute);
        d.edges = b.read(fill.edges, Use::StorageRead, Stage::Compute);
      },
      recorder(forms.edges, VirResolveDispatch::Edges));
  return edges.visibility;
}


}  // namespace penumbra::render
