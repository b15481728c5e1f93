#include <gtest/gtest.h>

#include <string>

#include "gpu/vk_check.h"

namespace penumbra {
namespace {

TEST(VkCheck, MessageNamesCallResultAndPlace) {
  EXPECT_EQ(vk_check_message("vkCreateDevice(physical, &info, nullptr, &device)", VK_ERROR_INITIALIZATION_FAILED,
                             "engine/gpu/device.cpp", 123),
            "vkCreateDevice(physical, &info, nullptr, &device) failed: VK_ERROR_INITIALIZATION_FAILED at "
            "engine/gpu/device.cpp:123");
}

TEST(VkCheck, MessagePathIsRelativeToTheSourceTree) {
  const std::string message = vk_check_message("vkFoo()", VK_ERROR_DEVICE_LOST, __FILE__, 7);
  EXPECT_EQ(message, "vkFoo() failed: VK_ERROR_DEVICE_LOST at tests/gpu/vk_check_test.cpp:7");
}

TEST(VkCheck, ResultNames) {
  EXPECT_STREQ(vk_result_name(VK_SUCCESS), "VK_SUCCESS");
  EXPECT_STREQ(vk_result_name(VK_ERROR_OUT_OF_DATE_KHR), "VK_ERROR_OUT_OF_DATE_KHR");
  EXPECT_STREQ(vk_result_name(VK_SUBOPTIMAL_KHR), "VK_SUBOPTIMAL_KHR");
  EXPECT_STREQ(vk_result_name(static_cast<VkResult>(-123456)), "VkResult(-123456)");
}

Status fails_softly() {
  VK_CHECK_RESULT(VK_ERROR_SURFACE_LOST_KHR);
  return Ok{};
}

Status succeeds() {
  VK_CHECK_RESULT(VK_SUCCESS);
  return Ok{};
}

TEST(VkCheck, ResultVariantReturnsAnError) {
  Status failed = fails_softly();
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().message.rfind("VK_ERROR_SURFACE_LOST_KHR failed: VK_ERROR_SURFACE_LOST_KHR at "
                                         "tests/gpu/vk_check_test.cpp:", 0),
            0u)
      << failed.error().message;
  EXPECT_TRUE(succeeds().ok());
}

TEST(VkCheckDeathTest, AbortsNamingTheCall) {
  EXPECT_DEATH(VK_CHECK(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST failed: VK_ERROR_DEVICE_LOST at .*vk_check_test.cpp");
}

}  // namespace
}  // namespace penumbra
