// Physical device choice and the limits read from it once at start-up.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <vector>

#include "gpu/device_setup.h"
#include "gpu/vk_check.h"

namespace penumbra::detail {
namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

// A family with graphics and compute (and present to `surface` when given);
// false when the device has none.
bool find_queue_family(VkPhysicalDevice physical_device, VkSurfaceKHR surface, uint32_t& family) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &count, families.data());
  const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & needed) != needed) continue;
    if (surface) {
      VkBool32 present = VK_FALSE;
      VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(physical_device, i, surface, &present));
      if (!present) continue;
    }
    family = i;
    return true;
  }
  return false;
}

// Empty when `physical_device` can run the engine, else why not.
std::string unsuitable_reason(VkPhysicalDevice physical_device, VkSurfaceKHR surface, uint32_t& family) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_device, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) return "supports Vulkan 1." + std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + ", not 1.3";
  std::string missing = missing_required_features(physical_device);
  if (!missing.empty()) return "lacks required features " + missing;
  if (surface && !has_device_extension(physical_device, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) return "lacks VK_KHR_swapchain";
  if (!find_queue_family(physical_device, surface, family))
    return surface ? "has no queue family with graphics, compute and present" : "has no queue family with graphics and compute";
  return {};
}

}  // namespace

bool has_device_extension(VkPhysicalDevice physical_device, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_device, nullptr, &count, extensions.data()));
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

Result<PhysicalDeviceChoice> choose_physical_device(VkInstance instance, VkSurfaceKHR surface,
                                                    const std::string& name_filter) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
  if (devices.empty()) return Error{"no Vulkan device found (is mesa-vulkan-drivers installed?)"};

  std::string available;  // "'llvmpipe (...)', '...'" for messages
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    available += (available.empty() ? "'" : ", '") + std::string(p.deviceName) + "'";
  }

  PhysicalDeviceChoice best;
  int best_rank = -1;
  std::string rejections;
  const std::string wanted = lowercase(name_filter);
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    if (!wanted.empty() && lowercase(p.deviceName).find(wanted) == std::string::npos) continue;
    uint32_t family = 0;
    std::string reason = unsuitable_reason(d, surface, family);
    if (!reason.empty()) {
      rejections += std::string(rejections.empty() ? "" : "; ") + "'" + p.deviceName + "' " + reason;
      continue;
    }
    // Strictly greater: among equals the first enumerated wins, deterministically.
    if (type_rank(p.deviceType) > best_rank) {
      best_rank = type_rank(p.deviceType);
      best = {d, family};
    }
  }
  if (best.physical_device) return best;
  if (!wanted.empty() && rejections.empty())
    return Error{"no Vulkan device name contains '" + name_filter + "'; available: " + available};
  return Error{"no suitable Vulkan device: " + rejections};
}

DeviceLimits read_limits(VkPhysicalDevice physical_device, uint32_t queue_family, bool push_descriptor,
                         bool conservative_rasterization) {
  VkPhysicalDevicePushDescriptorPropertiesKHR push{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PUSH_DESCRIPTOR_PROPERTIES_KHR};
  VkPhysicalDeviceVulkan13Properties vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES};
  VkPhysicalDeviceVulkan11Properties vulkan11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  properties2.pNext = &vulkan11;
  vulkan11.pNext = &vulkan13;
  // Chain an extension's struct only where the device has the extension.
  if (push_descriptor) vulkan13.pNext = &push;
  vkGetPhysicalDeviceProperties2(physical_device, &properties2);
  const VkPhysicalDeviceLimits& l = properties2.properties.limits;

  DeviceLimits limits;
  limits.maxStorageBufferRange = l.maxStorageBufferRange;
  limits.maxUniformBufferRange = l.maxUniformBufferRange;
  limits.maxBufferSize = vulkan13.maxBufferSize;
  for (int i = 0; i < 3; ++i) {
    limits.maxComputeWorkGroupCount[i] = l.maxComputeWorkGroupCount[i];
    limits.maxComputeWorkGroupSize[i] = l.maxComputeWorkGroupSize[i];
  }
  limits.maxComputeWorkGroupInvocations = l.maxComputeWorkGroupInvocations;
  limits.maxComputeSharedMemorySize = l.maxComputeSharedMemorySize;
  limits.maxImageArrayLayers = l.maxImageArrayLayers;
  limits.maxImageDimension2D = l.maxImageDimension2D;
  limits.maxMultiviewViewCount = vulkan11.maxMultiviewViewCount;
  limits.maxPushConstantsSize = l.maxPushConstantsSize;
  limits.maxPushDescriptors = push_descriptor ? push.maxPushDescriptors : 0;
  limits.maxBoundDescriptorSets = l.maxBoundDescriptorSets;
  limits.maxColorAttachments = l.maxColorAttachments;
  limits.maxMemoryAllocationCount = l.maxMemoryAllocationCount;
  limits.subgroupSize = vulkan11.subgroupSize;
  limits.minStorageBufferOffsetAlignment = l.minStorageBufferOffsetAlignment;
  limits.minUniformBufferOffsetAlignment = l.minUniformBufferOffsetAlignment;
  limits.nonCoherentAtomSize = l.nonCoherentAtomSize;
  limits.timestampPeriod = l.timestampPeriod;
  limits.timestampComputeAndGraphics = l.timestampComputeAndGraphics == VK_TRUE;
  limits.conservativeRasterization = conservative_rasterization;

  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &count, families.data());
  limits.timestampValidBits = families.at(queue_family).timestampValidBits;
  return limits;
}

}  // namespace penumbra::detail
