// The Renderer's passes, one method per Render-phase system
// (frame/render_systems.h). Each pass declares exactly what it touches; the
// graph derives the barriers and culls the shadow map when shading does not
// sample it.
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/descriptors.h"
#include "render/renderer.h"
#include "render/sky.h"

namespace penumbra::render {

SceneInputs read_scene(fg::PassBuilder& builder, const SceneInputs& in, fg::Stage uniform_stages) {
  using fg::Use;
  SceneInputs read{builder.read(in.vertices, Use::VertexBuffer), builder.read(in.indices, Use::IndexBuffer),
                   builder.read(in.uniforms, Use::UniformBuffer, uniform_stages), {}};
  for (fg::BufferHandle skinned : in.skinned) read.skinned.push_back(builder.read(skinned, Use::VertexBuffer));
  return read;
}

std::vector<VkBuffer> skinned_buffers(const SceneInputs& scene, const fg_vulkan::VkPass& ctx) {
  std::vector<VkBuffer> buffers;
  for (fg::BufferHandle h : scene.skinned) buffers.push_back(ctx.buffer(h).buffer);
  return buffers;
}

namespace {

using fg::ImageHandle;
using fg::BufferHandle;
using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::physical_handle;
using fg_vulkan::VulkanBackend;

void set_viewport(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

VkRenderingAttachmentInfo depth_attachment(const Image& image, bool clear) {
  VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  info.imageView = image.view;
  info.imageLayout = clear ? VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
  info.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  // A read-only depth attachment stores nothing (STORE_OP_NONE), so the pass
  // really is a reader and the graph's "read" declaration is true.
  info.storeOp = clear ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_NONE;
  info.clearValue.depthStencil = {1.0f, 0};
  return info;
}

void begin_rendering(VkCommandBuffer cmd, uint32_t width, uint32_t height, const VkRenderingAttachmentInfo* color,
                     const VkRenderingAttachmentInfo* depth) {
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, {width, height}};
  info.layerCount = 1;
  info.colorAttachmentCount = color ? 1 : 0;
  info.pColorAttachments = color;
  info.pDepthAttachment = depth;
  vkCmdBeginRendering(cmd, &info);
  set_viewport(cmd, width, height);
}

}  // namespace

// The overlay pass: the callback draws over `target` as a colour attachment
// (loading what is there); returns the version it leaves, for the sink.
ImageHandle add_overlay_pass(fg::FrameGraph& graph, ImageHandle target, const OverlayRecorder& overlay) {
  struct OverlayPass { ImageHandle target; };
  const OverlayPass& pass = graph.add_pass<OverlayPass>(
      "overlay", [&](PassBuilder& b, OverlayPass& d) { d.target = b.write(target, Use::ColorAttachment); },
      // A copy, so the pass does not depend on how long the caller keeps its FrameOutput.
      [overlay](const OverlayPass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        overlay(ctx.cmd(), ctx.image(d.target));
      });
  return pass.target;
}


void Renderer::draw_meshes(VkCommandBuffer cmd, VkPipelineLayout layout, const FramePacket& packet,
                           std::span<const VkBuffer> skinned, glm::uvec4 draw_params, uint32_t instances,
                           const DrawSubset& subset) const {
  const VkDeviceSize offset = 0;
  // Model matrices relative to the camera (see FramePacket), formed in double.
  const glm::dmat4 to_relative = glm::translate(glm::dmat4(1.0), -glm::dvec3(packet.world.camera_position));
  VkBuffer bound = vertices_.buffer;
  vkCmdBindVertexBuffers(cmd, 0, 1, &bound, &offset);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
  for (size_t i = 0; i < packet.draws.size(); ++i) {
    const DrawItem& draw = packet.draws[i];
    if (!subset.only.empty() && subset.only[i] == 0) continue;
    const MeshRange& mesh = meshes_.at(draw.mesh);
    const VkBuffer source =
        draw.skinned_vertices < 0 ? vertices_.buffer : skinned[static_cast<size_t>(draw.skinned_vertices)];
    if (source != bound) {
      bound = source;
      vkCmdBindVertexBuffers(cmd, 0, 1, &bound, &offset);
    }
    shader::DrawPushConstants push{glm::mat4(to_relative * glm::dmat4(draw.model)), draw.base_color, draw_params};
    vkCmdPushConstants(cmd, layout, kDrawPushStages, 0, sizeof(push), &push);
    if (subset.outlines) {
      uint32_t level =
          subset.outline_views ? points::choose_outline(mesh.outlines, draw.model, bounds_centre(draw.world_bounds),
                                                        bounds_half_extent(draw.world_bounds), *subset.outline_views)
                               : 0;
      vkCmdDrawIndexed(cmd, 3 * mesh.outlines.triangles[level], instances, mesh.outline_first[level],
                       mesh.vertex_offset, 0);
    } else
      vkCmdDrawIndexed(cmd, mesh.index_count, instances, mesh.first_index, mesh.vertex_offset, 0);
  }
}

SceneInputs Renderer::begin_frame(fg::FrameGraph& graph, const FramePacket& packet, fg_vulkan::FrameResources& frame,
                                  std::span<const fg::BufferHandle> skinned_vertices) {
  frame_uniforms_ = frame.upload(&packet.uniforms, sizeof(packet.uniforms));
  frame_arena_ = frame.descriptors();
  for (const DrawItem& draw : packet.draws)
    PENUMBRA_ASSERT(draw.skinned_vertices < static_cast<int32_t>(skinned_vertices.size()),
                    "Renderer::begin_frame: a draw names skinned mesh " + std::to_string(draw.skinned_vertices) +
                        " but only " + std::to_string(skinned_vertices.size()) + " skinned buffers were given");
  // Persistent inputs: uploaded once (vertex/index) or written by the host
  // before submission (uniforms), so they start in a read state.
  const fg::ResourceState vertex_state = fg::ResourceState::of(Use::VertexBuffer);
  const fg::ResourceState index_state = fg::ResourceState::of(Use::IndexBuffer);
  return SceneInputs{
      graph.import_buffer("mesh_vertices", {vertices_.size}, physical_handle(vertices_), vertex_state, vertex_state),
      graph.import_buffer("mesh_indices", {indices_.size}, physical_handle(indices_), index_state, index_state),
      graph.import_buffer("frame_uniforms", {sizeof(shader::FrameUniforms)}, physical_handle(*frame_uniforms_.buffer),
                          fg::ResourceState::undefined()),
      {skinned_vertices.begin(), skinned_vertices.end()}};
}

ImageHandle Renderer::add_depth_prepass(fg::FrameGraph& graph, const FramePacket& packet, const SceneInputs& scene,
                                        uint32_t width, uint32_t height) {
  struct DepthPass { SceneInputs scene; ImageHandle depth; };
  const fg_vulkan::UploadSpan uniforms = frame_uniforms_;
  DescriptorArena* arena = frame_arena_;
  const DepthPass& depth_pass = graph.add_pass<DepthPass>(
      "depth_prepass",
      [&](PassBuilder& b, DepthPass& d) {
        d.scene = read_scene(b, scene, Stage::Vertex);
        d.depth = b.write(b.create_image("depth", {width, height, 1, fg::Format::D32F}), Use::DepthAttachmentWrite);
      },
      [this, &packet, uniforms, width, height, arena](const DepthPass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const VkRenderingAttachmentInfo depth = depth_attachment(ctx.image(d.depth), true);
        begin_rendering(cmd, width, height, nullptr, &depth);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.depth);
        const DescriptorWrite ubo = buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *uniforms.buffer, uniforms.offset,
                                                     uniforms.size);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.layout, 0, descriptors_,
                         std::span(&ubo, 1), arena);
        draw_meshes(cmd, pipelines_.layout, packet, skinned_buffers(d.scene, ctx), glm::uvec4(0u), 1);
        vkCmdEndRendering(cmd);
      });
  return depth_pass.depth;
}

