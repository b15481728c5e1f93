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
#include "gpu/shader_reflection.h"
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

VirPoints::VirPoints(Device& device) : device_(device) {}

Result<std::unique_ptr<VirPoints>> VirPoints::create(Device& device, uint32_t frames_in_flight) {
  std::unique_ptr<VirPoints> vir(new VirPoints(device));
  vir->frames_in_flight_ = frames_in_flight;
  if (Status status = vir->create_pipelines(); !status) return status.error();
  vir->static_set_ = vir->make_set("static");
  vir->static_maps_ = std::make_unique<StaticMaps>(device);
  auto buffer_splat = BufferSplat::create(device, frames_in_flight);
  if (!buffer_splat) return buffer_splat.error();
  vir->buffer_splat_ = std::move(buffer_splat).value();
  vir->graphics_support_ = VirGraphics::supported(device);
  if (vir->graphics_support_) {
    auto graphics = VirGraphics::create(device, vir->point_layout_, vir->splat_layout_);
    if (!graphics) return graphics.error();
    vir->graphics_ = std::move(graphics).value();
  }
  return vir;
}

VirPoints::~VirPoints() {
  vkDeviceWaitIdle(device_.device);
  graphics_.reset();
  for (PointSet* set : all_sets()) destroy_set(*set);
  if (scratch_.image) destroy_image(device_, scratch_);
  static_maps_.reset();
  buffer_splat_.reset();
  for (VkPipeline p : {generate_, generate_full_, split_, split_args_, tiles_, cull_, args_, count_})
    vkDestroyPipeline(device_.device, p, nullptr);
  destroy_splat_pipelines(device_, splat_);
  vkDestroyPipelineLayout(device_.device, point_layout_, nullptr);
  vkDestroyPipelineLayout(device_.device, splat_layout_, nullptr);
  destroy_descriptor_layout(device_, point_descriptors_);
  destroy_descriptor_layout(device_, splat_descriptors_);
}

Status VirPoints::create_pipelines() {
  // Graphics stages too: the raster generator and the geometry-shader splat
  // (VirGraphics) share these layouts.
  const VkShaderStageFlags compute = kVirStages;
  // As the shaders declare them (gpu/shader_reflection.h): the points' 0-8 as
  // vir_common.glsl names them, 9-11 levels 1-3 of the points (2 is level 0),
  // 12 the split queues, 13 the fast pass's deferred triangles
  // (vir_split.glsl); the splat's 0 views, 1 counters, 2 points, 3 the maps.
  const std::string point_shaders[] = {"vir_generate.comp", "vir_generate_full.comp", "vir_split.comp",
                                       "vir_split_args.comp", "vir_tiles.comp",        "vir_cull.comp",
                                       "vir_args.comp",       "vir_raster.vert",       "vir_raster.geom",
                                       "vir_raster.frag"};
  const std::string splat_shaders[] = {"vir_splat.comp", "vir_count.comp", "splat_gs.vert", "splat_gs.geom",
                                       "splat_gs.frag"};
  auto point_descriptors = create_reflected_layout(device_, point_shaders);
  if (!point_descriptors) return point_descriptors.error();
  point_descriptors_ = point_descriptors.value();
  auto splat_descriptors = create_reflected_layout(device_, splat_shaders);
  if (!splat_descriptors) return splat_descriptors.error();
  const VkPushConstantRange point_push{compute, 0, sizeof(shader::VirDrawPush)};
  point_layout_ = create_pipeline_layout(device_, std::span(&point_descriptors_.layout, 1), std::span(&point_push, 1));
  splat_descriptors_ = splat_descriptors.value();
  const VkPushConstantRange splat_push{compute, 0, sizeof(shader::SplatPush)};
  splat_layout_ = create_pipeline_layout(device_, std::span(&splat_descriptors_.layout, 1), std::span(&splat_push, 1));

  struct Named { const char* file; VkPipeline* pipeline; VkPipelineLayout layout; };
  for (const Named& n : {Named{"vir_generate.comp", &generate_, point_layout_},
                         Named{"vir_generate_full.comp", &generate_full_, point_layout_}, Named{"vir_split.comp", &split_, point_layout_},
                         Named{"vir_split_args.comp", &split_args_, point_layout_}, Named{"vir_tiles.comp", &tiles_, point_layout_},
                         Named{"vir_cull.comp", &cull_, point_layout_}, Named{"vir_args.comp", &args_, point_layout_},
                         Named{"vir_count.comp", &count_, splat_layout_}}) {
    auto shader = load_shader(device_, n.file);
    if (!shader) return shader.error();
    *n.pipeline = create_compute_pipeline(device_, n.layout, shader.value());
    name_object(device_, *n.pipeline, n.file);
    vkDestroyShaderModule(device_.device, shader.value(), nullptr);
  }
  auto splat = create_splat_pipelines(device_, splat_layout_, "vir_splat.comp");
  if (!splat) return splat.error();
  splat_ = splat.value();
  return Ok{};
}

