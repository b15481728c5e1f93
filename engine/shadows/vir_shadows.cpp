#include "shadows/vir_shadows.h"

#include <array>
#include <string>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "render/readback_pass.h"
#include "shadows/area_shadows_detail.h"

namespace penumbra::render {

using namespace detail;

Result<std::unique_ptr<VirShadows>> VirShadows::create(Device& device, const RasterMaps& maps,
                                                       uint32_t frames_in_flight) {
  std::unique_ptr<VirShadows> vir(new VirShadows(device, maps));
  auto points = points::VirPoints::create(device, frames_in_flight);
  if (!points) return points.error();
  vir->vir_ = std::move(points.value());
  auto hybrid = HybridRaster::create(device, maps.draw_layout(), maps.draw_descriptors());
  if (!hybrid) return hybrid.error();
  vir->hybrid_ = std::move(hybrid.value());
  if (Status status = vir->create_pipelines(); !status) return status.error();
  vir->nearest_ = make_sampler(device, VK_FILTER_NEAREST, false);
  vir->sampling_readbacks_.resize(frames_in_flight);
  return vir;
}

VirShadows::~VirShadows() {
  for (SamplingReadback& r : sampling_readbacks_)
    if (r.buffer.buffer) destroy_buffer(device_, r.buffer);
  vir_.reset();
  hybrid_.reset();
  for (auto& [key, forms] : resolve_)
    for (VkPipeline p : {forms.trace, forms.fill, forms.edges}) vkDestroyPipeline(device_.device, p, nullptr);
  for (VkShaderModule m : {resolve_shader_, resolve_raster_shader_})
    if (m) vkDestroyShaderModule(device_.device, m, nullptr);
  vkDestroyPipelineLayout(device_.device, resolve_layout_, nullptr);
  destroy_descriptor_layout(device_, resolve_descriptors_);
  vkDestroyPipeline(device_.device, sampling_view_, nullptr);
  vkDestroyPipelineLayout(device_.device, sampling_layout_, nullptr);
  destroy_descriptor_layout(device_, sampling_descriptors_);
  if (nearest_) vkDestroySampler(device_.device, nearest_, nullptr);
}

Status VirShadows::create_pipelines() {
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  // The layouts as the shaders declare them (gpu/shader_reflection.h): the
  // resolve's three forms share one (0-7), the sampling view its own.
  const std::string resolves[] = {"resolve_vir.comp", "resolve_vir_raster.comp"};
  const std::string sampling[] = {"vir_sampling_view.comp"};
  auto resolve_descriptors = create_reflected_layout(device_, resolves);
  if (!resolve_descriptors) return resolve_descriptors.error();
  resolve_descriptors_ = resolve_descriptors.value();
  const VkPushConstantRange push{compute, 0, sizeof(VirResolvePush)};
  resolve_layout_ = create_pipeline_layout(device_, std::span(&resolve_descriptors_.layout, 1), std::span(&push, 1));
  auto resolve = load_shader(device_, "resolve_vir.comp");
  auto resolve_raster = load_shader(device_, "resolve_vir_raster.comp");
  for (auto* s : {&resolve, &resolve_raster})
    if (!s->ok()) return s->error();
  resolve_shader_ = resolve.value();  // specialized per stride on first use
  resolve_raster_shader_ = resolve_raster.value();

  auto sampling_descriptors = create_reflected_layout(device_, sampling);
  if (!sampling_descriptors) return sampling_descriptors.error();
  sampling_descriptors_ = sampling_descriptors.value();
  const VkPushConstantRange mode{compute, 0, sizeof(uint32_t)};
  sampling_layout_ = create_pipeline_layout(device_, std::span(&sampling_descriptors_.layout, 1), std::span(&mode, 1));
  auto shader = load_shader(device_, "vir_sampling_view.comp");
  if (!shader) return shader.error();
  sampling_view_ = create_compute_pipeline(device_, sampling_layout_, shader.value());
  vkDestroyShaderModule(device_.device, shader.value(), nullptr);
  return Ok{};
}

const VirShadows::ResolvePipelines& VirShadows::resolve_pipelines(uint32_t stride, bool raster_depth) {
  ResolvePipelines& forms = resolve_[{stride, raster_depth}];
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
    *pipeline = create_compute_pipeline(device_, resolve_layout_, raster_depth ? resolve_raster_shader_ : resolve_shader_,
                                        &specialization);
    name_object(device_, *pipeline, "shadow_resolve_vir");
  }
  return forms;
}

Status VirShadows::check(const ShadowSettings& settings) const {
  if (Status fits = vir_->check_settings(settings.vir); !fits) return fits;
  if (settings.vir.hybrid)
    if (Status fits = HybridRaster::supported(device_, settings.vir.raster_depth_maps); !fits) return fits;
  return Ok{};
}

