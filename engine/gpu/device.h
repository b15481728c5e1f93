#pragma once
// The Vulkan instance, the one physical device the engine runs on and its
// logical device with one graphics+compute queue. Everything else in gpu/
// takes a `const Device&`. Headless by default (offscreen images only); pass a
// GLFW window to get a surface, present support and VK_KHR_swapchain.
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/result.h"
#include "gpu/memory.h"

struct GLFWwindow;

namespace penumbra {

struct DeviceOptions {
  bool validate = false;         // VK_LAYER_KHRONOS_validation + a debug messenger that counts errors
  bool sync_validation = false;  // also synchronization validation (implies validate)
  std::string device_name;       // case-insensitive substring of the device name; empty: best by type
  bool headless = true;          // informational; a set `window` makes the device windowed
  GLFWwindow* window = nullptr;  // windowed when set (glfwInit done and the window made by the caller)
  // false forces the descriptor-pool path even where VK_KHR_push_descriptor exists,
  // so tests can exercise the fallback on lavapipe.
  bool use_push_descriptors = true;
};

// Limits read once at start-up; names follow the Vulkan spec so they can be
// looked up there. Sizes the engine must respect (DESIGN.md "Limits that bite").
struct DeviceLimits {
  uint32_t maxStorageBufferRange = 0;
  uint32_t maxUniformBufferRange = 0;
  VkDeviceSize maxBufferSize = 0;  // Vulkan 1.3 (maintenance4)
  uint32_t maxComputeWorkGroupCount[3] = {};
  uint32_t maxComputeWorkGroupSize[3] = {};
  uint32_t maxComputeWorkGroupInvocations = 0;
  uint32_t maxComputeSharedMemorySize = 0;
  uint32_t maxImageArrayLayers = 0;
  uint32_t maxImageDimension2D = 0;
  uint32_t maxMultiviewViewCount = 0;
  uint32_t maxPushConstantsSize = 0;
  uint32_t maxPushDescriptors = 0;  // 0 without VK_KHR_push_descriptor
  uint32_t maxBoundDescriptorSets = 0;
  uint32_t maxColorAttachments = 0;
  uint32_t maxMemoryAllocationCount = 0;
  uint32_t subgroupSize = 0;
  VkDeviceSize minStorageBufferOffsetAlignment = 0;
  VkDeviceSize minUniformBufferOffsetAlignment = 0;
  VkDeviceSize nonCoherentAtomSize = 0;
  float timestampPeriod = 0.0f;  // nanoseconds per timestamp tick
  bool timestampComputeAndGraphics = false;
  uint32_t timestampValidBits = 0;  // of the queue family in use; 0: no timestamps
  bool conservativeRasterization = false;  // VK_EXT_conservative_rasterization present (and enabled)
};

// The features enabled on the VkDevice (pNext pointers cleared). Required:
// dynamicRendering, synchronization2, timelineSemaphore. Every optional
// feature in features.cpp's table is enabled when the device has it.
struct DeviceFeatures {
  VkPhysicalDeviceFeatures core{};
  VkPhysicalDeviceVulkan11Features vulkan11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features vulkan12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  std::vector<std::string> optional_enabled;  // names of the optional ones enabled, for logs
  std::vector<std::string> optional_missing;
};

struct DeviceExtensions {
  bool debug_utils = false;     // instance: labels and object names work
  bool swapchain = false;
  bool push_descriptor = false; // present and in use (see DeviceOptions::use_push_descriptors)
  bool conservative_rasterization = false;
  bool memory_budget = false;   // VK_EXT_memory_budget: gpu/memory.h reports the driver's budget
};

// Written by the debug messenger, which may run on any thread.
struct ValidationLog {
  std::atomic<uint32_t> errors{0};
  std::atomic<uint32_t> warnings{0};
  mutable std::mutex mutex;
  std::vector<std::string> first_errors;  // the first few, for test failure messages
};

// Extension entry points, null where unavailable (the helpers then do nothing).
struct DeviceFunctions {
  PFN_vkCmdBeginDebugUtilsLabelEXT cmd_begin_label = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT cmd_end_label = nullptr;
  PFN_vkCmdInsertDebugUtilsLabelEXT cmd_insert_label = nullptr;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name = nullptr;
  PFN_vkCmdPushDescriptorSetKHR cmd_push_descriptor_set = nullptr;
};

struct Device {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkSurfaceKHR surface = VK_NULL_HANDLE;  // windowed only
  GLFWwindow* window = nullptr;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;  // graphics + compute (+ present when windowed)
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool command_pool = VK_NULL_HANDLE;  // resettable buffers; one thread records from it

  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory_properties{};
  DeviceLimits limits;
  DeviceFeatures features;
  DeviceExtensions extensions;
  DeviceFunctions fn;
  bool validation_enabled = false;
  bool sync_validation_enabled = false;
  ValidationLog validation;
  mutable MemoryAccounting memory_use;  // gpu/memory.h's allocate_memory and free_memory keep it  // the messenger's user data: Device never moves (held by unique_ptr)

  uint32_t validation_error_count() const { return validation.errors.load(); }
  uint32_t validation_warning_count() const { return validation.warnings.load(); }
  std::vector<std::string> validation_errors() const;
  void reset_validation_counts();

  Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  ~Device();
};

// Errors (user tier): Vulkan 1.3 missing, validation layer not installed, no
// device matching `device_name` (the message lists the available ones), a
// required feature missing, the window system refusing a surface.
Result<std::unique_ptr<Device>> create_device(const DeviceOptions& options);

// The largest DEVICE_LOCAL memory heap, in bytes (0 if none is reported):
// what one frame's images and buffers share.
uint64_t largest_device_local_heap(const Device& device);
int largest_device_local_heap_index(const Device& device);  // -1 if none

// Waits for the device to go idle and destroys everything in reverse order;
// idempotent. ~Device calls it. Call it yourself to see messages the layer
// emits at destruction (leaked objects) in the counters before they go away.
void destroy_device(Device& device);

}  // namespace penumbra
