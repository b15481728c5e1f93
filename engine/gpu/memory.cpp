#include "gpu/memory.h"

#include <algorithm>
#include <cstdio>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "gpu/buffer.h"
#include "gpu/device.h"
#include "gpu/vk_check.h"

namespace penumbra {

Allocation allocate_memory(const Device& device, const VkMemoryRequirements& requirements, VkMemoryPropertyFlags flags,
                           const void* next) {
  Allocation out;
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.pNext = next;
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = find_memory_type(device, requirements.memoryTypeBits, flags);
  VK_CHECK(vkAllocateMemory(device.device, &allocate, nullptr, &out.memory));
  out.size = requirements.size;
  out.memory_type = allocate.memoryTypeIndex;
  const uint32_t heap = device.memory_properties.memoryTypes[out.memory_type].heapIndex;
  const uint64_t now = device.memory_use.used[heap].fetch_add(out.size) + out.size;
  uint64_t peak = device.memory_use.peak[heap].load();
  while (now > peak && !device.memory_use.peak[heap].compare_exchange_weak(peak, now)) {
  }
  return out;
}

void free_memory(const Device& device, Allocation& allocation) {
  if (!allocation.memory) return;
  vkFreeMemory(device.device, allocation.memory, nullptr);  // unmaps implicitly
  device.memory_use.used[device.memory_properties.memoryTypes[allocation.memory_type].heapIndex].fetch_sub(allocation.size);
#ifdef __GLIBC__
  if (device.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU &&
      device.memory_use.freed_since_trim.fetch_add(allocation.size) + allocation.size >= kTrimAfterBytes) {
    device.memory_use.freed_since_trim = 0;
    ++device.memory_use.trims;
    malloc_trim(0);
  }
#endif
  allocation = {};
}

HeapReport device_local_heap_report(const Device& device) {
  HeapReport r;
  const int heap = largest_device_local_heap_index(device);
  if (heap < 0) return r;
  r.heap = uint32_t(heap);
  r.size = device.memory_properties.memoryHeaps[r.heap].size;
  r.used = device.memory_use.used[r.heap].load();
  r.peak = device.memory_use.peak[r.heap].load();
  r.budget = r.size;
  if (device.extensions.memory_budget) {
    VkPhysicalDeviceMemoryBudgetPropertiesEXT budget{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT};
    VkPhysicalDeviceMemoryProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2, &budget};
    vkGetPhysicalDeviceMemoryProperties2(device.physical_device, &properties);
    r.budget = budget.heapBudget[r.heap];
    r.driver_usage = budget.heapUsage[r.heap];
    r.budget_from_extension = true;
  }
  return r;
}

std::string memory_report_line(const Device& device) {
  const HeapReport r = device_local_heap_report(device);
  const auto mb = [](uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); };
  char text[256];
  std::snprintf(text, sizeof text, "device memory: peak_mb=%.1f held_at_end_mb=%.1f budget_mb=%.1f (%s) within_budget=%s", mb(r.peak),
                mb(r.used), mb(r.budget),
                r.budget_from_extension ? "VK_EXT_memory_budget" : "the heap's size: the device has no VK_EXT_memory_budget",
                r.peak <= r.budget ? "yes" : "no");
  return text;
}

}  // namespace penumbra
