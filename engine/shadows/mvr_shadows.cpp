#include "shadows/mvr_shadows.h"

#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "shadows/area_shadows_detail.h"

namespace penumbra::render {

using namespace detail;

Result<std::unique_ptr<MvrShadows>> MvrShadows::create(Device& device, RasterMaps& maps, const RasterResolve& resolve) {
  std::unique_ptr<MvrShadows> mvr(new MvrShadows(device, maps, resolve));
  auto shader = load_shader(device, "resolve_mvr.comp");
  if (!shader) return shader.error();
  mvr->pipeline_ = create_compute_pipeline(device, resolve.layout(), shader.value());
  name_object(device, mvr->pipeline_, "shadow_resolve_mvr");
  vkDestroyShaderModule(device.device, shader.value(), nullptr);
  mvr->compare_linear_ = create_sampler(device, VK_FILTER_LINEAR, true);
  mvr->compare_nearest_ = create_sampler(device, VK_FILTER_NEAREST, true);
  return mvr;
}

MvrShadows::~MvrShadows() {
  vkDestroyPipeline(device_.device, pipeline_, nullptr);
  for (VkSampler s : {compare_linear_, compare_nearest_}) vkDestroySampler(device_.device, s, nullptr);
}

Status MvrShadows::check(const ShadowSettings& settings) const {
  return maps_.check(settings.technique, effective_view_count(settings));
}

ShadowMapSet MvrShadows::add_maps(ShadowMapsFrame& frame, const ShadowPoints&) {
  ShadowMapSet set;
  set.maps = set.whole = maps_.add_maps(frame);
  return set;
}

fg::ImageHandle MvrShadows::add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) {
  // PCF is the hardware's bilinear comparison, one tap per map.
  const VkSampler compare = frame.packet.area.settings.pcf ? compare_linear_ : compare_nearest_;
  return resolve_.add_pass(frame, depth, maps.maps, pipeline_, compare);
}

}  // namespace penumbra::render
