#pragma once

namespace penumbra {

// Loads lavapipe's ICD (libvulkan_lvp.so) and the Khronos validation layer
// with RTLD_NODELETE before the loader does, so they stay mapped after the
// loader dlclose()s them at vkDestroyInstance. Without this LeakSanitizer,
// which scans at exit, reports their still-reachable allocations as leaks:
// once a library is unmapped it can neither symbolize nor scan the memory
// that library's globals pointed to. Pinning hides nothing of ours (our leaks
// are still reported) and costs a few mapped pages. Libraries that are not
// installed are skipped. Runs once per process; create_device calls it.
void pin_vulkan_driver_libraries();

}  // namespace penumbra