ShadowCasters Renderer::shadow_casters(const FramePacket& packet) const {
  ShadowCasters casters;
  casters.draw = [this, &packet](VkCommandBuffer cmd, VkPipelineLayout layout, std::span<const VkBuffer> skinned,
                                 glm::uvec4 params, uint32_t instances, const DrawSubset& subset) {
    draw_meshes(cmd, layout, packet, skinned, params, instances, subset);
  };
  if (packet.area.technique != ShadowTechnique::Vir) return casters;
  for (size_t i = 0; i < packet.draws.size(); ++i) {
    const DrawItem& item = packet.draws[i];
    const MeshRange& mesh = meshes_.at(item.mesh);
    points::TriangleDraw t{mesh.first_index, mesh.index_count, mesh.vertex_offset, mesh.vertex_count,
                           item.skinned_vertices, item.model, item.mesh};
    t.draw_item = static_cast<uint32_t>(i);
    t.character = item.character;
    t.outlines = mesh.outlines;
    t.axis_areas = mesh.axis_areas;
    t.centre = bounds_centre(item.world_bounds);
    t.half_extent = bounds_half_extent(item.world_bounds);
    casters.triangles.push_back(t);
  }
  return casters;
}

// The directional light's hard shadow map exists in the graph whether or not
// the light casts a shadow; when nothing samples it, the graph culls the pass
// (and says so). Area lights make their own (shadows/area_shadows.h).
ImageHandle Renderer::add_directional_shadow(fg::FrameGraph& graph, const FramePacket& packet,
                                             const SceneInputs& scene) {
  struct ShadowPass { SceneInputs scene; ImageHandle shadow; };
  const uint32_t shadow_res = packet.shadow_resolution;
  const fg_vulkan::UploadSpan uniforms = frame_uniforms_;
  DescriptorArena* arena = frame_arena_;
  const ShadowPass& shadow_pass = graph.add_pass<ShadowPass>(
      "shadow_map",
      [&](PassBuilder& b, ShadowPass& d) {
        d.scene = read_scene(b, scene, Stage::Vertex);
        d.shadow = b.write(b.create_image("shadow_map", {shadow_res, shadow_res, 1, fg::Format::D32F}),
                           Use::DepthAttachmentWrite);
      },
      [this, &packet, uniforms, shadow_res, arena](const ShadowPass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const VkRenderingAttachmentInfo depth = depth_attachment(ctx.image(d.shadow), true);
        begin_rendering(cmd, shadow_res, shadow_res, nullptr, &depth);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.shadow);
        vkCmdSetDepthBias(cmd, 1.25f, 0.0f, 1.75f);  // constant and slope bias against acne
        const DescriptorWrite ubo = buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *uniforms.buffer, uniforms.offset,
                                                     uniforms.size);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.layout, 0, descriptors_,
                         std::span(&ubo, 1), arena);
        draw_meshes(cmd, pipelines_.layout, packet, skinned_buffers(d.scene, ctx), glm::uvec4(1u, 0u, 0u, 0u), 1);
        vkCmdEndRendering(cmd);
      });
  return shadow_pass.shadow;
}

