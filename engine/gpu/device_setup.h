#pragma once
// Steps of create_device (device.cpp), split out to keep each file short.
// Internal to gpu/: other modules call create_device.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "core/result.h"
#include "gpu/device.h"

namespace penumbra::detail {

// Instance with the layers and extensions `options` asks for, the debug
// messenger feeding device.validation, and the debug-utils entry points.
Status create_instance(Device& device, const DeviceOptions& options);

struct PhysicalDeviceChoice {
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
};
// By name (case-insensitive substring) when given, else discrete > integrated
// > virtual > CPU among the devices that meet the requirements.
Result<PhysicalDeviceChoice> choose_physical_device(VkInstance instance, VkSurfaceKHR surface,
                                                    const std::string& name_filter);

bool has_device_extension(VkPhysicalDevice physical_device, const char* name);

// Empty when the device has every required feature, else their names.
std::string missing_required_features(VkPhysicalDevice physical_device);

// Required features plus every optional one the device has. The returned
// chain is linked (features2 -> 1.1 -> 1.2 -> 1.3) for VkDeviceCreateInfo.
struct FeatureChain {
  VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan11Features vulkan11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features vulkan12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  FeatureChain() { link(); }
  FeatureChain(const FeatureChain&) = delete;
  FeatureChain& operator=(const FeatureChain&) = delete;
  void link() {
    features2.pNext = &vulkan11;
    vulkan11.pNext = &vulkan12;
    vulkan12.pNext = &vulkan13;
    vulkan13.pNext = nullptr;
  }
};
void choose_features(VkPhysicalDevice physical_device, FeatureChain& enabled, DeviceFeatures& record);

DeviceLimits read_limits(VkPhysicalDevice physical_device, uint32_t queue_family, bool push_descriptor,
                         bool conservative_rasterization);

}  // namespace penumbra::detail
