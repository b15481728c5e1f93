#pragma once
// MVR, the accurate baseline (and its layered and multiview forms): V
// rasterized depth maps, one per light sample (raster_maps.h), and a resolve
// that averages V tests per pixel (resolve_mvr.comp): bilinear PCF per map
// (ShadowSettings::pcf) or one binary test.
#include <memory>

#include "shadows/raster_maps.h"
#include "shadows/shadow_technique.h"

namespace penumbra::render {

class MvrShadows : public AreaShadowTechnique {
 public:
  // `maps` and `resolve` are shared with PCSS and outlive this.
  static Result<std::unique_ptr<MvrShadows>> create(Device& device, RasterMaps& maps, const RasterResolve& resolve);
  ~MvrShadows() override;

  Status check(const ShadowSettings& settings) const override;
  ShadowMapSet add_maps(ShadowMapsFrame& frame, const ShadowPoints& points) override;
  fg::ImageHandle add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) override;

 private:
  MvrShadows(Device& device, RasterMaps& maps, const RasterResolve& resolve)
      : device_(device), maps_(maps), resolve_(resolve) {}
  Device& device_;
  RasterMaps& maps_;
  const RasterResolve& resolve_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;      // resolve_mvr.comp
  VkSampler compare_linear_ = VK_NULL_HANDLE;   // bilinear PCF
  VkSampler compare_nearest_ = VK_NULL_HANDLE;  // one binary test
};

}  // namespace penumbra::render
