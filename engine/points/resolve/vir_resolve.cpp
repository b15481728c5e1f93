#include "points/resolve/vir_resolve.h"

#include <algorithm>
#include <array>
#include <span>
#include <string>

#include "gpu/debug_label.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "gpu/vk_check.h"
#include "shared/shadow_types.h"

namespace penumbra::points {
namespace {

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;

// resolve_vir.glsl's push constants.
struct VirResolvePush {
  float blend_spread = 0.0f;
  float same_surface = 0.0f;
};

}  // namespace

Result<std::unique_ptr<VirResolve>> VirResolve::create(Device& device) {
  std::unique_ptr<VirResolve> resolve(new VirResolve(device));
  if (Status made = resolve->create_pipelines(); !made) return made.error();
  resolve->nearest_ = create_sampler(device, VK_FILTER_NEAREST, false);
  return resolve;
}

VirResolve::~VirResolve() {
  for (auto& [key, forms] : pipelines_)
    for (VkPipeline p : {forms.trace, forms.fill, forms.edges}) vkDestroyPipeline(device_.device, p, nullptr);
  for (VkShaderModule m : {shader_, raster_shader_})
    if (m) vkDestroyShaderModule(device_.device, m, nullptr);
  if (layout_) vkDestroyPipelineLayout(device_.device, layout_, nullptr);
  destroy_descriptor_layout(device_, descriptors_);
  if (nearest_) vkDestroySampler(device_.device, nearest_, nullptr);
}

// One layout for the three forms, as the two shaders declare it
// (gpu/shader_reflection.h).
Status VirResolve::create_pipelines() {
  const std::string shaders[] = {"resolve_vir.comp", "resolve_vir_raster.comp"};
  auto descriptors = create_reflected_layout(device_, shaders);
  if (!descriptors) return descriptors.error();
  descriptors_ = descriptors.value();
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(VirResolvePush)};
  layout_ = create_pipeline_layout(device_, std::span(&descriptors_.layout, 1), std::span(&push, 1));
  auto points_only = load_shader(device_, shaders[0]);
  auto with_raster = load_shader(device_, shaders[1]);
  for (auto* s : {&points_only, &with_raster})
    if (!s->ok()) return s->error();
  shader_ = points_only.value();  // specialized per stride on first use
  raster_shader_ = with_raster.value();
  return Ok{};
}

const VirResolve::Pipelines& VirResolve::pipelines(uint32_t stride, bool raster_depth) {
  Pipelines& forms = pipelines_[{stride, raster_depth}];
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
    *pipeline = create_compute_pipeline(device_, layout_, raster_depth ? raster_shader_ : shader_, &specialization);
    name_object(device_, *pipeline, "shadow_resolve_vir");
  }
  return forms;
}

void VirResolve::record(const Resources& d, const Frame& frame, const fg_vulkan::VkPass& ctx, VkPipeline pipeline,
                        Dispatch dispatch) const {
  VkCommandBuffer cmd = ctx.cmd();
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
  const VkDeviceSize view_bytes = std::max<size_t>(frame.in.view_count, 1) * sizeof(shader::ShadowView);
  const std::array<DescriptorWrite, 8> writes = {
      image_descriptor(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view, read, nearest_),
      image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maps_view, read, nearest_),
      buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *frame.in.views.buffer, frame.in.views.offset, view_bytes),
      buffer_descriptor(device_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *frame.in.uniforms.buffer,
                        frame.in.uniforms.offset, frame.in.uniforms.size),
      image_descriptor(4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.visibility).view, VK_IMAGE_LAYOUT_GENERAL),
      image_descriptor(5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, raster_view, read, nearest_),
      buffer_descriptor(device_, 6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, count),
      buffer_descriptor(device_, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, edges)};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, descriptors_, writes, frame.in.arena);
  VirResolvePush push;
  push.blend_spread = frame.blend_spread;
  push.same_surface = frame.same_surface;
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  if (dispatch == Dispatch::Edges) {
    vkCmdDispatchIndirect(cmd, count.buffer, 0);
    return;
  }
  // The grid's pixels and the cells are both every stride-th pixel.
  const uint32_t columns = (frame.in.width + frame.stride - 1) / frame.stride;
  const uint32_t rows = (frame.in.height + frame.stride - 1) / frame.stride;
  vkCmdDispatch(cmd, (columns + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE,
                (rows + PENUMBRA_RESOLVE_GROUP_SIZE - 1) / PENUMBRA_RESOLVE_GROUP_SIZE, 1);
}

fg::ImageHandle VirResolve::add_passes(fg::FrameGraph& graph, const ResolveInputs& in, const VirSettings& vir) {
  Frame frame{in, resolve_stride(vir, in.height), vir.resolve_blend_spread, vir.resolve_same_surface};
  const uint32_t width = in.width, height = in.height;
  const Pipelines& forms = pipelines(frame.stride, in.raster_depth.valid());
  // Every form reads the camera's depth and the maps.
  auto read_maps = [&](PassBuilder& b, Resources& d) {
    d.depth = b.read(in.depth, Use::SampledRead, Stage::Compute);
    d.maps = b.read(in.maps, Use::SampledRead, Stage::Compute);
    if (in.raster_depth.valid()) d.raster_depth = b.read(in.raster_depth, Use::SampledRead, Stage::Compute);
  };
  auto recorder = [this, frame](VkPipeline pipeline, Dispatch dispatch) {
    return [this, frame, pipeline, dispatch](const Resources& d, PassContext& pass_ctx) {
      record(d, frame, fg_vulkan::VkPass(pass_ctx), pipeline, dispatch);
    };
  };
  const bool fill_in = frame.stride > 1;
  const Resources& trace = graph.add_pass<Resources>(
      fill_in ? "shadow_resolve_trace" : "shadow_resolve",
      [&](PassBuilder& b, Resources& d) {
        read_maps(b, d);
        d.visibility = b.write(b.create_image("visibility", {width, height, 1, fg::Format::R32F}), Use::StorageWrite,
                               Stage::Compute);
        d.count = b.write(b.create_buffer("vir_resolve_edge_count", {sizeof(glm::uvec4)}), Use::StorageWrite,
                          Stage::Compute);
      },
      recorder(forms.trace, Dispatch::Grid));
  if (!fill_in) return trace.visibility;
  const Resources& fill = graph.add_pass<Resources>(
      "shadow_resolve",
      [&](PassBuilder& b, Resources& d) {
        read_maps(b, d);
        d.visibility = b.write(trace.visibility, Use::StorageWrite, Stage::Compute);
        d.count = b.write(trace.count, Use::StorageWrite, Stage::Compute);
        d.edges = b.write(b.create_buffer("vir_resolve_edges", {uint64_t{width} * height * sizeof(uint32_t)}),
                          Use::StorageWrite, Stage::Compute);
      },
      recorder(forms.fill, Dispatch::Cells));
  const Resources& edges = graph.add_pass<Resources>(
      "shadow_resolve_edges",
      [&](PassBuilder& b, Resources& d) {
        read_maps(b, d);
        d.visibility = b.write(fill.visibility, Use::StorageWrite, Stage::Compute);
        b.read(fill.count, Use::IndirectBuffer, Stage::DrawIndirect);
        d.count = b.read(fill.count, Use::StorageRead, Stage::Compute);
        d.edges = b.read(fill.edges, Use::StorageRead, Stage::Compute);
      },
      recorder(forms.edges, Dispatch::Edges));
  return edges.visibility;
}

}  // namespace penumbra::points
