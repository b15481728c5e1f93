#pragma once
// PCSS: one rasterized map from the light's centre (raster_maps.h), a
// blocker search and a filter of variable radius over Poisson disks
// (resolve_pcss.comp, specialized per sample counts), the light taken as the
// disk of the rectangle's area.
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "shadows/raster_maps.h"
#include "shadows/shadow_technique.h"

namespace penumbra::render {

class PcssShadows : public AreaShadowTechnique {
 public:
  static Result<std::unique_ptr<PcssShadows>> create(Device& device, RasterMaps& maps, const RasterResolve& resolve);
  ~PcssShadows() override;

  Status check(const ShadowSettings& settings) const override;
  // Also writes the two disks into the frame's resolve uniforms.
  ShadowMapSet add_maps(ShadowMapsFrame& frame, const ShadowPoints& points) override;
  fg::ImageHandle add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) override;

 private:
  PcssShadows(Device& device, RasterMaps& maps, const RasterResolve& resolve)
      : device_(device), maps_(maps), resolve_(resolve) {}
  // resolve_pcss.comp specialized for (blocker, filter) sample counts, made on first use.
  VkPipeline pipeline(uint32_t blocker_samples, uint32_t filter_samples);
  // The Poisson disks, made again only when the count or seed changes (dart
  // throwing is too slow to repeat every frame).
  struct Disk {
    uint32_t count = 0;
    uint64_t seed = 0;
    std::vector<glm::vec2> points;
  };
  static const std::vector<glm::vec2>& disk(Disk& cache, uint32_t count, uint64_t seed);

  Device& device_;
  RasterMaps& maps_;
  const RasterResolve& resolve_;
  VkShaderModule shader_ = VK_NULL_HANDLE;
  std::map<std::pair<uint32_t, uint32_t>, VkPipeline> pipelines_;
  VkSampler compare_nearest_ = VK_NULL_HANDLE;  // each filter tap one binary test
  Disk blocker_disk_, filter_disk_;
};

}  // namespace penumbra::render
