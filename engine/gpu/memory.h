#pragma once
// Device memory: every vkAllocateMemory of the engine goes through
// allocate_memory, which counts what each heap holds and its peak, so a run
// can say how much it used against what the device allows: the budget
// VK_EXT_memory_budget reports where the device has it, else the heap size.
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <string>

namespace penumbra {

struct Device;

// Per heap, what the engine's allocations hold now and at most (Device::memory_use).
struct MemoryAccounting {
  std::atomic<uint64_t> used[VK_MAX_MEMORY_HEAPS]{};
  std::atomic<uint64_t> peak[VK_MAX_MEMORY_HEAPS]{};
  std::atomic<uint64_t> freed_since_trim{0};  // CPU devices: see free_memory
  std::atomic<uint64_t> trims{0};
};

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  uint32_t memory_type = 0;
};

// vkAllocateMemory of `requirements.size` from a type with `flags`; `next`
// chains allocate info (e.g. VkMemoryAllocateFlagsInfo).
Allocation allocate_memory(const Device& device, const VkMemoryRequirements& requirements, VkMemoryPropertyFlags flags,
                           const void* next = nullptr);
// On a CPU device (lavapipe) device memory is the process's own heap, and
// what is freed stays resident in malloc's arenas: measured, the soak's
// resident memory grew 12 % over a second half that replayed the first with
// the engine's device memory the same at every point. So after every
// kTrimAfterBytes freed there, the free pages go back to the system
// (malloc_trim; glibc only): 1.4 % then.
inline constexpr uint64_t kTrimAfterBytes = 32ull << 20;
void free_memory(const Device& device, Allocation& allocation);

// The largest device-local heap: its size, the engine's use and peak, and
// the budget (VK_EXT_memory_budget's, or the heap size without it).
struct HeapReport {
  uint32_t heap = 0;
  uint64_t size = 0, used = 0, peak = 0, budget = 0;
  uint64_t driver_usage = 0;         // the whole process's use, as VK_EXT_memory_budget reports it (0 without)
  bool budget_from_extension = false;
};
HeapReport device_local_heap_report(const Device& device);
// "device memory: peak_mb=P held_at_end_mb=U budget_mb=B (source) within_budget=yes|no"
std::string memory_report_line(const Device& device);

}  // namespace penumbra
