#include "shadows/hybrid_raster.h"

#include <algorithm>
#include <array>
#include <bit>

#include "fg_vulkan/vulkan_backend.h"
#include "core/log.h"
#include "gpu/debug_label.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "lights/hash.h"
#include "render/depth_rendering.h"
#include "render/mesh_shapes.h"

namespace penumbra::render {
namespace {

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::VulkanBackend;

points::HybridViews hybrid_views(const points::VirFrame& frame) {
  return hybrid_views_of(frame.views, frame.camera_position, frame.resolution, frame.vir.outline_texels);
}

// The draw as the model prices it: rasterized as the outline level the views ask for.
points::MeshFootprint footprint(const points::TriangleDraw& d, const points::HybridViews& views) {
  const uint32_t level = points::choose_outline(d.outlines, d.model, d.centre, d.half_extent, views);
  return {d.index_count / 3, d.outlines.triangles[level], d.axis_areas, d.model, d.centre};
}

uint64_t views_key(const points::HybridViews& views, const points::HybridCosts& costs, float density) {
  uint64_t h = 0x4859425249440000ull;  // "HYBRID"
  for (float f : {views.eye.x, views.eye.y, views.eye.z, views.axis.x, views.axis.y, views.axis.z,
                  views.texel_per_depth, views.near, density})
    h = lights::hash_combine(h, std::bit_cast<uint32_t>(f));
  for (double d : {costs.raster_triangle_view, costs.raster_texel, costs.point_view, costs.generate_triangle,
                   costs.generate_point, costs.points_per_texel})
    h = lights::hash_combine(h, std::bit_cast<uint64_t>(d));
  return lights::hash_combine(lights::hash_combine(h, views.resolution), views.count);
}

// The draw's world bounds projected into every view (camera-relative, as the
// views' matrices are): the uv rectangle of the maps it may cover, grown into
// `rect`. A corner behind a view's eye makes it the whole map.
void grow_footprint(glm::vec4& rect, const points::TriangleDraw& d, const points::VirFrame& frame) {
  const glm::vec3 centre = glm::vec3(glm::dvec3(d.centre) - frame.camera_position);
  const float pad = 2.0f / static_cast<float>(std::max(frame.resolution, 1u));  // the gather's neighbours
  for (const shader::ShadowView& view : frame.views)
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 sign((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f, (corner & 4) ? 1.0f : -1.0f);
      const glm::vec4 clip = view.view_proj * glm::vec4(centre + sign * d.half_extent, 1.0f);
      if (clip.w <= 0.0f) {
        rect = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
        return;
      }
      const glm::vec2 uv = glm::vec2(clip) / clip.w * 0.5f + 0.5f;
      rect = glm::vec4(glm::min(glm::vec2(rect), uv - pad), glm::max(glm::vec2(rect.z, rect.w), uv + pad));
    }
}

}  // namespace

points::HybridViews hybrid_views_of(std::span<const shader::ShadowView> views, glm::dvec3 camera_position,
                                    uint32_t resolution, float outline_texels) {
  points::HybridViews out;
  out.outline_texels = outline_texels;
  if (views.empty()) return out;
  const shader::ShadowView& v = views.front();
  out.eye = glm::vec3(glm::dvec3(v.eye) + camera_position);
  out.axis = glm::vec3(v.axis);
  out.texel_per_depth = v.eye.w;
  out.near = v.range.x;
  out.resolution = resolution;
  out.count = static_cast<uint32_t>(views.size());
  return out;
}

Status HybridRaster::supported(const Device& device, bool depth_maps) {
  if (!depth_maps && !device.features.core.fragmentStoresAndAtomics)
    return Error{"vir hybrid: the device lacks fragmentStoresAndAtomics (the raster meshes' atomic min)"};
  return Ok{};
}

Result<std::unique_ptr<HybridRaster>> HybridRaster::create(Device& device, VkPipelineLayout draw_layout,
                                                           const DescriptorLayout& draw_descriptors) {
  std::unique_ptr<HybridRaster> hybrid(new HybridRaster(device, draw_layout, draw_descriptors));
  auto vert = load_shader(device, "vir_raster_meshes.vert");
  auto frag = load_shader(device, "vir_raster_meshes.frag");
  auto depth_vert = load_shader(device, "shadow_view.vert");
  auto merge = load_shader(device, "vir_merge_raster_depth.comp");
  for (auto* s : {&vert, &frag, &depth_vert, &merge})
    if (!s->ok()) return s->error();
  GraphicsPipelineInfo info;
  info.vertex = depth_vert.value();
  info.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  info.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
  info.cull_mode = VK_CULL_MODE_NONE;  // as MVR's: thin occluders are single sheets
  // MVR's pipeline without its raster bias: the VIR resolve adds its own.
  info.depth_test = info.depth_write = true;
  info.depth_format = VK_FORMAT_D32_SFLOAT;
  hybrid->depth_pipeline_ = create_graphics_pipeline(device, draw_layout, info);
  name_object(device, hybrid->depth_pipeline_, "vir_raster_meshes_depth");
  if (supported(device, false)) {  // else check_settings refuses the atomic form
    info.vertex = vert.value();
    info.fragment = frag.value();
    info.depth_test = info.depth_write = false;
    info.depth_format = VK_FORMAT_UNDEFINED;
    hybrid->pipeline_ = create_graphics_pipeline(device, draw_layout, info);
    name_object(device, hybrid->pipeline_, "vir_raster_meshes");
  }
  const std::string merge_shaders[] = {"vir_merge_raster_depth.comp"};
  auto merge_descriptors = create_reflected_layout(device, merge_shaders);
  if (!merge_descriptors) return merge_descriptors.error();
  hybrid->merge_descriptors_ = merge_descriptors.value();
  hybrid->merge_layout_ = create_pipeline_layout(device, std::span(&hybrid->merge_descriptors_.layout, 1));
  hybrid->merge_pipeline_ = create_compute_pipeline(device, hybrid->merge_layout_, merge.value());
  name_object(device, hybrid->merge_pipeline_, "vir_merge_raster_depth");
  for (auto* s : {&vert, &frag, &depth_vert, &merge}) vkDestroyShaderModule(device.device, s->value(), nullptr);
  return hybrid;
}

HybridRaster::~HybridRaster() {
  for (VkPipeline p : {pipeline_, depth_pipeline_, merge_pipeline_}) vkDestroyPipeline(device_.device, p, nullptr);
  vkDestroyPipelineLayout(device_.device, merge_layout_, nullptr);
  destroy_descriptor_layout(device_, merge_descriptors_);
}

const HybridPlan& HybridRaster::plan(const points::VirFrame& frame, std::span<const points::TriangleDraw> draws,
                                     size_t draw_items, const points::PointStats* last) {
  const points::VirSettings& vir = frame.vir;
  plan_.raster.resize(draw_items);
  plan_.point_draws.clear();
  plan_.raster_meshes = plan_.point_meshes = 0;
  plan_.raster_triangles = plan_.point_triangles = 0;
  plan_.raster_texels = plan_.point_texels = 0.0;
  points::HybridCosts costs = vir.costs;
  costs.points_per_texel *= (vir.density / 1.5) * (vir.density / 1.5);  // the defaults are for density 1.5
  // With outline levels off, views with no texel size pick the finest outline.
  const points::HybridViews views = hybrid_views(frame);
  points::HybridViews outline_views = vir.outline_levels ? views : points::HybridViews{};
  plan_.views = outline_views;
  if (!vir.hybrid || frame.views.empty()) {
    std::fill(plan_.raster.begin(), plan_.raster.end(), uint8_t{0});
    key_ = 0;
  } else {
    // With the static maps kept (VirSettings::cache_static_maps), a static
    // mesh's points are splatted once while the views hold, and each frame
    // only copies them: nothing a per-frame raster pass could beat. Those
    // meshes stay points; the model prices the rest (and every mesh where
    // points are made each frame, as in the bench).
    const bool kept = vir.cache_points && vir.cache_static_maps;
    uint64_t key = lights::hash_combine(views_key(views, costs, vir.density),
                                        (kept ? 1u : 0u) | (vir.outline_levels ? 2u : 0u));
    for (const points::TriangleDraw& d : draws) key = lights::hash_combine(lights::hash_combine(key, d.draw_item), d.mesh);
    if (key != key_) {  // the views (or the meshes drawn) changed: choose again
      key_ = key;
      ++plan_.choices_made;
      std::fill(plan_.raster.begin(), plan_.raster.end(), uint8_t{0});
      for (const points::TriangleDraw& d : draws) {
        if (kept && d.skinned_vertices < 0) continue;
        const points::MeshPrice price = points::price_mesh(footprint(d, outline_views), views, costs);
        plan_.raster.at(d.draw_item) = price.raster() ? 1 : 0;
      }
    }
  }
  raster_unbindable_meshes(vir, draws);
  if (last) spill_past_binding(draws, *last, frame.characters);
  plan_.raster_rect = glm::vec4(1.0f, 1.0f, 0.0f, 0.0f);
  for (const points::TriangleDraw& d : draws) {
    const points::MeshFootprint mesh = footprint(d, outline_views);
    const double texels = frame.views.empty() ? 0.0 : points::price_mesh(mesh, views, costs).texels;
    if (plan_.raster.at(d.draw_item)) {
      grow_footprint(plan_.raster_rect, d, frame);
      ++plan_.raster_meshes;
      plan_.raster_triangles += mesh.raster_triangles;
      plan_.raster_texels += texels;
    } else {
      ++plan_.point_meshes;
      plan_.point_triangles += d.index_count / 3;
      plan_.point_texels += texels;
      plan_.point_draws.push_back(d);
    }
  }
  const double map_texels = static_cast<double>(frame.resolution) * frame.resolution;
  plan_.depth_maps = vir.raster_depth_maps && (plan_.raster_texels >= vir.raster_depth_coverage * map_texels ||
                                               !device_.features.core.fragmentStoresAndAtomics);
  return plan_;
}

// A static mesh whose vertices exceed one storage binding cannot be read by
// the point generation (its triangles index anywhere in them): it is drawn
// by the raster path into the same maps, as MVR draws it, and said once.
void HybridRaster::raster_unbindable_meshes(const points::VirSettings& vir, std::span<const points::TriangleDraw> draws) {
  const uint64_t limit = vir.max_vertex_binding_bytes ? vir.max_vertex_binding_bytes : device_.limits.maxStorageBufferRange;
  plan_.unbindable_meshes = 0;
  for (const points::TriangleDraw& d : draws) {
    if (d.skinned_vertices >= 0 || uint64_t(d.vertex_count) * PENUMBRA_VERTEX_STRIDE <= limit) continue;
    plan_.raster.at(d.draw_item) = 1;
    ++plan_.unbindable_meshes;
    if (unbindable_warned_.insert(d.mesh).second)
      PENUMBRA_WARN("vir: mesh %u: its %u vertices exceed one storage binding (%llu bytes): rasterized into the "
                    "VIR maps instead of made points",
                    d.mesh, d.vertex_count, static_cast<unsigned long long>(limit));
  }
}

// A point set past one storage binding drops the points that do not fit
// (PointSetStats::overflow_at_limit). Instead its largest point mesh is
// rasterized, one more each generation that still overflows (the counters
// arrive a frame or two late: a generation spills once), said once a mesh.
void HybridRaster::spill_past_binding(std::span<const points::TriangleDraw> draws, const points::PointStats& stats,
                                      std::span<const points::PointCharacter> characters) {
  // Whether a draw's triangles may be in set `name` ("dynamic" holds whichever characters moved).
  auto in_set = [&](const points::TriangleDraw& d, const std::string& name) {
    const bool skinned = d.skinned_vertices >= 0;
    if (name == "static" || name == "dynamic") return skinned == (name == "dynamic");
    return skinned && points::point_set_name(true, d.character, characters) == name;
  };
  std::vector<std::pair<std::string, const points::PointSetStats*>> sets = {{"static", &stats.static_set}};
  for (const points::NamedPointSetStats& set : stats.dynamic_sets) sets.emplace_back(set.name, &set.stats);
  for (const auto& [name, stats_of_set] : sets) {
    const points::PointSetStats& set = *stats_of_set;
    uint64_t& spilled_at = spilled_at_generation_[name];
    if (!set.exists || !set.overflow_at_limit || set.generations <= spilled_at) continue;
    const points::TriangleDraw* largest = nullptr;
    for (const points::TriangleDraw& d : draws)
      if (in_set(d, name) && !plan_.raster.at(d.draw_item) && !spilled_.count(d.mesh) &&
          (!largest || d.index_count > largest->index_count))
        largest = &d;
    if (!largest) continue;
    spilled_.insert(largest->mesh);
    spilled_at = set.generations;
    PENUMBRA_WARN("vir: the %s point set is past one storage binding (%llu dropped): mesh %u (%u triangles) rasterized "
                  "into the maps instead",
                  name.c_str(), static_cast<unsigned long long>(set.overflow()), largest->mesh,
                  largest->index_count / 3);
  }
  plan_.spilled_meshes = 0;
  for (const points::TriangleDraw& d : draws)
    if (spilled_.count(d.mesh) && !plan_.raster.at(d.draw_item)) {
      plan_.raster.at(d.draw_item) = 1;
      ++plan_.spilled_meshes;
    }
}

HybridRaster::Maps HybridRaster::add_pass(fg::FrameGraph& graph, fg::ImageHandle points_maps, const SceneInputs& scene,
                                          const DrawScene& draw, const BufferRange& views, DescriptorArena* arena,
                                          uint32_t view_count, uint32_t resolution,
                                          std::vector<VkImageView>* layer_views) {
  if (plan_.raster_meshes == 0) {
    if (key_ != 0) graph.skip_pass("vir_raster_meshes", "hybrid: the cost model chose points for every mesh");
    return {points_maps, {}};
  }
  if (plan_.depth_maps)
    return {points_maps, add_depth_pass(graph, scene, draw, views, arena, view_count, resolution, layer_views)};
  return {add_atomic_pass(graph, points_maps, scene, draw, views, arena, view_count, resolution), {}};
}

fg::ImageHandle HybridRaster::add_depth_pass(fg::FrameGraph& graph, const SceneInputs& scene, const DrawScene& draw,
                                             const BufferRange& views, DescriptorArena* arena, uint32_t view_count,
                                             uint32_t resolution, std::vector<VkImageView>* layer_views) {
  struct Raster { SceneInputs scene; fg::ImageHandle depth; };
  const BufferRange view_buffer = views;  // by value: the ring's piece outlives the call, not the reference
  const Raster& pass = graph.add_pass<Raster>(
      "vir_raster_meshes",
      [&](PassBuilder& b, Raster& d) {
        d.scene = read_scene(b, scene, Stage::Vertex);
        fg::ImageDesc desc{resolution, resolution, view_count, fg::Format::D32F};
        desc.array_view = true;  // the resolve indexes layers, also when there is one
        d.depth = b.write(b.create_image("vir_raster_depth", desc), Use::DepthAttachmentWrite);
      },
      [this, view_buffer, arena, view_count, resolution, draw, layer_views, only = plan_.raster,
       views = plan_.views](const Raster& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const Image& image = ctx.image(d.depth);
        const std::vector<VkBuffer> skinned = skinned_buffers(d.scene, ctx);
        const DescriptorWrite write = buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, view_buffer);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_pipeline_);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, descriptors_, std::span(&write, 1),
                         arena);
        // As MVR draws its maps: one depth-only render pass per view, each
        // outline at the level the plan priced (points::choose_outline).
        for (uint32_t v = 0; v < view_count; ++v) {
          layer_views->push_back(create_layer_view(device_, image, v));
          begin_depth_rendering(cmd, layer_views->back(), resolution, 1);
          draw(cmd, layout_, skinned, glm::uvec4(0u, v, 0u, 0u), 1,
               DrawSubset{only, true, &views});
          vkCmdEndRendering(cmd);
        }
      });
  return pass.depth;
}

