#pragma once
// Vulkan failures are the second error tier (DESIGN.md): a call that should
// never fail aborts with the call spelled out, its result and file:line, so a
// crash log alone says what went wrong. Calls that can fail for reasons a user
// can fix (no suitable device, a surface the window system refuses, a
// swapchain gone out of date) use VK_CHECK_RESULT instead, which returns an
// Error from the enclosing function returning Result<T>.
#include <vulkan/vulkan.h>

#include <string>

#include "core/result.h"

namespace penumbra {

// "VK_ERROR_DEVICE_LOST", or "VkResult(<n>)" for a code this header predates.
const char* vk_result_name(VkResult result);

// "<call> failed: <result name> at <file>:<line>"
std::string vk_check_message(const char* call, VkResult result, const char* file, int line);

[[noreturn]] void vk_check_failed(const char* call, VkResult result, const char* file, int line);

}  // namespace penumbra

// Anything but VK_SUCCESS aborts: callers that expect VK_TIMEOUT, VK_NOT_READY
// or VK_SUBOPTIMAL_KHR look at the result themselves.
#define VK_CHECK(call)                                                               \
  do {                                                                               \
    const VkResult vk_check_result_ = (call);                                        \
    if (vk_check_result_ != VK_SUCCESS)                                              \
      ::penumbra::vk_check_failed(#call, vk_check_result_, __FILE__, __LINE__);      \
  } while (false)

#define VK_CHECK_RESULT(call)                                                                    \
  do {                                                                                           \
    const VkResult vk_check_result_ = (call);                                                    \
    if (vk_check_result_ != VK_SUCCESS)                                                          \
      return ::penumbra::Error{::penumbra::vk_check_message(#call, vk_check_result_, __FILE__, __LINE__)}; \
  } while (false)