Status VirPoints::check_settings(const VirSettings& vir) const {
  if (vir.levels < 1 || vir.levels > PENUMBRA_MAX_POINT_LEVELS)
    return Error{"vir: levels must be 1.." + std::to_string(PENUMBRA_MAX_POINT_LEVELS) + ", not " +
                 std::to_string(vir.levels)};
  if (vir.lod >= PENUMBRA_MAX_POINT_LEVELS)
    return Error{"vir: lod " + std::to_string(vir.lod) + " does not exist (levels 0.." +
                 std::to_string(PENUMBRA_MAX_POINT_LEVELS - 1) + ")"};
  if (!(vir.density > 0.0f) || !(vir.density <= 16.0f)) return Error{"vir: density must be in (0, 16]"};
  if (!(vir.cull_cell > 0.0f) || !(vir.cull_cell <= 16.0f)) return Error{"vir: cull cell must be in (0, 16] spacings"};
  if (vir.splat == SplatMethod::Partial && vir.views_per_traversal == 0)
    return Error{"vir: partial splat needs at least one view per traversal"};
  if (vir.point_capacity == 0) return Error{"vir: point capacity must be positive"};
  if (vir.splat_buffer && (vir.splat == SplatMethod::GeometryShader || vir.accumulate))
    return Error{"vir: the storage-buffer maps (splat_buffer) go with the compute splats without accumulation"};
  if (vir.resolve_stride > 8)
    return Error{"vir: resolve stride must be 1..8 pixels (0: auto), not " + std::to_string(vir.resolve_stride)};
  if (!(vir.resolve_blend_spread >= 0.0f) || !(vir.resolve_same_surface >= 0.0f))
    return Error{"vir: the resolve's blend spread and surface tolerance must be non-negative"};
  if ((vir.generator == PointGenerator::Raster || vir.splat == SplatMethod::GeometryShader) && !graphics_)
    return Error{std::string(vir.generator == PointGenerator::Raster ? "vir: the raster point generator"
                                                                      : "vir: the geometry-shader splat") +
                 " needs features this device lacks (" + graphics_support_.error().message + ")"};
  const VkDeviceSize level_bytes = VkDeviceSize{vir.point_capacity} * sizeof(glm::uvec4);
  if (Status fits = check_buffer_limits(device_, level_bytes * vir.levels, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, level_bytes);
      !fits)
    return Error{"vir: " + std::to_string(vir.point_capacity) + " points per level: " + fits.error().message};
  return Ok{};
}