ImageHandle Renderer::add_shade(fg::FrameGraph& graph, const FramePacket& packet, const SceneInputs& scene,
                                ImageHandle depth, ImageHandle hard_shadow, ImageHandle visibility, uint32_t width,
                                uint32_t height) {
  struct ShadePass { SceneInputs scene; ImageHandle depth, shadow, visibility, color; };
  const fg_vulkan::UploadSpan uniforms = frame_uniforms_;
  DescriptorArena* arena = frame_arena_;
  const ShadePass& shade_pass = graph.add_pass<ShadePass>(
      "shade",
      [&](PassBuilder& b, ShadePass& d) {
        d.scene = read_scene(b, scene, Stage::Vertex | Stage::Fragment);
        d.depth = b.read(depth, Use::DepthAttachmentRead);
        if (hard_shadow.valid()) d.shadow = b.read(hard_shadow, Use::SampledRead, Stage::Fragment);
        if (visibility.valid()) d.visibility = b.read(visibility, Use::SampledRead, Stage::Fragment);
        d.color = b.write(b.create_image("color", {width, height, 1, fg::Format::RGBA8Unorm}), Use::ColorAttachment);
      },
      [this, &packet, uniforms, width, height, arena](const ShadePass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = ctx.image(d.color).view;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.clearValue.color = {{kSkyColor[0], kSkyColor[1], kSkyColor[2], kSkyColor[3]}};
        const VkRenderingAttachmentInfo depth_read = depth_attachment(ctx.image(d.depth), false);
        begin_rendering(cmd, width, height, &color, &depth_read);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          d.visibility.valid() ? pipelines_.shade_visibility
                          : d.shadow.valid()   ? pipelines_.shade_shadowed
                                               : pipelines_.shade_unshadowed);
        std::vector<DescriptorWrite> writes = {
            buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *uniforms.buffer, uniforms.offset,
                                                     uniforms.size)};
        if (d.shadow.valid())
          writes.push_back(image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                            ctx.image(d.shadow).view,
                                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, shadow_sampler_));
        if (d.visibility.valid())
          writes.push_back(image_descriptor(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                            ctx.image(d.visibility).view,
                                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, visibility_sampler_));
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.layout, 0, descriptors_, writes,
                         arena);
        draw_meshes(cmd, pipelines_.layout, packet, skinned_buffers(d.scene, ctx), glm::uvec4(0u), 1);
        vkCmdEndRendering(cmd);
      });
  return shade_pass.color;
}