ShadowMapSet VirShadows::add_maps(ShadowMapsFrame& frame) {
  const AreaShadowPacket& area = frame.packet.area;
  const points::VirFrame vir_frame{area.settings.vir, area.settings.resolution, area.shape, area.views,
                                   glm::dvec3(frame.packet.world.camera_position)};
  const HybridPlan& plan = hybrid_->plan(vir_frame, frame.triangles, frame.packet.draws.size(), &vir_->stats());
  frame.uniforms.raster_rect = plan.raster_rect;
  // The hybrid's raster meshes are drawn after the points (the atomic form
  // writes the same maps by atomic min: the order does not change a bit).
  // The atomic form draws into the points' maps, which must then be this
  // frame's copy of the kept static maps, not the kept maps themselves.
  const bool atomic_raster = plan.raster_meshes > 0 && !plan.depth_maps && !raster_into_kept_maps;
  const SceneInputs& scene = frame.scene;
  const points::VirPoints::Outputs outputs =
      vir_->add_passes(frame.graph, vir_frame, frame.slot_index, {scene.vertices, scene.indices, scene.skinned},
                       plan.point_draws, frame.slot.views, atomic_raster);
  const HybridRaster::Maps maps =
      hybrid_->add_pass(frame.graph, outputs.maps, scene, frame.draw, frame.slot.views, frame.slot.arena,
                        static_cast<uint32_t>(area.views.size()), area.settings.resolution, &frame.slot.layer_views);
  ShadowMapSet set;
  set.splatted = true;
  set.maps = maps.points;
  set.raster_depth = maps.raster_depth;
  // What reads the maps whole sees one array with the raster meshes in it.
  set.whole = hybrid_->merged(frame.graph, maps, frame.slot.arena, nearest_);
  if (outputs.counts.valid()) set.sampling_view = add_sampling_view(frame, outputs.counts);
  return set;
}

// The sampling-rate view (Fig. 5.4): view 0 rasterized for its coverage, then
// coloured against the point counts, then read back.
fg::ImageHandle VirShadows::add_sampling_view(ShadowMapsFrame& frame, fg::ImageHandle counts) {
  const uint32_t resolution = frame.packet.area.settings.resolution;
  const uint32_t mode = frame.packet.area.settings.vir.sampling_view;
  const ShadowSlotBuffers* slot = &frame.slot;
  struct Coverage { SceneInputs scene; fg::ImageHandle depth; };
  const Coverage& coverage = frame.graph.add_pass<Coverage>(
      "vir_sampling_coverage",
      [&](PassBuilder& b, Coverage& d) {
        d.scene = read_scene(b, frame.scene, Stage::Vertex);
        d.depth = b.write(b.create_image("sampling_coverage", {resolution, resolution, 1, fg::Format::D32F}),
                          Use::DepthAttachmentWrite);
      },
      [this, slot, resolution, draw = frame.draw](const Coverage& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        raster_maps_.record_view(ctx.cmd(), *slot, ctx.image(d.depth).view, resolution, draw,
                                 skinned_buffers(d.scene, ctx));
      });
  struct Colour { fg::ImageHandle counts, depth, view; };
  const Colour& colour = frame.graph.add_pass<Colour>(
      "vir_sampling_view",
      [&](PassBuilder& b, Colour& d) {
        d.counts = b.read(counts, Use::StorageRead, Stage::Compute);
        d.depth = b.read(coverage.depth, Use::SampledRead, Stage::Compute);
        d.view = b.write(b.create_image("sampling_view", {resolution, resolution, 1, fg::Format::RGBA8Unorm}),
                         Use::StorageWrite, Stage::Compute);
      },
      [this, slot, mode, resolution](const Colour& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const std::array<DescriptorWrite, 3> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.counts).view, VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest_),
            image_descriptor(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.view).view, VK_IMAGE_LAYOUT_GENERAL)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, sampling_view_);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, sampling_layout_, 0, sampling_descriptors_,
                         writes, slot->arena);
        vkCmdPushConstants(cmd, sampling_layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(mode), &mode);
        vkCmdDispatch(cmd, (resolution + 7) / 8, (resolution + 7) / 8, 1);
      });
  SamplingReadback& readback = sampling_readbacks_.at(frame.slot_index);
  ensure_readback_buffer(device_, readback.buffer, VkDeviceSize{resolution} * resolution * 4, "sampling_view_readback");
  readback.read = true;
  readback.size = resolution;
  add_image_readback(frame.graph, "sampling_view_readback", colour.view, readback.buffer);
  return colour.view;
}

std::vector<uint8_t> VirShadows::read_sampling_view(uint32_t slot, uint32_t* size) const {
  const SamplingReadback& r = sampling_readbacks_.at(slot);
  if (size) *size = r.read ? r.size : 0;
  if (!r.read) return {};
  const auto* data = static_cast<const uint8_t*>(r.buffer.mapped);
  return std::vector<uint8_t>(data, data + size_t{r.size} * r.size * 4);
}

}  // namespace penumbra::render
