// Which device features the engine requires, and which optional ones it takes
// when present. Callers check DeviceFeatures before using an optional one.
#include <vector>

#include "gpu/device_setup.h"

namespace penumbra::detail {
namespace {

struct FeatureRef {
  const char* name;
  VkBool32* have;
  VkBool32* want;
};

#define PENUMBRA_CORE(f) FeatureRef{#f, &have.features2.features.f, &want.features2.features.f}
#define PENUMBRA_V11(f) FeatureRef{#f, &have.vulkan11.f, &want.vulkan11.f}
#define PENUMBRA_V12(f) FeatureRef{#f, &have.vulkan12.f, &want.vulkan12.f}
#define PENUMBRA_V13(f) FeatureRef{#f, &have.vulkan13.f, &want.vulkan13.f}

// Frame pacing needs timeline semaphores; every pass records with dynamic
// rendering and synchronization2 barriers.
std::vector<FeatureRef> required_features(FeatureChain& have, FeatureChain& want) {
  return {PENUMBRA_V13(dynamicRendering), PENUMBRA_V13(synchronization2), PENUMBRA_V12(timelineSemaphore)};
}

// Taken when present. Point generation writes buffers from vertex, geometry
// and fragment stages; splatting and culling use 64-bit ints and indirect
// draws; multiview serves MVR.
std::vector<FeatureRef> optional_features(FeatureChain& have, FeatureChain& want) {
  return {
      PENUMBRA_CORE(geometryShader), PENUMBRA_CORE(shaderInt64), PENUMBRA_CORE(shaderInt16),
      PENUMBRA_CORE(shaderFloat64), PENUMBRA_CORE(fillModeNonSolid), PENUMBRA_CORE(samplerAnisotropy),
      PENUMBRA_CORE(multiDrawIndirect), PENUMBRA_CORE(drawIndirectFirstInstance), PENUMBRA_CORE(depthClamp),
      PENUMBRA_CORE(depthBiasClamp), PENUMBRA_CORE(largePoints), PENUMBRA_CORE(wideLines),
      PENUMBRA_CORE(vertexPipelineStoresAndAtomics), PENUMBRA_CORE(fragmentStoresAndAtomics),
      PENUMBRA_CORE(shaderStorageImageWriteWithoutFormat), PENUMBRA_CORE(shaderStorageImageReadWithoutFormat),
      PENUMBRA_CORE(shaderStorageImageExtendedFormats), PENUMBRA_CORE(independentBlend),
      PENUMBRA_CORE(imageCubeArray), PENUMBRA_CORE(shaderClipDistance), PENUMBRA_CORE(pipelineStatisticsQuery),
      PENUMBRA_V11(multiview), PENUMBRA_V11(shaderDrawParameters), PENUMBRA_V11(storageBuffer16BitAccess),
      PENUMBRA_V12(bufferDeviceAddress), PENUMBRA_V12(scalarBlockLayout), PENUMBRA_V12(hostQueryReset),
      PENUMBRA_V12(drawIndirectCount), PENUMBRA_V12(shaderInt8), PENUMBRA_V12(storageBuffer8BitAccess),
      PENUMBRA_V12(shaderBufferInt64Atomics), PENUMBRA_V12(shaderOutputLayer), PENUMBRA_V12(shaderOutputViewportIndex),
      PENUMBRA_V12(samplerFilterMinmax), PENUMBRA_V12(descriptorIndexing), PENUMBRA_V12(runtimeDescriptorArray),
      PENUMBRA_V12(descriptorBindingPartiallyBound), PENUMBRA_V12(shaderSampledImageArrayNonUniformIndexing),
      PENUMBRA_V12(shaderStorageImageArrayNonUniformIndexing), PENUMBRA_V12(shaderStorageBufferArrayNonUniformIndexing),
      PENUMBRA_V13(maintenance4), PENUMBRA_V13(shaderDemoteToHelperInvocation), PENUMBRA_V13(subgroupSizeControl),
      PENUMBRA_V13(computeFullSubgroups),
  };
}

#undef PENUMBRA_CORE
#undef PENUMBRA_V11
#undef PENUMBRA_V12
#undef PENUMBRA_V13

}  // namespace

std::string missing_required_features(VkPhysicalDevice physical_device) {
  FeatureChain have;
  FeatureChain want;
  vkGetPhysicalDeviceFeatures2(physical_device, &have.features2);
  std::string missing;
  for (const FeatureRef& f : required_features(have, want))
    if (!*f.have) missing += std::string(missing.empty() ? "" : ", ") + f.name;
  return missing;
}

void choose_features(VkPhysicalDevice physical_device, FeatureChain& enabled, DeviceFeatures& record) {
  FeatureChain have;
  vkGetPhysicalDeviceFeatures2(physical_device, &have.features2);
  for (const FeatureRef& f : required_features(have, enabled)) *f.want = VK_TRUE;
  record.optional_enabled.clear();
  record.optional_missing.clear();
  for (const FeatureRef& f : optional_features(have, enabled)) {
    *f.want = *f.have;
    (*f.have ? record.optional_enabled : record.optional_missing).emplace_back(f.name);
  }
  record.core = enabled.features2.features;
  record.vulkan11 = enabled.vulkan11;
  record.vulkan12 = enabled.vulkan12;
  record.vulkan13 = enabled.vulkan13;
  record.vulkan11.pNext = record.vulkan12.pNext = record.vulkan13.pNext = nullptr;
}

}  // namespace penumbra::detail
