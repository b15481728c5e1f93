#include "points/splat/splat_pipelines.h"

#include <string>

#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"

namespace penumbra::points {

Result<SplatPipelines> create_splat_pipelines(const Device& device, VkPipelineLayout layout, const char* shader_file) {
  auto shader = load_shader(device, shader_file);
  if (!shader) return shader.error();
  SplatPipelines pipelines;
  for (const VkBool32 read_first : {VK_TRUE, VK_FALSE}) {
    const VkSpecializationMapEntry entry{0, 0, sizeof(VkBool32)};
    const VkSpecializationInfo specialization{1, &entry, sizeof(read_first), &read_first};
    VkPipeline pipeline = create_compute_pipeline(device, layout, shader.value(), &specialization);
    const std::string name = std::string(shader_file) + (read_first ? " (read first)" : " (atomic only)");
    name_object(device, pipeline, name.c_str());
    (read_first ? pipelines.read_first : pipelines.atomic_only) = pipeline;
  }
  vkDestroyShaderModule(device.device, shader.value(), nullptr);
  return pipelines;
}

void destroy_splat_pipelines(const Device& device, SplatPipelines& pipelines) {
  vkDestroyPipeline(device.device, pipelines.read_first, nullptr);
  vkDestroyPipeline(device.device, pipelines.atomic_only, nullptr);
  pipelines = {};
}

bool reads_before_min(SplatRead read, const Device& device) {
  switch (read) {
    case SplatRead::ReadFirst: return true;
    case SplatRead::AtomicOnly: return false;
    case SplatRead::Auto: break;
  }
  return device.properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU;
}

}  // namespace penumbra::points