// The draws split into point sets, with what each set's points depend on:
// the light, the views' finest texel and nearest plane (rounded, see
// quantize_down), the settings and the set's draws. Static draws make the
// static set. The characters that moved this frame (their skin pass ran)
// share one set, "dynamic", made in one generation however many they are;
// each that holds still has a set of its own, "dynamic_<name>", made once
// when it stops and kept while it stays still, so a paused character costs
// nothing while others walk. Without cache_points every character is in
// "dynamic" (everything is made each frame anyway).
std::vector<VirPoints::SetInput> VirPoints::set_inputs(const VirFrame& frame, std::span<const TriangleDraw> draws,
                                                       const TriangleSources& scene) const {
  const VirSettings& vir = frame.vir;
  const lights::AreaLightShape& shape = frame.shape;
  const RateInputs inputs = rate_inputs(frame);
  uint64_t h = lights::hash_combine(0x5649520000000000ull, std::bit_cast<uint32_t>(inputs.texel));
  h = lights::hash_combine(h, std::bit_cast<uint32_t>(inputs.near));
  for (int i = 0; i < 4; ++i) h = lights::hash_combine(h, std::bit_cast<uint32_t>(inputs.tangents[i]));
  for (float f : {shape.center.x, shape.center.y, shape.center.z, shape.orientation.x, shape.orientation.y,
                  shape.orientation.z, shape.orientation.w, shape.width, shape.height, vir.density, vir.cull_cell})
    h = lights::hash_combine(h, std::bit_cast<uint32_t>(f));
  for (uint32_t u : {vir.levels, vir.lod, static_cast<uint32_t>(vir.centre_rate),
                     static_cast<uint32_t>(vir.coherence_culling), static_cast<uint32_t>(vir.conservative),
                     static_cast<uint32_t>(uses_lattice(vir)), static_cast<uint32_t>(vir.generator)})
    h = lights::hash_combine(h, u);
  std::vector<uint8_t> moved(frame.characters.size(), vir.cache_points ? 0 : 1);
  for (const TriangleDraw& d : draws)
    if (d.character >= 0 && d.skinned_vertices >= 0 &&
        scene.skinned.at(static_cast<size_t>(d.skinned_vertices)).version > 0)
      moved.at(static_cast<size_t>(d.character)) = 1;
  // Static first, then the moving characters' set, then the still ones: the
  // order the splat reads them in.
  std::vector<SetInput> in{{"static", {}, h, 0}, {"dynamic", {}, h, 0}};
  for (const PointCharacter& c : frame.characters) in.push_back({"dynamic_" + c.name, {}, h, 0});
  for (const TriangleDraw& d : draws) {
    const bool own_set = d.character >= 0 && !moved.at(static_cast<size_t>(d.character));
    const std::string name = d.skinned_vertices < 0 ? "static"
                             : own_set ? point_set_name(true, d.character, frame.characters)
                                       : "dynamic";
    SetInput& set = *std::find_if(in.begin(), in.end(), [&](const SetInput& s) { return s.name == name; });
    set.draws.push_back(d);
    set.triangles += d.index_count / 3;
    set.key = lights::hash_combine(set.key, d.mesh);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) set.key = lights::hash_combine(set.key, std::bit_cast<uint32_t>(d.model[c][r]));
  }
  std::erase_if(in, [](const SetInput& s) { return s.draws.empty(); });
  return in;
}

// Each set made again where its inputs changed (or, for the moving
// characters' set, a pose did: a skin pass ran this frame), else skipped
// with the reason; then the counters and points every set's reader uses
// this frame: the versions just generated, or the kept buffers in the state
// the last frame left them in.
std::vector<VirPoints::SetRead> VirPoints::add_generations(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot,
                                                           const TriangleSources& scene,
                                                           const std::vector<SetInput>& inputs) {
  const VirSettings& vir = frame.vir;
  for (const PointCharacter& c : frame.characters)
    if (!c.hidden.empty()) graph.skip_pass("vir_points_dynamic_" + c.name, c.hidden);
  // A character that moves holds none of its own set's points any more.
  for (const SetInput& in : inputs)
    if (in.name == "dynamic")
      for (const TriangleDraw& d : in.draws) {
        const std::string own = point_set_name(true, d.character, frame.characters);
        for (const auto& set : dynamic_sets_)
          if (set->name == own) set->valid = false;
      }
  std::vector<std::optional<std::pair<fg::BufferHandle, fg::BufferHandle>>> generated(inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    const SetInput& in = inputs[i];
    PointSet& set = set_named(in.name);
    ensure_buffers(set, vir, in.triangles, first_frame_points(vir, frame.resolution, in.triangles, set.dynamic));
    const bool posed = std::any_of(in.draws.begin(), in.draws.end(), [&](const TriangleDraw& d) {
      return d.skinned_vertices >= 0 && scene.skinned.at(static_cast<size_t>(d.skinned_vertices)).version > 0;
    });
    if (set.valid && set.key == in.key && !posed && vir.cache_points) {
      graph.skip_pass("vir_points_" + set.name, set.dynamic ? "no pose, light or view change: last generation's points hold"
                                                            : "static meshes and light unchanged: cached points");
      continue;
    }
    set.key = in.key;
    generated[i] = add_generation(graph, set, frame, slot, scene, in.draws);
  }
  // After every generation, so that the graph's resources keep their order.
  std::vector<SetRead> reads;
  stats_.dynamic_sets.clear();
  for (size_t i = 0; i < inputs.size(); ++i) {
    PointSet& set = set_named(inputs[i].name);
    if (set.dynamic) stats_.dynamic_sets.push_back({set.name, set.stats});
    if (!set.valid) continue;
    SetRead r;
    r.set = &set;
    r.offset = glm::vec3(set.origin - frame.camera_position);
    if (generated[i]) {
      r.counters = generated[i]->first;
      r.points = generated[i]->second;
    } else {
      const std::string prefix = "vir_" + set.name + "_";
      r.counters = graph.import_persistent_buffer(prefix + "counters", {set.counters.size}, physical_handle(set.counters));
      r.points = graph.import_persistent_buffer(prefix + "points", {set.points.size}, physical_handle(set.points));
    }
    reads.push_back(r);
  }
  return reads;
}