// The debug view replaces the shaded image (the demo's F2 to F5).
ImageHandle Renderer::add_debug_view(fg::FrameGraph& graph, const DebugSources& sources, ImageHandle shaded,
                                     uint32_t width, uint32_t height) {
  if (debug_view_ == DebugView::Shaded) return shaded;
  return debug_view_pass_.add_pass(graph, debug_view_, debug_layer_, sources, shaded, width, height, frame_arena_);
}

ImageHandle Renderer::add_present_blit(fg::FrameGraph& graph, ImageHandle color, const Image& target,
                                       uint32_t width, uint32_t height) {
  ImageHandle swapchain = graph.import_image(
      "swapchain", {target.extent.width, target.extent.height, 1, fg::Format::BGRA8Unorm}, physical_handle(target),
      // Acquired this frame: contents undefined, the acquire semaphore is waited at the transfer stage.
      fg::ResourceState::undefined(Stage::Transfer));
  struct Blit { ImageHandle color, target; };
  const Blit& blit = graph.add_pass<Blit>(
      "present_blit",
      [&](PassBuilder& b, Blit& d) {
        d.color = b.read(color, Use::TransferSrc);
        d.target = b.write(swapchain, Use::TransferDst);
      },
      [width, height](const Blit& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Image& dst = ctx.image(d.target);
        VkImageBlit2 region{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
        region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.srcOffsets[1] = {static_cast<int32_t>(width), static_cast<int32_t>(height), 1};
        region.dstOffsets[1] = {static_cast<int32_t>(dst.extent.width), static_cast<int32_t>(dst.extent.height), 1};
        VkBlitImageInfo2 info{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
        info.srcImage = ctx.image(d.color).image;
        info.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        info.dstImage = dst.image;
        info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        info.regionCount = 1;
        info.pRegions = &region;
        info.filter = VK_FILTER_LINEAR;
        vkCmdBlitImage2(cmd, &info);
      });
  return blit.target;
}


}  // namespace penumbra::render
