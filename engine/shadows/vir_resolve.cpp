// VIR's resolve (vir_shadows.h): the traced grid, the fill between its
// pixels, and the edges the fill listed.
#include <array>

#include "fg_vulkan/vulkan_backend.h"
#include "shadows/area_shadows_detail.h"
#include "shadows/vir_shadows.h"

namespace penumbra::render {

using namespace detail;

void VirShadows::record_resolve(const ResolveResources& d, const ResolveFrame& frame, const fg_vulkan::VkPass& ctx,
                                VkPipeline pipeline, ResolveDispatch dispatch) const {
  VkCommandBuffer cmd = ctx.cmd();
  const ShadowSlotBuffers& uniforms = *frame.slot;
  DescriptorArena* arena = frame.slot->arena;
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
  bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, resolve_layout_, 0, resolve_descriptors_,
                   writes, arena);
  VirResolvePush push;
  push.blend_spread = frame.blend_spread;
  push.same_surface = frame.same_surface;
  vkCmdPushConstants(cmd, resolve_layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  if (dispatch == ResolveDispatch::Edges) {
    vkCmdDispatchIndirect(cmd, count.buffer, 0);
    return;
  }
  // The grid's pixels and the cells are both every stride-th pixel.
  const uint32_t columns = (frame.width + frame.stride - 1) / frame.stride;
  const uint32_t rows = (frame.height + frame.stride - 1) / frame.stride;
  vkCmdDispatch(cmd, (columns + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE,
                (rows + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE, 1);
}

fg::ImageHandle VirShadows::add_resolve(const ShadowFrame& shadow_frame, fg::ImageHandle depth,
                                        const ShadowMapSet& maps) {
  fg::FrameGraph& graph = shadow_frame.graph;
  const uint32_t width = shadow_frame.width, height = shadow_frame.height;
  const VirSettings& vir = shadow_frame.packet.area.settings.vir;
  ResolveFrame frame;
  frame.slot = &shadow_frame.slot;
  frame.view_count = shadow_frame.packet.area.views.size();
  frame.blend_spread = vir.resolve_blend_spread;
  frame.same_surface = vir.resolve_same_surface;
  frame.stride = points::resolve_stride(vir, height);
  frame.width = width;
  frame.height = height;
  const ResolvePipelines& forms = resolve_pipelines(frame.stride, maps.raster_depth.valid());
  using Resolve = ResolveResources;
  // Every form reads the camera's depth and the maps.
  auto read_maps = [&](PassBuilder& b, Resolve& d) {
    d.depth = b.read(depth, Use::SampledRead, Stage::Compute);
    d.maps = b.read(maps.maps, Use::SampledRead, Stage::Compute);
    if (maps.raster_depth.valid()) d.raster_depth = b.read(maps.raster_depth, Use::SampledRead, Stage::Compute);
  };
  auto recorder = [this, frame](VkPipeline pipeline, ResolveDispatch dispatch) {
    return [this, frame, pipeline, dispatch](const Resolve& d, PassContext& pass_ctx) {
      record_resolve(d, frame, fg_vulkan::VkPass(pass_ctx), pipeline, dispatch);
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
      recorder(forms.trace, ResolveDispatch::Grid));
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
      recorder(forms.fill, ResolveDispatch::Cells));
  const Resolve& edges = graph.add_pass<Resolve>(
      "shadow_resolve_edges",
      [&](PassBuilder& b, Resolve& d) {
        read_maps(b, d);
        d.visibility = b.write(fill.visibility, Use::StorageWrite, Stage::Compute);
        b.read(fill.count, Use::IndirectBuffer, Stage::DrawIndirect);
        d.count = b.read(fill.count, Use::StorageRead, Stage::Compute);
        d.edges = b.read(fill.edges, Use::StorageRead, Stage::Compute);
      },
      recorder(forms.edges, ResolveDispatch::Edges));
  return edges.visibility;
}


}  // namespace penumbra::render
