#include "gpu/device.h"

#include <algorithm>

#include <GLFW/glfw3.h>

#include "core/log.h"
#include "gpu/device_setup.h"
#include "gpu/vk_check.h"

namespace penumbra {
namespace {

const char* type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

void log_summary(const Device& d) {
  const DeviceLimits& l = d.limits;
  PENUMBRA_INFO(
      "gpu: %s (%s, Vulkan %u.%u.%u), storage range %u MiB, %u layers, 2D %u, %u views, push %u B, workgroups %u, "
      "subgroup %u, timestamps %.3g ns/%u bits, push descriptors %s, conservative raster %s, %zu optional features, "
      "validation %s",
      d.properties.deviceName, type_name(d.properties.deviceType), VK_API_VERSION_MAJOR(d.properties.apiVersion),
      VK_API_VERSION_MINOR(d.properties.apiVersion), VK_API_VERSION_PATCH(d.properties.apiVersion),
      l.maxStorageBufferRange >> 20, l.maxImageArrayLayers, l.maxImageDimension2D, l.maxMultiviewViewCount,
      l.maxPushConstantsSize, l.maxComputeWorkGroupCount[0], l.subgroupSize, static_cast<double>(l.timestampPeriod),
      l.timestampValidBits, d.extensions.push_descriptor ? "yes" : "no", l.conservativeRasterization ? "yes" : "no",
      d.features.optional_enabled.size(),
      d.sync_validation_enabled ? "on+sync" : (d.validation_enabled ? "on" : "off"));
}

Status create_logical_device(Device& d, const DeviceOptions& options) {
  std::vector<const char*> extensions;
  if (d.surface) {
    extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    d.extensions.swapchain = true;
  }
  if (options.use_push_descriptors && detail::has_device_extension(d.physical_device, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
    d.extensions.push_descriptor = true;
  }
  if (detail::has_device_extension(d.physical_device, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME)) {
    extensions.push_back(VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
    d.extensions.memory_budget = true;
  }
  if (detail::has_device_extension(d.physical_device, VK_EXT_CONSERVATIVE_RASTERIZATION_EXTENSION_NAME)) {
    extensions.push_back(VK_EXT_CONSERVATIVE_RASTERIZATION_EXTENSION_NAME);
    d.extensions.conservative_rasterization = true;
  }

  detail::FeatureChain enabled;
  detail::choose_features(d.physical_device, enabled, d.features);

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = d.queue_family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &enabled.features2;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK_RESULT(vkCreateDevice(d.physical_device, &info, nullptr, &d.device));
  vkGetDeviceQueue(d.device, d.queue_family, 0, &d.queue);

  if (d.extensions.push_descriptor) {
    d.fn.cmd_push_descriptor_set =
        reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(d.device, "vkCmdPushDescriptorSetKHR"));
    if (!d.fn.cmd_push_descriptor_set) d.extensions.push_descriptor = false;  // fall back to descriptor pools
  }

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = d.queue_family;
  VK_CHECK(vkCreateCommandPool(d.device, &pool, nullptr, &d.command_pool));
  return Ok{};
}

}  // namespace

Result<std::unique_ptr<Device>> create_device(const DeviceOptions& options) {
  auto device = std::make_unique<Device>();  // heap first: the messenger keeps &device->validation
  Device& d = *device;
  if (Status s = detail::create_instance(d, options); !s) return s.error();

  if (options.window) {
    d.window = options.window;
    VK_CHECK_RESULT(glfwCreateWindowSurface(d.instance, options.window, nullptr, &d.surface));
  }

  auto choice = detail::choose_physical_device(d.instance, d.surface, options.device_name);
  if (!choice) return choice.error();
  d.physical_device = choice.value().physical_device;
  d.queue_family = choice.value().queue_family;
  vkGetPhysicalDeviceProperties(d.physical_device, &d.properties);
  vkGetPhysicalDeviceMemoryProperties(d.physical_device, &d.memory_properties);

  if (Status s = create_logical_device(d, options); !s) return s.error();
  d.limits = detail::read_limits(d.physical_device, d.queue_family, d.extensions.push_descriptor,
                                 d.extensions.conservative_rasterization);
  log_summary(d);
  return device;
}

int largest_device_local_heap_index(const Device& device) {
  int largest = -1;
  const VkPhysicalDeviceMemoryProperties& memory = device.memory_properties;
  for (uint32_t h = 0; h < memory.memoryHeapCount; ++h)
    if ((memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) &&
        (largest < 0 || memory.memoryHeaps[h].size > memory.memoryHeaps[largest].size))
      largest = int(h);
  return largest;
}

uint64_t largest_device_local_heap(const Device& device) {
  const int heap = largest_device_local_heap_index(device);
  return heap < 0 ? 0 : device.memory_properties.memoryHeaps[heap].size;
}

void destroy_device(Device& d) {
  if (d.device) {
    VK_CHECK(vkDeviceWaitIdle(d.device));
    if (d.command_pool) vkDestroyCommandPool(d.device, d.command_pool, nullptr);
    vkDestroyDevice(d.device, nullptr);
  }
  d.command_pool = VK_NULL_HANDLE;
  d.device = VK_NULL_HANDLE;
  d.queue = VK_NULL_HANDLE;
  if (d.surface) vkDestroySurfaceKHR(d.instance, d.surface, nullptr);
  d.surface = VK_NULL_HANDLE;
  if (d.messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(d.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(d.instance, d.messenger, nullptr);
  }
  d.messenger = VK_NULL_HANDLE;
  if (d.instance) vkDestroyInstance(d.instance, nullptr);
  d.instance = VK_NULL_HANDLE;
  d.fn = {};
}

Device::~Device() { destroy_device(*this); }

std::vector<std::string> Device::validation_errors() const {
  std::lock_guard lock(validation.mutex);
  return validation.first_errors;
}

void Device::reset_validation_counts() {
  std::lock_guard lock(validation.mutex);
  validation.errors = 0;
  validation.warnings = 0;
  validation.first_errors.clear();
}

}  // namespace penumbra
