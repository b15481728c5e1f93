#include "shadows/area_shadows.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "gpu/vk_check.h"
#include "lights/poisson_disk.h"
#include "render/depth_rendering.h"
#include "render/mesh_shapes.h"
#include "render/readback_pass.h"
#include "shadows/area_shadows_detail.h"

namespace penumbra::render {

using namespace detail;

Result<std::unique_ptr<AreaShadows>> AreaShadows::create(Device& device, VkPipelineLayout draw_layout,
                                                         const DescriptorLayout& draw_descriptors,
                                                         uint32_t frames_in_flight) {
  std::unique_ptr<AreaShadows> shadows(new AreaShadows(device, draw_layout, draw_descriptors));
  if (Status status = shadows->create_pipelines(); !status) return status.error();
  auto vir = points::VirPoints::create(device, frames_in_flight);
  if (!vir) return vir.error();
  shadows->vir_ = std::move(vir.value());
  auto hybrid = HybridRaster::create(device, draw_layout, draw_descriptors);
  if (!hybrid) return hybrid.error();
  shadows->hybrid_ = std::move(hybrid.value());
  shadows->compare_linear_ = make_sampler(device, VK_FILTER_LINEAR, true);
  shadows->compare_nearest_ = make_sampler(device, VK_FILTER_NEAREST, true);
  shadows->nearest_ = make_sampler(device, VK_FILTER_NEAREST, false);
  for (uint32_t i = 0; i < frames_in_flight; ++i) {
    Slot slot;
    slot.resolve = create_buffer(device, sizeof(shader::ResolveUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    name_object(device, slot.resolve.buffer, "shadow_resolve_uniforms");
    shadows->slots_.push_back(slot);
    if (!device.extensions.push_descriptor) shadows->arenas_.push_back(create_descriptor_arena(device, 16));
  }
  return shadows;
}

AreaShadows::~AreaShadows() {
  vkDeviceWaitIdle(device_.device);
  for (Slot& slot : slots_) {
    release_layer_views(slot);
    if (slot.views.buffer) destroy_buffer(device_, slot.views);
    if (slot.maps_readback.buffer) destroy_buffer(device_, slot.maps_readback);
    if (slot.sampling_view_readback.buffer) destroy_buffer(device_, slot.sampling_view_readback);
    destroy_buffer(device_, slot.resolve);
  }
  for (DescriptorArena& arena : arenas_) destroy_descriptor_arena(device_, arena);
  for (VkSampler s : {compare_linear_, compare_nearest_, nearest_}) vkDestroySampler(device_.device, s, nullptr);
  vir_.reset();
  hybrid_.reset();
  vkDestroyPipeline(device_.device, sampling_view_, nullptr);
  vkDestroyPipelineLayout(device_.device, sampling_layout_, nullptr);
  destroy_descriptor_layout(device_, sampling_descriptors_);
  for (VkPipeline p : {serial_, layered_, resolve_mvr_}) vkDestroyPipeline(device_.device, p, nullptr);
  for (auto& [stride, forms] : resolve_vir_)
    for (VkPipeline p : {forms.trace, forms.fill, forms.edges}) vkDestroyPipeline(device_.device, p, nullptr);
  for (VkShaderModule m : {resolve_vir_shader_, resolve_vir_raster_shader_})
    if (m) vkDestroyShaderModule(device_.device, m, nullptr);
  for (auto& [counts, p] : resolve_pcss_) vkDestroyPipeline(device_.device, p, nullptr);
  if (resolve_pcss_shader_) vkDestroyShaderModule(device_.device, resolve_pcss_shader_, nullptr);
  for (VkPipeline p : multiview_) vkDestroyPipeline(device_.device, p, nullptr);
  if (multiview_vert_) vkDestroyShaderModule(device_.device, multiview_vert_, nullptr);
  vkDestroyPipelineLayout(device_.device, resolve_layout_, nullptr);
  destroy_descriptor_layout(device_, resolve_descriptors_);
  vkDestroyPipelineLayout(device_.device, vir_resolve_layout_, nullptr);
  destroy_descriptor_layout(device_, vir_resolve_descriptors_);
}

Status AreaShadows::create_pipelines() {
  auto view_vert = load_shader(device_, "shadow_view.vert");
  auto layered_vert = load_shader(device_, "shadow_layered.vert");
  auto layered_geom = load_shader(device_, "shadow_layered.geom");
  auto resolve_mvr = load_shader(device_, "resolve_mvr.comp");
  auto resolve_pcss = load_shader(device_, "resolve_pcss.comp");
  auto resolve_vir = load_shader(device_, "resolve_vir.comp");
  auto resolve_vir_raster = load_shader(device_, "resolve_vir_raster.comp");
  for (auto* s : {&view_vert, &layered_vert, &layered_geom, &resolve_mvr, &resolve_pcss, &resolve_vir,
                  &resolve_vir_raster})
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

  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  // The layouts as the shaders declare them (gpu/shader_reflection.h):
  // MVR's and PCSS's resolve share one (0-5, resolve_common.glsl; 5 is
  // PCSS's blocker search), VIR's three forms another (0-7).
  const std::string resolves[] = {"resolve_mvr.comp", "resolve_pcss.comp"};
  const std::string vir_resolves[] = {"resolve_vir.comp", "resolve_vir_raster.comp"};
  const std::string sampling[] = {"vir_sampling_view.comp"};
  auto resolve_descriptors = create_reflected_layout(device_, resolves);
  auto vir_resolve_descriptors = create_reflected_layout(device_, vir_resolves);
  auto sampling_descriptors = create_reflected_layout(device_, sampling);
  for (auto* d : {&resolve_descriptors, &vir_resolve_descriptors, &sampling_descriptors})
    if (!d->ok()) return d->error();
  resolve_descriptors_ = resolve_descriptors.value();
  resolve_layout_ = create_pipeline_layout(device_, std::span(&resolve_descriptors_.layout, 1), {});
  resolve_mvr_ = create_compute_pipeline(device_, resolve_layout_, resolve_mvr.value());
  name_object(device_, resolve_mvr_, "shadow_resolve_mvr");
  {
    vir_resolve_descriptors_ = vir_resolve_descriptors.value();
    const VkPushConstantRange push{compute, 0, sizeof(VirResolvePush)};
    vir_resolve_layout_ =
        create_pipeline_layout(device_, std::span(&vir_resolve_descriptors_.layout, 1), std::span(&push, 1));
  }
  {
    sampling_descriptors_ = sampling_descriptors.value();
    const VkPushConstantRange mode{compute, 0, sizeof(uint32_t)};
    sampling_layout_ = create_pipeline_layout(device_, std::span(&sampling_descriptors_.layout, 1), std::span(&mode, 1));
    auto shader = load_shader(device_, "vir_sampling_view.comp");
    if (!shader) return shader.error();
    sampling_view_ = create_compute_pipeline(device_, sampling_layout_, shader.value());
    vkDestroyShaderModule(device_.device, shader.value(), nullptr);
  }
  for (auto* s : {&view_vert, &layered_vert, &layered_geom, &resolve_mvr})
    vkDestroyShaderModule(device_.device, s->value(), nullptr);
  resolve_vir_shader_ = resolve_vir.value();  // specialized per stride on first use
  resolve_vir_raster_shader_ = resolve_vir_raster.value();
  resolve_pcss_shader_ = resolve_pcss.value();  // specialized per sample count on first use
  if (device_.features.vulkan11.multiview) {
    auto multiview_vert = load_shader(device_, "shadow_multiview.vert");
    if (!multiview_vert) return multiview_vert.error();
    multiview_vert_ = multiview_vert.value();
  }
  return Ok{};
}

VkPipeline AreaShadows::pcss_pipeline(uint32_t blocker_samples, uint32_t filter_samples) {
  VkPipeline& pipeline = resolve_pcss_[{blocker_samples, filter_samples}];
  if (pipeline) return pipeline;
  const std::array<uint32_t, 2> counts = {blocker_samples, filter_samples};
  const std::array<VkSpecializationMapEntry, 2> entries = {{{0, 0, sizeof(uint32_t)}, {1, sizeof(uint32_t), sizeof(uint32_t)}}};
  VkSpecializationInfo specialization{};
  specialization.mapEntryCount = static_cast<uint32_t>(entries.size());
  specialization.pMapEntries = entries.data();
  specialization.dataSize = sizeof(counts);
  specialization.pData = counts.data();
  pipeline = create_compute_pipeline(device_, resolve_layout_, resolve_pcss_shader_, &specialization);
  name_object(device_, pipeline, "shadow_resolve_pcss");
  return pipeline;
}

const AreaShadows::VirResolvePipelines& AreaShadows::vir_resolve_pipelines(uint32_t stride, bool raster_depth) {
  VirResolvePipelines& forms = resolve_vir_[{stride, raster_depth}];
  if (forms.trace) return forms;
  // resolve_vir.glsl's kForm (0 trace, 1 fill, 2 edges) and kStride.
  const std::array<std::pair<VkPipeline*, uint32_t>, 3> by_form = {
      {{&forms.trace, 0u}, {&forms.fill, 1u}, {&forms.edges, 2u}}};
  for (auto& [pipeline, form] : by_form) {
    const std::array<uint32_t, 2> constants = {form, stride};
    const std::array<VkSpecializationMapEntry, 2> entries = {
        {{0, 0, sizeof(uint32_t)}, {1, sizeof(uint32_t), sizeof(uint32_t)}}};
    const VkSpecializationInfo specialization{static_cast<uint32_t>(entries.size()), entries.data(), sizeof(constants),
                                              constants.data()};
    *pipeline = create_compute_pipeline(device_, vir_resolve_layout_,
                                        raster_depth ? resolve_vir_raster_shader_ : resolve_vir_shader_, &specialization);
    name_object(device_, *pipeline, "shadow_resolve_vir");
  }
  return forms;
}

VkPipeline AreaShadows::multiview_pipeline(uint32_t views) {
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

Status AreaShadows::check_settings(const ShadowSettings& settings) const {
  const uint32_t views = effective_view_count(settings);
  if ((settings.technique == ShadowTechnique::MvrLayered) && layered_ == VK_NULL_HANDLE)
    return Error{"shadow technique mvr_layered needs geometry shaders, which this device does not have"};
  if (settings.technique == ShadowTechnique::MvrMultiview) {
    if (multiview_vert_ == VK_NULL_HANDLE)
      return Error{"shadow technique mvr_multiview needs multiview, which this device does not have"};
    if (views > device_.limits.maxMultiviewViewCount)
      return Error{"shadow technique mvr_multiview: " + std::to_string(views) + " views, but this device renders at most " +
                   std::to_string(device_.limits.maxMultiviewViewCount) + " in one multiview pass (use mvr or mvr_layered)"};
  }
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
  if (vir)
    if (Status fits = vir_->check_settings(settings.vir); !fits) return fits;
  if (vir && settings.vir.hybrid)
    if (Status fits = HybridRaster::supported(device_, settings.vir.raster_depth_maps); !fits) return fits;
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

const std::vector<glm::vec2>& AreaShadows::disk(Disk& cache, uint32_t count, uint64_t seed) {
  if (cache.points.empty() || cache.count != count || cache.seed != seed) cache = {count, seed, lights::poisson_disk(count, seed)};
  return cache.points;
}

void AreaShadows::write_slot(uint32_t slot_index, const FramePacket& packet, uint32_t width, uint32_t height,
                             glm::vec4 raster_rect) {
  Slot& slot = slots_.at(slot_index);
  const AreaShadowPacket& area = packet.area;
  const VkDeviceSize view_bytes = std::max<size_t>(area.views.size(), 1) * sizeof(shader::ShadowView);
  if (!slot.views.buffer || slot.views.size < view_bytes) {
    if (slot.views.buffer) destroy_buffer(device_, slot.views);  // the slot's previous frame has finished
    slot.views = create_buffer(device_, view_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               true);
    name_object(device_, slot.views.buffer, "shadow_views");
  }
  std::memcpy(slot.views.mapped, area.views.data(), area.views.size() * sizeof(shader::ShadowView));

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
  const uint32_t blockers = std::clamp(s.pcss_blocker_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES});
  const uint32_t filters = std::clamp(s.pcss_filter_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES});
  u.pcss = glm::vec4(static_cast<float>(blockers), static_cast<float>(filters), equal_area_radius(area.shape), 0.0f);
  u.raster_rect = raster_rect;
  if (area.technique == ShadowTechnique::Pcss) {
    // Two independent disks, so blocker search and filter do not line up.
    const std::vector<glm::vec2>& blocker_disk = disk(blocker_disk_, blockers, s.seed);
    const std::vector<glm::vec2>& filter_disk = disk(filter_disk_, filters, s.seed + 1);
    for (uint32_t i = 0; i < PENUMBRA_MAX_POISSON_SAMPLES; ++i) {
      const glm::vec2 b = i < blockers ? blocker_disk[i] : glm::vec2(0.0f);
      const glm::vec2 f = i < filters ? filter_disk[i] : glm::vec2(0.0f);
      u.poisson[i] = glm::vec4(b, f);
    }
  }
  std::memcpy(slot.resolve.mapped, &u, sizeof(u));
}


AreaShadows::Maps AreaShadows::add_maps(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                        const SceneInputs& scene, uint32_t width, uint32_t height,
                                        const DrawScene& draw, std::span<const points::TriangleDraw> triangles,
                                        bool readback_maps) {
  PENUMBRA_ASSERT(!packet.area.views.empty(), "AreaShadows::add_maps: no light-sample views");
  PENUMBRA_ASSERT(packet.area.technique != ShadowTechnique::MvrLayered || layered_ != VK_NULL_HANDLE,
                  "AreaShadows::add_maps: mvr_layered without geometry shaders (check_settings says so)");
  PENUMBRA_ASSERT(packet.area.technique != ShadowTechnique::MvrMultiview ||
                      packet.area.views.size() <= device_.limits.maxMultiviewViewCount,
                  "AreaShadows::add_maps: more views than one multiview pass holds (check_settings says so)");
  // The slot's previous frame has finished: its descriptors and views can go.
  if (!arenas_.empty()) reset_descriptor_arena(device_, arenas_.at(slot));
  release_layer_views(slots_.at(slot));
  const bool vir = packet.area.technique == ShadowTechnique::Vir;
  const AreaShadowPacket& area = packet.area;
  const points::VirFrame frame{area.settings.vir, area.settings.resolution, area.shape, area.views,
                               glm::dvec3(packet.world.camera_position)};
  const HybridPlan* plan = vir ? &hybrid_->plan(frame, triangles, packet.draws.size(), &vir_->stats()) : nullptr;
  write_slot(slot, packet, width, height, plan ? plan->raster_rect : glm::vec4(0.0f));
  Maps out;
  out.vir = vir;
  points::VirPoints::Outputs vir_outputs;
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(slot);
  if (vir) {
    // The hybrid's raster meshes are drawn after the points (the atomic form
    // writes the same maps by atomic min: the order does not change a bit).
    // The atomic form draws into the points' maps, which must then be this
    // frame's copy of the kept static maps, not the kept maps themselves.
    const bool atomic_raster = plan->raster_meshes > 0 && !plan->depth_maps && !test_hooks.raster_into_kept_maps;
    vir_outputs = vir_->add_passes(graph, frame, slot, {scene.vertices, scene.indices, scene.skinned},
                                   plan->point_draws, slots_.at(slot).views, atomic_raster);
    out.maps = hybrid_->add_pass(graph, vir_outputs.maps, scene, draw, slots_.at(slot).views, arena,
                                 static_cast<uint32_t>(area.views.size()), area.settings.resolution,
                                 &slots_.at(slot).layer_views);
  } else {
    out.maps.points = add_shadow_map_pass(graph, packet, slot, scene, draw);
  }
  // What reads the maps whole sees one array with the raster meshes in it.
  const fg::ImageHandle whole_maps = vir ? hybrid_->merged(graph, out.maps, arena, nearest_) : out.maps.points;
  debug_sources_ = {};
  debug_sources_.maps = whole_maps;
  debug_sources_.splatted = vir;
  debug_sources_.map_resolution = packet.area.settings.resolution;
  debug_sources_.map_layers = static_cast<uint32_t>(packet.area.views.size());
  for (const shader::ShadowView& view : packet.area.views) debug_sources_.planes.emplace_back(view.range.x, view.range.y);
  slots_.at(slot).sampling_view_read = false;
  if (vir_outputs.counts.valid()) add_sampling_view(graph, packet, slot, scene, draw, vir_outputs.counts);
  slots_.at(slot).maps_read = readback_maps;
  if (readback_maps) add_maps_readback(graph, slot, whole_maps, vir);
  return out;
}

fg::ImageHandle AreaShadows::add_resolve(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                         fg::ImageHandle depth, const Maps& maps, uint32_t width, uint32_t height) {
  if (maps.vir) return add_vir_resolve(graph, packet, slot, depth, maps.maps, width, height);
  struct Resolve { fg::ImageHandle depth, maps, visibility; };
  const bool pcss = packet.area.technique == ShadowTechnique::Pcss;
  const bool pcf = packet.area.settings.pcf;
  const ShadowSettings& s = packet.area.settings;
  const VkPipeline resolve_pipeline =
      pcss ? pcss_pipeline(std::clamp(s.pcss_blocker_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES}),
                           std::clamp(s.pcss_filter_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES}))
           : resolve_mvr_;
  const Slot* uniforms = &slots_.at(slot);
  const size_t view_count = packet.area.views.size();
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(slot);
  const fg::ImageHandle shadow_maps = maps.maps.points;
  const Resolve& resolve = graph.add_pass<Resolve>(
      "shadow_resolve",
      [&](PassBuilder& b, Resolve& d) {
        d.depth = b.read(depth, Use::SampledRead, Stage::Compute);
        d.maps = b.read(shadow_maps, Use::SampledRead, Stage::Compute);
        d.visibility = b.write(b.create_image("visibility", {width, height, 1, fg::Format::R32F}), Use::StorageWrite,
                               Stage::Compute);
      },
      [this, uniforms, view_count, arena, pcss, pcf, resolve_pipeline, width, height](const Resolve& d,
                                                                                          PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const VkImageView maps_view = ctx.image(d.maps).view;
        const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        // PCSS filters with its own disk, so each tap is one binary test; MVR's
        // PCF is the hardware's bilinear comparison.
        const VkSampler compare = (pcf && !pcss) ? compare_linear_ : compare_nearest_;
        const std::array<DescriptorWrite, 6> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view,
                             read, nearest_),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maps_view, read, compare),
            views_descriptor(device_, uniforms->views, view_count),
            buffer_descriptor(device_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uniforms->resolve),
            image_descriptor(4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.visibility).view,
                             VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maps_view, read, nearest_)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, resolve_pipeline);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, resolve_layout_, 0, resolve_descriptors_,
                         writes, arena);
        vkCmdDispatch(cmd, (width + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE,
                      (height + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE, 1);
      });
  return resolve.visibility;
}


}  // namespace penumbra::render