fg::ImageHandle HybridRaster::add_atomic_pass(fg::FrameGraph& graph, fg::ImageHandle maps, const SceneInputs& scene,
                                              const DrawScene& draw, const BufferRange& views, DescriptorArena* arena,
                                              uint32_t view_count, uint32_t resolution) {
  struct Raster { SceneInputs scene; fg::ImageHandle maps; };
  const BufferRange view_buffer = views;  // by value: the ring's piece outlives the call, not the reference
  const Raster& pass = graph.add_pass<Raster>(
      "vir_raster_meshes",
      [&](PassBuilder& b, Raster& d) {
        d.scene = read_scene(b, scene, Stage::Vertex);
        d.maps = b.write(maps, Use::StorageWrite, Stage::Fragment);
      },
      [this, view_buffer, arena, view_count, resolution, draw, only = plan_.raster, views = plan_.views](
          const Raster& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        // No attachments: the fragments' output is the atomic min into the maps.
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, {resolution, resolution}};
        rendering.layerCount = 1;
        vkCmdBeginRendering(cmd, &rendering);
        set_square_viewport(cmd, resolution);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        const std::array<DescriptorWrite, 2> writes = {
            buffer_descriptor(device_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, view_buffer),
            image_descriptor(4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.maps).view,
                             VK_IMAGE_LAYOUT_GENERAL)};
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, descriptors_, writes, arena);
        // Instance v of each outline draws view v, at the level the plan priced.
        draw(cmd, layout_, skinned_buffers(d.scene, ctx), glm::uvec4(0u), view_count, DrawSubset{only, true, &views});
        vkCmdEndRendering(cmd);
      });
  return pass.maps;
}

