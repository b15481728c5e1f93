#include "gpu/vk_check.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace penumbra {

const char* vk_result_name(VkResult result) {
  switch (result) {
#define PENUMBRA_VK_RESULT(name) \
  case name: return #name;
    PENUMBRA_VK_RESULT(VK_SUCCESS)
    PENUMBRA_VK_RESULT(VK_NOT_READY)
    PENUMBRA_VK_RESULT(VK_TIMEOUT)
    PENUMBRA_VK_RESULT(VK_EVENT_SET)
    PENUMBRA_VK_RESULT(VK_EVENT_RESET)
    PENUMBRA_VK_RESULT(VK_INCOMPLETE)
    PENUMBRA_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    PENUMBRA_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    PENUMBRA_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    PENUMBRA_VK_RESULT(VK_ERROR_DEVICE_LOST)
    PENUMBRA_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    PENUMBRA_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    PENUMBRA_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    PENUMBRA_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    PENUMBRA_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    PENUMBRA_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    PENUMBRA_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    PENUMBRA_VK_RESULT(VK_ERROR_FRAGMENTED_POOL)
    PENUMBRA_VK_RESULT(VK_ERROR_UNKNOWN)
    PENUMBRA_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    PENUMBRA_VK_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    PENUMBRA_VK_RESULT(VK_ERROR_FRAGMENTATION)
    PENUMBRA_VK_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    PENUMBRA_VK_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
    PENUMBRA_VK_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    PENUMBRA_VK_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    PENUMBRA_VK_RESULT(VK_SUBOPTIMAL_KHR)
    PENUMBRA_VK_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
    PENUMBRA_VK_RESULT(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
    PENUMBRA_VK_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
    PENUMBRA_VK_RESULT(VK_ERROR_INVALID_SHADER_NV)
    PENUMBRA_VK_RESULT(VK_ERROR_INVALID_DRM_FORMAT_MODIFIER_PLANE_LAYOUT_EXT)
    PENUMBRA_VK_RESULT(VK_ERROR_NOT_PERMITTED_KHR)
    PENUMBRA_VK_RESULT(VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT)
    PENUMBRA_VK_RESULT(VK_THREAD_IDLE_KHR)
    PENUMBRA_VK_RESULT(VK_THREAD_DONE_KHR)
    PENUMBRA_VK_RESULT(VK_OPERATION_DEFERRED_KHR)
    PENUMBRA_VK_RESULT(VK_OPERATION_NOT_DEFERRED_KHR)
    PENUMBRA_VK_RESULT(VK_ERROR_COMPRESSION_EXHAUSTED_EXT)
#undef PENUMBRA_VK_RESULT
    default: break;
  }
  // Codes newer than these headers: keep the number so it can be looked up.
  thread_local char unknown[32];
  std::snprintf(unknown, sizeof(unknown), "VkResult(%d)", static_cast<int>(result));
  return unknown;
}

std::string vk_check_message(const char* call, VkResult result, const char* file, int line) {
  // __FILE__ is absolute under CMake; print it relative to the source tree so
  // messages read the same on every machine.
  std::string_view path = file;
  constexpr std::string_view root = PENUMBRA_SOURCE_DIR "/";
  if (path.starts_with(root)) path.remove_prefix(root.size());
  return std::string(call) + " failed: " + vk_result_name(result) + " at " + std::string(path) + ":" +
         std::to_string(line);
}

void vk_check_failed(const char* call, VkResult result, const char* file, int line) {
  std::fprintf(stderr, "%s\n", vk_check_message(call, result, file, line).c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace penumbra