// The accumulation methods' K-layer scratch, made again when K or R change.
void VirPoints::ensure_scratch(uint32_t layers, uint32_t resolution) {
  if (scratch_layers_ == layers && scratch_resolution_ == resolution) return;
  vkDeviceWaitIdle(device_.device);
  if (scratch_.image) destroy_image(device_, scratch_);
  ImageCreateInfo info;
  info.format = VK_FORMAT_R32_UINT;
  info.extent = {resolution, resolution};
  info.layers = layers;
  info.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  scratch_ = create_image(device_, info);
  name_object(device_, scratch_.image, "vir_accumulation_scratch");
  scratch_layers_ = layers;
  scratch_resolution_ = resolution;
  scratch_fresh_ = true;
}

VirPoints::FramePoints VirPoints::add_point_sets(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot,
                                                 const TriangleSources& scene, std::span<const TriangleDraw> draws) {
  PENUMBRA_ASSERT(frame.resources, "VirPoints::add_point_sets: VirFrame::resources is null");
  drop_departed_sets(frame.characters);
  for (PointSet* set : all_sets()) read_counters(*set, slot);
  const std::vector<SetInput> inputs = set_inputs(frame, draws, scene);
  static_in_frame_ = !inputs.empty() && inputs.front().name == "static";
  stats_.static_set = static_set_->stats;  // what the hybrid's next plan sees (HybridRaster::spill_past_binding)
  stats_.static_set.exists = static_in_frame_ && static_set_->stats.exists;
  return {add_generations(graph, frame, slot, scene, inputs)};
}

VirPoints::Outputs VirPoints::add_splat_passes(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot,
                                               const FramePoints& points, const BufferRange& views,
                                               bool drawn_into_after) {
  const VirSettings& vir = frame.vir;
  const std::vector<SetRead>& reads = points.reads;
  // Views per traversal of the points, by method: the accumulation methods'
  // scratch holds one traversal's views.
  const auto view_count = static_cast<uint32_t>(frame.views.size());
  const uint32_t group = views_per_traversal(vir, view_count);
  const bool accumulate = vir.accumulate && vir.splat != SplatMethod::GeometryShader && group < view_count;
  if (accumulate) ensure_scratch(group, frame.resolution);

  DescriptorArena* arena = frame.resources->descriptors();
  shader::SplatPush base{};
  // With the worst-case rate every point is dense enough for every view, so
  // footprints are one texel and their per-view cost is skipped; the centre
  // rate leaves the corners to the footprint.
  const bool footprints = vir.footprint && vir.centre_rate;
  base.views = glm::uvec4(0u, 0u, frame.resolution, footprints ? 1u : 0u);
  base.offset.w = vir.density;
  base.source = glm::uvec4(0u);  // slot 0: the set's first level is the splatted one
  const fg::ImageHandle maps = add_maps(graph, frame, reads, base, views, slot, arena, accumulate, drawn_into_after);

  stats_.lod = vir.lod;
  stats_.static_map_splats = static_maps_->splats();
  stats_.memory_bytes = 0;
  for (PointSet* set : all_sets())
    for (Buffer* b : set->buffers()) stats_.memory_bytes += b->buffer ? b->size : 0;
  Outputs outputs{maps, {}};
  if (vir.sampling_view != 0) outputs.counts = add_counts(graph, reads, views, base, arena);
  return outputs;
}

