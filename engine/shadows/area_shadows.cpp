#include "shadows/area_shadows.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "gpu/debug_label.h"
#include "gpu/memory.h"
#include "shadows/area_shadows_detail.h"
#include "shadows/mvr_shadows.h"
#include "shadows/pcss_shadows.h"
#include "shadows/raster_maps.h"
#include "shadows/vir_shadows.h"

namespace penumbra::render {

using namespace detail;

Result<std::unique_ptr<AreaShadows>> AreaShadows::create(Device& device, VkPipelineLayout draw_layout,
                                                         const DescriptorLayout& draw_descriptors,
                                                         uint32_t frames_in_flight) {
  std::unique_ptr<AreaShadows> shadows(new AreaShadows(device));
  auto raster_maps = RasterMaps::create(device, draw_layout, draw_descriptors);
  if (!raster_maps) return raster_maps.error();
  shadows->raster_maps_ = std::move(raster_maps).value();
  auto raster_resolve = RasterResolve::create(device);
  if (!raster_resolve) return raster_resolve.error();
  shadows->raster_resolve_ = std::make_unique<RasterResolve>(raster_resolve.value());
  auto mvr = MvrShadows::create(device, *shadows->raster_maps_, *shadows->raster_resolve_);
  if (!mvr) return mvr.error();
  shadows->mvr_ = std::move(mvr).value();
  auto pcss = PcssShadows::create(device, *shadows->raster_maps_, *shadows->raster_resolve_);
  if (!pcss) return pcss.error();
  shadows->pcss_ = std::move(pcss).value();
  auto vir = VirShadows::create(device, *shadows->raster_maps_, frames_in_flight);
  if (!vir) return vir.error();
  shadows->vir_ = std::move(vir).value();
  shadows->slots_.resize(frames_in_flight);
  return shadows;
}

AreaShadows::AreaShadows(Device& device) : device_(device) {}

AreaShadows::~AreaShadows() {
  vkDeviceWaitIdle(device_.device);
  for (Slot& slot : slots_) {
    release_layer_views(slot);
  }
  vir_.reset();
  pcss_.reset();
  mvr_.reset();
  if (raster_resolve_) raster_resolve_->destroy(device_);
  raster_maps_.reset();
}

AreaShadowTechnique& AreaShadows::technique(ShadowTechnique technique) const {
  switch (technique) {
    case ShadowTechnique::Pcss: return *pcss_;
    case ShadowTechnique::Vir: return *vir_;
    default: return *mvr_;  // MVR's three forms, and Off (its passes culled)
  }
}

points::VirPoints& AreaShadows::vir() { return vir_->points(); }
const HybridPlan& AreaShadows::hybrid_plan() const { return vir_->hybrid_plan(); }
Status AreaShadows::check_settings(const ShadowSettings& settings) const {
  const uint32_t views = effective_view_count(settings);
  if (Status fits = technique(settings.technique).check(settings); !fits) return fits;
  // The resolves read the views from a uniform buffer (resolve_common.glsl).
  const uint64_t view_bytes = uint64_t{views} * sizeof(shader::ShadowView);
  if (views > PENUMBRA_MAX_LIGHT_VIEWS || view_bytes > device_.limits.maxUniformBufferRange)
    return Error{"shadow settings: " + std::to_string(views) + " light-sample views, but the resolve reads at most " +
                 std::to_string(std::min<uint64_t>(PENUMBRA_MAX_LIGHT_VIEWS, device_.limits.maxUniformBufferRange /
                                                                                  sizeof(shader::ShadowView))) +
                 " on this device (its uniform buffer holds " + std::to_string(device_.limits.maxUniformBufferRange) +
                 " bytes, " + std::to_string(sizeof(shader::ShadowView)) + " a view)"};
  const bool vir = settings.technique == ShadowTechnique::Vir;
  // The frame's V maps and, for VIR, the kept static maps and the hybrid's
  // raster depth maps beside them: refused before an allocation fails.
  const uint64_t map_bytes = uint64_t{views} * settings.resolution * settings.resolution * 4 * (vir ? 3 : 1);
  if (const uint64_t heap = largest_device_local_heap(device_); heap && map_bytes > heap)
    return Error{"shadow settings: " + std::to_string(views) + " maps of " + std::to_string(settings.resolution) +
                 "^2 need about " + std::to_string(map_bytes >> 20) + " MiB, more than the device's largest memory heap (" +
                 std::to_string(heap >> 20) + " MiB)"};
  ImageCreateInfo info;
  info.format = vir ? VK_FORMAT_R32_UINT : kShadowFormat;
  info.extent = {settings.resolution, settings.resolution};
  info.layers = views;
  info.usage = vir ? VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT
                   : VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  info.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  return check_image_limits(device_, info);
}

void AreaShadows::release_layer_views(Slot& slot) {
  for (VkImageView view : slot.layer_views) vkDestroyImageView(device_.device, view, nullptr);
  slot.layer_views.clear();
}

void AreaShadows::write_views(Slot& slot, const FramePacket& packet, fg_vulkan::FrameResources& frame_resources) {
  const AreaShadowPacket& area = packet.area;
  const VkDeviceSize view_bytes = std::max<size_t>(area.views.size(), 1) * sizeof(shader::ShadowView);
  const fg_vulkan::UploadSpan span = frame_resources.allocate(view_bytes);
  std::memcpy(span.mapped, area.views.data(), area.views.size() * sizeof(shader::ShadowView));
  slot.views = span.range();
}

shader::ResolveUniforms AreaShadows::common_uniforms(const FramePacket& packet, uint32_t width, uint32_t height) const {
  const AreaShadowPacket& area = packet.area;
  const ShadowSettings& s = area.settings;
  shader::ResolveUniforms u{};
  // Inverted in double; the camera-relative matrix has no large entries to lose.
  u.inverse_camera_view_proj = glm::mat4(glm::inverse(glm::dmat4(packet.uniforms.camera_view_proj)));
  u.camera_position = packet.uniforms.camera_position;
  u.counts = glm::vec4(static_cast<float>(area.views.size()), static_cast<float>(s.resolution),
                       static_cast<float>(width), static_cast<float>(height));
  // Splatted depth has no rasterizer bias; VIR has its own pair.
  const bool vir = area.technique == ShadowTechnique::Vir;
  u.bias = glm::vec4(vir ? s.vir.normal_offset_texels : s.normal_offset_texels, vir ? s.vir.depth_bias : s.depth_bias,
                     s.pcf ? 1.0f : 0.0f, vir ? s.vir.slope_bias_texels : 0.0f);
  return u;
}

ShadowPoints AreaShadows::add_points(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot_index,
                                     fg_vulkan::FrameResources& frame_resources, const SceneInputs& scene,
                                     uint32_t width, uint32_t height, const DrawScene& draw,
                                     std::span<const points::TriangleDraw> triangles) {
  PENUMBRA_ASSERT(!packet.area.views.empty(), "AreaShadows::add_points: no light-sample views");
  Slot& slot = slots_.at(slot_index);
  // The slot's previous frame has finished: its layer views can go; its
  // descriptors and uniforms are the backend's, recycled with the slot.
  slot.resources = &frame_resources;
  slot.resolve = frame_resources.allocate(sizeof(shader::ResolveUniforms));
  release_layer_views(slot);
  write_views(slot, packet, frame_resources);
  uniforms_ = common_uniforms(packet, width, height);
  points_added_ = true;
  ShadowMapsFrame frame{{graph, packet, slot, slot_index, width, height}, scene, draw, triangles, uniforms_};
  return technique(packet.area.technique).add_points(frame);
}

ShadowMapSet AreaShadows::add_maps(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot_index,
                                   const SceneInputs& scene, uint32_t width, uint32_t height, const DrawScene& draw,
                                   std::span<const points::TriangleDraw> triangles, const ShadowPoints& points) {
  PENUMBRA_ASSERT(points_added_, "AreaShadows::add_maps: add_points first, in the same frame");
  points_added_ = false;
  Slot& slot = slots_.at(slot_index);
  ShadowMapsFrame frame{{graph, packet, slot, slot_index, width, height}, scene, draw, triangles, uniforms_};
  const ShadowMapSet maps = technique(packet.area.technique).add_maps(frame, points);
  std::memcpy(slot.resolve.mapped, &uniforms_, sizeof(uniforms_));  // host-written before submission
  set_debug_sources(packet, maps);
  return maps;
}

fg::ImageHandle AreaShadows::add_resolve(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                         fg::ImageHandle depth, const ShadowMapSet& maps, uint32_t width,
                                         uint32_t height) {
  const ShadowFrame frame{graph, packet, slots_.at(slot), slot, width, height};
  return technique(packet.area.technique).add_resolve(frame, depth, maps);
}

void AreaShadows::set_debug_sources(const FramePacket& packet, const ShadowMapSet& maps) {
  debug_sources_ = {};
  debug_sources_.maps = maps.whole;
  debug_sources_.splatted = maps.splatted;
  debug_sources_.sampling_view = maps.sampling_view;
  debug_sources_.map_resolution = packet.area.settings.resolution;
  debug_sources_.map_layers = static_cast<uint32_t>(packet.area.views.size());
  for (const shader::ShadowView& view : packet.area.views) debug_sources_.planes.emplace_back(view.range.x, view.range.y);
}

}  // namespace penumbra::render
