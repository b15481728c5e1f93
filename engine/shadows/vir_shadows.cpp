#include "shadows/vir_shadows.h"

#include "fg_vulkan/vulkan_backend.h"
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
  auto resolve = points::VirResolve::create(device);
  if (!resolve) return resolve.error();
  vir->resolve_ = std::move(resolve.value());
  auto sampling_view = points::SamplingView::create(device);
  if (!sampling_view) return sampling_view.error();
  vir->sampling_view_ = std::move(sampling_view.value());
  return vir;
}

VirShadows::~VirShadows() = default;

Status VirShadows::check(const ShadowSettings& settings) const {
  if (Status fits = vir_->check_settings(settings.vir); !fits) return fits;
  if (settings.vir.hybrid)
    if (Status fits = HybridRaster::supported(device_, settings.vir.raster_depth_maps); !fits) return fits;
  return Ok{};
}

namespace {

points::VirFrame vir_frame_of(const ShadowMapsFrame& frame) {
  const AreaShadowPacket& area = frame.packet.area;
  return {area.settings.vir, area.settings.resolution, area.shape, area.views,
          glm::dvec3(frame.packet.world.camera_position), frame.packet.characters, frame.slot.resources};
}

}  // namespace

ShadowPoints VirShadows::add_points(ShadowMapsFrame& frame) {
  const points::VirFrame vir_frame = vir_frame_of(frame);
  const HybridPlan& plan = hybrid_->plan(vir_frame, frame.triangles, frame.packet.draws.size(), &vir_->stats());
  frame.uniforms.raster_rect = plan.raster_rect;
  const SceneInputs& scene = frame.scene;
  return {vir_->add_point_sets(frame.graph, vir_frame, frame.slot_index,
                               {scene.vertices, scene.indices, scene.skinned}, plan.point_draws)};
}

ShadowMapSet VirShadows::add_maps(ShadowMapsFrame& frame, const ShadowPoints& points) {
  const AreaShadowPacket& area = frame.packet.area;
  const HybridPlan& plan = hybrid_->last_plan();
  // The hybrid's raster meshes are drawn after the points (the atomic form
  // writes the same maps by atomic min: the order does not change a bit).
  // The atomic form draws into the points' maps, which must then be this
  // frame's copy of the kept static maps, not the kept maps themselves.
  const bool atomic_raster = plan.raster_meshes > 0 && !plan.depth_maps;
  const SceneInputs& scene = frame.scene;
  const points::VirPoints::Outputs outputs = vir_->add_splat_passes(frame.graph, vir_frame_of(frame), frame.slot_index,
                                                                    points.vir, frame.slot.views, atomic_raster);
  const HybridRaster::Maps maps =
      hybrid_->add_pass(frame.graph, outputs.maps, scene, frame.draw, frame.slot.views, frame.slot.arena(),
                        static_cast<uint32_t>(area.views.size()), area.settings.resolution, &frame.slot.layer_views);
  ShadowMapSet set;
  set.splatted = true;
  set.maps = maps.points;
  set.raster_depth = maps.raster_depth;
  // What reads the maps whole sees one array with the raster meshes in it.
  set.whole = hybrid_->merged(frame.graph, maps, frame.slot.arena(), resolve_->nearest());
  if (outputs.counts.valid()) set.sampling_view = add_sampling_view(frame, outputs.counts);
  return set;
}

// The sampling-rate view (points/resolve/sampling_view.h): view 0 rasterized
// here for its coverage, then coloured against the point counts.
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
  return sampling_view_->add_pass(frame.graph, counts, coverage.depth, mode, resolution, slot->arena());
}

fg::ImageHandle VirShadows::add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) {
  points::ResolveInputs in;
  in.depth = depth;
  in.maps = maps.maps;
  in.raster_depth = maps.raster_depth;
  in.views = frame.slot.views;
  in.view_count = frame.packet.area.views.size();
  in.uniforms = frame.slot.resolve;
  in.arena = frame.slot.arena();
  in.width = frame.width;
  in.height = frame.height;
  return resolve_->add_passes(frame.graph, in, frame.packet.area.settings.vir);
}

}  // namespace penumbra::render