// The maps: cleared to +inf (lit), then every point into every view. The
// static set's own maps are kept while they hold (static_maps.h): the frame's
// maps start as their copy and only the dynamic points are splatted. Not with
// the accumulation methods: each traversal's scratch overwrites its layers of
// the maps, so they must see every point at once.
fg::ImageHandle VirPoints::add_maps(fg::FrameGraph& graph, const VirFrame& frame, const std::vector<SetRead>& reads,
                                    const shader::SplatPush& base, const BufferRange& views, uint32_t slot,
                                    DescriptorArena* arena, bool accumulate, bool drawn_into_after) {
  const VirSettings& vir = frame.vir;
  const auto view_count = static_cast<uint32_t>(frame.views.size());
  const uint32_t resolution = frame.resolution;
  fg::ImageDesc maps_desc{resolution, resolution, view_count, fg::Format::R32UI};
  maps_desc.array_view = true;
  const bool keep_static_maps = vir.cache_points && vir.cache_static_maps && !accumulate && !reads.empty() &&
                                reads.front().set == static_set_.get();
  if (!keep_static_maps) {
    if (auto buffered = add_buffer_splat(graph, reads, std::nullopt, maps_desc, frame, base, views, slot, arena))
      return *buffered;
    const fg::ImageHandle cleared = add_clear(graph, "vir_clear_maps", graph.create_image("splat_maps", maps_desc));
    return add_splat(graph, "vir_splat", reads, cleared, frame, base, views, arena, false);
  }
  static_maps_->ensure(view_count, resolution);
  shader::SplatPush static_push = base;
  static_push.offset = glm::vec4(reads.front().offset, base.offset.w);
  const uint64_t key = static_maps_key(static_set_->key, static_set_->generations, frame.views, static_push);
  fg::ImageHandle kept = static_maps_->import(graph);
  if (static_maps_->holds(key)) {
    graph.skip_pass("vir_clear_static_maps", "static points and views unchanged: cached maps");
    graph.skip_pass("vir_splat_static", "static points and views unchanged: cached maps");
  } else {
    kept = add_clear(graph, "vir_clear_static_maps", kept);
    kept = add_splat(graph, "vir_splat_static", {reads.front()}, kept, frame, base, views, arena, true);
    static_maps_->splatting(key);
  }
  const std::vector<SetRead> moving(reads.begin() + 1, reads.end());
  if (moving.empty() && !drawn_into_after) return kept;  // nothing else to splat or draw: the resolve reads them
  if (!moving.empty())
    if (auto buffered = add_buffer_splat(graph, moving, kept, maps_desc, frame, base, views, slot, arena))
      return *buffered;
  const fg::ImageHandle copy = add_copy_static_maps(graph, kept, maps_desc);
  return moving.empty() ? copy : add_splat(graph, "vir_splat", moving, copy, frame, base, views, arena, false);
}

// The frame's maps start as a copy of the kept static maps.
fg::ImageHandle VirPoints::add_copy_static_maps(fg::FrameGraph& graph, fg::ImageHandle kept,
                                                const fg::ImageDesc& maps_desc) {
  struct Copy { fg::ImageHandle from, to; };
  const uint32_t view_count = maps_desc.layers, resolution = maps_desc.width;
  const Copy& copy = graph.add_pass<Copy>(
      "vir_copy_static_maps",
      [&](PassBuilder& b, Copy& d) {
        d.from = b.read(kept, Use::TransferSrc);
        d.to = b.write(graph.create_image("splat_maps", maps_desc), Use::TransferDst);
      },
      [view_count, resolution](const Copy& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkImageCopy region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, view_count};
        region.dstSubresource = region.srcSubresource;
        region.extent = {resolution, resolution, 1};
        vkCmdCopyImage(ctx.cmd(), ctx.image(d.from).image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, ctx.image(d.to).image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      });
  return copy.to;
}


std::vector<VirPoints::SetPoints> VirPoints::read_points(uint32_t level) const {
  std::vector<SetPoints> out;
  std::vector<const PointSet*> read;
  if (static_in_frame_) read.push_back(static_set_.get());
  for (const NamedPointSetStats& named : stats_.dynamic_sets)
    for (const auto& set : dynamic_sets_)
      if (set->name == named.name) read.push_back(set.get());
  for (const PointSet* set : read) {
    if (!set->points.buffer || level >= set->levels || !set->valid) continue;
    const std::vector<uint8_t> bytes = read_buffer(device_, set->points);
    const uint64_t count = set->stats.points(level);
    SetPoints& points = out.emplace_back(SetPoints{set->name, set->origin, std::vector<glm::uvec4>(count)});
    std::memcpy(points.points.data(), bytes.data() + level * set->capacity * sizeof(glm::uvec4),
                count * sizeof(glm::uvec4));
  }
  return out;
}

}  // namespace penumbra::points
