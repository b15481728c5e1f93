#include "shadows/raster_maps.h"

#include <array>
#include <string>

#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "points/hybrid/raster_or_points.h"
#include "render/depth_rendering.h"
#include "render/mesh_shapes.h"
#include "shadows/area_shadows_detail.h"
#include "shadows/hybrid_raster.h"

namespace penumbra::render {

using namespace detail;

Result<std::unique_ptr<RasterMaps>> RasterMaps::create(Device& device, VkPipelineLayout draw_layout,
                                                       const DescriptorLayout& draw_descriptors) {
  std::unique_ptr<RasterMaps> maps(new RasterMaps(device, draw_layout, draw_descriptors));
  if (Status status = maps->create_pipelines(); !status) return status.error();
  return maps;
}

RasterMaps::~RasterMaps() {
  for (VkPipeline p : {serial_, layered_}) vkDestroyPipeline(device_.device, p, nullptr);
  for (VkPipeline p : multiview_) vkDestroyPipeline(device_.device, p, nullptr);
  if (multiview_vert_) vkDestroyShaderModule(device_.device, multiview_vert_, nullptr);
}

Status RasterMaps::create_pipelines() {
  auto view_vert = load_shader(device_, "shadow_view.vert");
  auto layered_vert = load_shader(device_, "shadow_layered.vert");
  auto layered_geom = load_shader(device_, "shadow_layered.geom");
  for (auto* s : {&view_vert, &layered_vert, &layered_geom})
    if (!s->ok()) return s->error();
  GraphicsPipelineInfo serial;
  serial.vertex = view_vert.value();
  serial.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  serial.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
  serial.cull_mode = VK_CULL_MODE_NONE;  // thin occluders are single sheets
  serial.depth_test = serial.depth_write = true;
  serial.depth_bias = true;
  serial.depth_format = kShadowFormat;
  serial_ = create_graphics_pipeline(device_, draw_layout_, serial);
  name_object(device_, serial_, "mvr_shadow_maps");
  if (device_.features.core.geometryShader) {
    GraphicsPipelineInfo layered = serial;
    layered.vertex = layered_vert.value();
    layered.geometry = layered_geom.value();
    layered_ = create_graphics_pipeline(device_, draw_layout_, layered);
    name_object(device_, layered_, "mvr_layered");
  }
  for (auto* s : {&view_vert, &layered_vert, &layered_geom}) vkDestroyShaderModule(device_.device, s->value(), nullptr);
  if (device_.features.vulkan11.multiview) {
    auto multiview_vert = load_shader(device_, "shadow_multiview.vert");
    if (!multiview_vert) return multiview_vert.error();
    multiview_vert_ = multiview_vert.value();
  }
  return Ok{};
}

VkPipeline RasterMaps::multiview_pipeline(uint32_t views) {
  if (multiview_.size() <= views) multiview_.resize(views + 1, VK_NULL_HANDLE);
  if (multiview_[views]) return multiview_[views];
  GraphicsPipelineInfo info;
  info.vertex = multiview_vert_;
  info.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  info.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
  info.cull_mode = VK_CULL_MODE_NONE;
  info.depth_test = info.depth_write = true;
  info.depth_bias = true;
  info.depth_format = kShadowFormat;
  info.view_mask = views >= 32 ? ~0u : (1u << views) - 1u;
  multiview_[views] = create_graphics_pipeline(device_, draw_layout_, info);
  name_object(device_, multiview_[views], "mvr_multiview");
  return multiview_[views];
}

Status RasterMaps::check(ShadowTechnique technique, uint32_t views) const {
  if (technique == ShadowTechnique::MvrLayered && layered_ == VK_NULL_HANDLE)
    return Error{"shadow technique mvr_layered needs geometry shaders, which this device does not have"};
  if (technique != ShadowTechnique::MvrMultiview) return Ok{};
  if (multiview_vert_ == VK_NULL_HANDLE)
    return Error{"shadow technique mvr_multiview needs multiview, which this device does not have"};
  if (views > device_.limits.maxMultiviewViewCount)
    return Error{"shadow technique mvr_multiview: " + std::to_string(views) + " views, but this device renders at most " +
                 std::to_string(device_.limits.maxMultiviewViewCount) + " in one multiview pass (use mvr or mvr_layered)"};
  return Ok{};
}

fg::ImageHandle RasterMaps::add_maps(ShadowMapsFrame& frame) {
  const AreaShadowPacket& area = frame.packet.area;
  const auto views = static_cast<uint32_t>(area.views.size());
  const uint32_t resolution = area.settings.resolution;
  const bool layered = area.technique == ShadowTechnique::MvrLayered;
  const bool multiview = area.technique == ShadowTechnique::MvrMultiview;
  PENUMBRA_ASSERT(!layered || layered_ != VK_NULL_HANDLE, "RasterMaps: mvr_layered without geometry shaders (check says so)");
  PENUMBRA_ASSERT(!multiview || views <= device_.limits.maxMultiviewViewCount,
                  "RasterMaps: more views than one multiview pass holds (check says so)");
  const char* name = area.technique == ShadowTechnique::Pcss ? "pcss_shadow_map"
                     : layered                               ? "mvr_layered"
                     : multiview                             ? "mvr_multiview"
                                                             : "mvr_shadow_maps";
  const VkPipeline pipeline = multiview ? multiview_pipeline(views) : layered ? layered_ : serial_;
  struct MapPass { SceneInputs scene; fg::ImageHandle maps; };
  ShadowSlotBuffers* slot = &frame.slot;
  const ShadowSettings settings = area.settings;
  // mvr_outline draws the outline levels the hybrid would (the same views pick them).
  const points::HybridViews outline_views =
      settings.vir.outline_levels ? hybrid_views_of(area.views, glm::dvec3(frame.packet.world.camera_position),
                                                    resolution, settings.vir.outline_texels)
                                  : points::HybridViews{};
  const MapPass& pass = frame.graph.add_pass<MapPass>(
      name,
      [&](PassBuilder& b, MapPass& d) {
        d.scene = read_scene(b, frame.scene, Stage::Vertex);
        fg::ImageDesc desc{resolution, resolution, views, fg::Format::D32F};
        desc.array_view = true;  // the resolve indexes layers, also when there is one
        d.maps = b.write(b.create_image("shadow_maps", desc), Use::DepthAttachmentWrite);
      },
      [this, slot, settings, views, resolution, layered, multiview, pipeline, draw = frame.draw,
       outline_views](const MapPass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Image& maps = ctx.image(d.maps);
        const std::vector<VkBuffer> skinned = skinned_buffers(d.scene, ctx);
        const DrawSubset subset{{}, settings.mvr_outlines, &outline_views};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdSetDepthBias(cmd, settings.raster_constant_bias, 0.0f, settings.slope_bias);
        const DescriptorWrite write = buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slot->views);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_layout_, 0, draw_descriptors_,
                         std::span(&write, 1), slot->arena());
        if (multiview || layered) {
          // One render pass: each draw broadcast to views 0..V-1 by the
          // driver (multiview), or instance v of each draw to layer v.
          begin_depth_rendering(cmd, maps.view, resolution, views, multiview ? (1u << views) - 1u : 0u);
          draw(cmd, draw_layout_, skinned, glm::uvec4(0u), multiview ? 1 : views, subset);
          vkCmdEndRendering(cmd);
          return;
        }
        // MVR as the baseline defines it: one depth-only render pass per view.
        for (uint32_t v = 0; v < views; ++v) {
          // (The pool may hand out another image next frame, so layer views
          // live for one frame; they are cheap beside the pass.)
          slot->layer_views.push_back(create_layer_view(device_, maps, v));
          begin_depth_rendering(cmd, slot->layer_views.back(), resolution, 1);
          draw(cmd, draw_layout_, skinned, glm::uvec4(0u, v, 0u, 0u), 1, subset);
          vkCmdEndRendering(cmd);
        }
      });
  return pass.maps;
}

