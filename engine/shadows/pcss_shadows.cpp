#include "shadows/pcss_shadows.h"

#include <algorithm>
#include <array>

#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "lights/poisson_disk.h"
#include "shadows/area_shadows_detail.h"

namespace penumbra::render {

using namespace detail;

Result<std::unique_ptr<PcssShadows>> PcssShadows::create(Device& device, RasterMaps& maps,
                                                         const RasterResolve& resolve) {
  std::unique_ptr<PcssShadows> pcss(new PcssShadows(device, maps, resolve));
  auto shader = load_shader(device, "resolve_pcss.comp");
  if (!shader) return shader.error();
  pcss->shader_ = shader.value();  // specialized per sample count on first use
  pcss->compare_nearest_ = create_sampler(device, VK_FILTER_NEAREST, true);
  return pcss;
}

PcssShadows::~PcssShadows() {
  for (auto& [counts, p] : pipelines_) vkDestroyPipeline(device_.device, p, nullptr);
  if (shader_) vkDestroyShaderModule(device_.device, shader_, nullptr);
  vkDestroySampler(device_.device, compare_nearest_, nullptr);
}

VkPipeline PcssShadows::pipeline(uint32_t blocker_samples, uint32_t filter_samples) {
  VkPipeline& pipeline = pipelines_[{blocker_samples, filter_samples}];
  if (pipeline) return pipeline;
  const std::array<uint32_t, 2> counts = {blocker_samples, filter_samples};
  const std::array<VkSpecializationMapEntry, 2> entries = {{{0, 0, sizeof(uint32_t)}, {1, sizeof(uint32_t), sizeof(uint32_t)}}};
  const VkSpecializationInfo specialization{static_cast<uint32_t>(entries.size()), entries.data(), sizeof(counts),
                                            counts.data()};
  pipeline = create_compute_pipeline(device_, resolve_.layout(), shader_, &specialization);
  name_object(device_, pipeline, "shadow_resolve_pcss");
  return pipeline;
}

const std::vector<glm::vec2>& PcssShadows::disk(Disk& cache, uint32_t count, uint64_t seed) {
  if (cache.points.empty() || cache.count != count || cache.seed != seed) cache = {count, seed, lights::poisson_disk(count, seed)};
  return cache.points;
}

Status PcssShadows::check(const ShadowSettings&) const { return Ok{}; }

ShadowMapSet PcssShadows::add_maps(ShadowMapsFrame& frame, const ShadowPoints&) {
  const AreaShadowPacket& area = frame.packet.area;
  const ShadowSettings& s = area.settings;
  const uint32_t blockers = std::clamp(s.pcss_blocker_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES});
  const uint32_t filters = std::clamp(s.pcss_filter_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES});
  shader::ResolveUniforms& u = frame.uniforms;
  u.pcss = glm::vec4(static_cast<float>(blockers), static_cast<float>(filters), equal_area_radius(area.shape), 0.0f);
  // Two independent disks, so blocker search and filter do not line up.
  const std::vector<glm::vec2>& blocker_disk = disk(blocker_disk_, blockers, s.seed);
  const std::vector<glm::vec2>& filter_disk = disk(filter_disk_, filters, s.seed + 1);
  for (uint32_t i = 0; i < PENUMBRA_MAX_POISSON_SAMPLES; ++i) {
    const glm::vec2 b = i < blockers ? blocker_disk[i] : glm::vec2(0.0f);
    const glm::vec2 f = i < filters ? filter_disk[i] : glm::vec2(0.0f);
    u.poisson[i] = glm::vec4(b, f);
  }
  ShadowMapSet set;
  set.maps = set.whole = maps_.add_maps(frame);
  return set;
}

fg::ImageHandle PcssShadows::add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) {
  const ShadowSettings& s = frame.packet.area.settings;
  const VkPipeline resolve = pipeline(std::clamp(s.pcss_blocker_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES}),
                                      std::clamp(s.pcss_filter_samples, 1u, uint32_t{PENUMBRA_MAX_POISSON_SAMPLES}));
  // PCSS filters with its own disk, so each tap is one binary test.
  return resolve_.add_pass(frame, depth, maps.maps, resolve, compare_nearest_);
}

}  // namespace penumbra::render