fg::ImageHandle HybridRaster::merged(fg::FrameGraph& graph, const Maps& maps, DescriptorArena* arena,
                                     VkSampler nearest) {
  if (!maps.raster_depth.valid()) return maps.points;
  struct Merge { fg::ImageHandle points, depth, merged; };
  const fg::ImageDesc desc = graph.desc(maps.points);
  const Merge& pass = graph.add_pass<Merge>(
      "vir_merge_raster_depth",
      [&](PassBuilder& b, Merge& d) {
        d.points = b.read(maps.points, Use::StorageRead, Stage::Compute);
        d.depth = b.read(maps.raster_depth, Use::SampledRead, Stage::Compute);
        d.merged = b.write(b.create_image("vir_merged_maps", desc), Use::StorageWrite, Stage::Compute);
      },
      [this, arena, nearest, desc](const Merge& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const std::array<DescriptorWrite, 3> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.points).view,
                             VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest),
            image_descriptor(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.merged).view,
                             VK_IMAGE_LAYOUT_GENERAL)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, merge_pipeline_);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, merge_layout_, 0, merge_descriptors_, writes,
                         arena);
        vkCmdDispatch(cmd, (desc.width + 7) / 8, (desc.height + 7) / 8, desc.layers);
      });
  return pass.merged;
}

}  // namespace penumbra::render