void RasterMaps::record_view(VkCommandBuffer cmd, const ShadowSlotBuffers& slot, VkImageView target,
                             uint32_t resolution, const DrawScene& draw, std::span<const VkBuffer> skinned) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, serial_);
  vkCmdSetDepthBias(cmd, 0.0f, 0.0f, 0.0f);
  const DescriptorWrite write = buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slot.views);
  bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_layout_, 0, draw_descriptors_,
                   std::span(&write, 1), slot.arena());
  begin_depth_rendering(cmd, target, resolution, 1);
  draw(cmd, draw_layout_, skinned, glm::uvec4(0u), 1, {});
  vkCmdEndRendering(cmd);
}

Result<RasterResolve> RasterResolve::create(Device& device) {
  RasterResolve resolve;
  resolve.device_ = &device;
  // MVR's and PCSS's resolve share one layout (0-5, resolve_common.glsl; 5
  // is PCSS's blocker search), as the shaders declare it.
  const std::string shaders[] = {"resolve_mvr.comp", "resolve_pcss.comp"};
  auto descriptors = create_reflected_layout(device, shaders);
  if (!descriptors) return descriptors.error();
  resolve.descriptors_ = descriptors.value();
  resolve.layout_ = create_pipeline_layout(device, std::span(&resolve.descriptors_.layout, 1), {});
  resolve.nearest_ = create_sampler(device, VK_FILTER_NEAREST, false);
  return resolve;
}

void RasterResolve::destroy(Device& device) {
  if (nearest_) vkDestroySampler(device.device, nearest_, nullptr);
  if (layout_) vkDestroyPipelineLayout(device.device, layout_, nullptr);
  destroy_descriptor_layout(device, descriptors_);
  *this = {};
}

fg::ImageHandle RasterResolve::add_pass(const ShadowFrame& frame, fg::ImageHandle depth, fg::ImageHandle maps,
                                        VkPipeline pipeline, VkSampler compare) const {
  struct Resolve { fg::ImageHandle depth, maps, visibility; };
  const ShadowSlotBuffers* slot = &frame.slot;
  const size_t view_count = frame.packet.area.views.size();
  const uint32_t width = frame.width, height = frame.height;
  const Resolve& resolve = frame.graph.add_pass<Resolve>(
      "shadow_resolve",
      [&](PassBuilder& b, Resolve& d) {
        d.depth = b.read(depth, Use::SampledRead, Stage::Compute);
        d.maps = b.read(maps, Use::SampledRead, Stage::Compute);
        d.visibility = b.write(b.create_image("visibility", {width, height, 1, fg::Format::R32F}), Use::StorageWrite,
                               Stage::Compute);
      },
      [this, slot, view_count, pipeline, compare, width, height](const Resolve& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const VkImageView maps_view = ctx.image(d.maps).view;
        const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        const std::array<DescriptorWrite, 6> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view, read, nearest_),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maps_view, read, compare),
            views_descriptor(*device_, slot->views, view_count),
            buffer_descriptor(*device_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *slot->resolve.buffer,
                              slot->resolve.offset, slot->resolve.size),
            image_descriptor(4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.visibility).view, VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maps_view, read, nearest_)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        bind_descriptors(*device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, descriptors_, writes, slot->arena());
        vkCmdDispatch(cmd, (width + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE,
                      (height + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE, 1);
      });
  return resolve.visibility;
}

}  // namespace penumbra::render
