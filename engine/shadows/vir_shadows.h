#pragma once
// VIR as an area-light technique: the engine/points module does the work
// (points::VirPoints: the point sets, their generation, culling and splat;
// points::VirResolve: the resolve that traces every resolve_stride()-th
// pixel and fills in the rest; points::SamplingView); this adapter adds the
// hybrid's raster meshes beside the points (hybrid_raster.h) and, for the
// sampling-rate view, view 0 rasterized for its coverage.
#include <cstdint>
#include <memory>

#include "points/resolve/sampling_view.h"
#include "points/resolve/vir_resolve.h"
#include "shadows/hybrid_raster.h"
#include "shadows/raster_maps.h"
#include "shadows/shadow_technique.h"

namespace penumbra::render {

class VirShadows : public AreaShadowTechnique {
 public:
  // `maps` (the serial raster pipeline, for the sampling view's coverage) outlives this.
  static Result<std::unique_ptr<VirShadows>> create(Device& device, const RasterMaps& maps, uint32_t frames_in_flight);
  ~VirShadows() override;

  Status check(const ShadowSettings& settings) const override;
  // The hybrid's plan (which meshes become points; its raster rectangle
  // into the frame's resolve uniforms) and the point sets of its point meshes.
  ShadowPoints add_points(ShadowMapsFrame& frame) override;
  // The points' splat, the hybrid's raster meshes beside it, the merged maps
  // and the sampling-rate view; under this frame's plan (add_points).
  ShadowMapSet add_maps(ShadowMapsFrame& frame, const ShadowPoints& points) override;
  fg::ImageHandle add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) override;

  points::VirPoints& points() { return *vir_; }
  // How the last frame split its meshes between raster and points.
  const HybridPlan& hybrid_plan() const { return hybrid_->last_plan(); }

 private:
  VirShadows(Device& device, const RasterMaps& maps) : device_(device), raster_maps_(maps) {}
  fg::ImageHandle add_sampling_view(ShadowMapsFrame& frame, fg::ImageHandle counts);

  Device& device_;
  const RasterMaps& raster_maps_;
  std::unique_ptr<points::VirPoints> vir_;
  std::unique_ptr<HybridRaster> hybrid_;  // VIR's raster meshes
  std::unique_ptr<points::VirResolve> resolve_;
  std::unique_ptr<points::SamplingView> sampling_view_;
};

}  // namespace penumbra::render
