#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "gpu/buffer.h"
#include "gpu/commands.h"
#include "gpu/debug_label.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "gpu/vk_check.h"

namespace penumbra {
namespace {

class DeviceTest : public GpuTest {};

TEST_F(DeviceTest, HeadlessDeviceUnderValidation) {
  EXPECT_TRUE(device().validation_enabled);
  EXPECT_NE(device().device, VK_NULL_HANDLE);
  EXPECT_NE(device().queue, VK_NULL_HANDLE);
  EXPECT_NE(device().messenger, VK_NULL_HANDLE);
  EXPECT_EQ(device().surface, VK_NULL_HANDLE);
  EXPECT_FALSE(device().extensions.swapchain);
  EXPECT_EQ(device().validation_error_count(), 0u);
  EXPECT_TRUE(device().features.vulkan13.dynamicRendering);
  EXPECT_TRUE(device().features.vulkan13.synchronization2);
  EXPECT_TRUE(device().features.vulkan12.timelineSemaphore);
}

// Every allocation is counted in its heap, freeing gives it back, and the
// peak keeps the most held at once: the scale tests' within-budget check.
TEST_F(DeviceTest, DeviceMemoryIsCountedPerHeapWithItsPeak) {
  const HeapReport before = device_local_heap_report(device());
  Buffer a = create_buffer(device(), 1 << 20, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, 0);
  Image image = create_image(device(), {.format = VK_FORMAT_R32_UINT, .extent = {256, 256}, .usage = VK_IMAGE_USAGE_STORAGE_BIT});
  const HeapReport held = device_local_heap_report(device());
  EXPECT_GE(held.used - before.used, (1u << 20) + 256u * 256u * 4u);
  EXPECT_GE(held.peak, held.used);
  destroy_buffer(device(), a);
  destroy_image(device(), image);
  const HeapReport after = device_local_heap_report(device());
  EXPECT_EQ(after.used, before.used);
  EXPECT_EQ(after.peak, held.peak);
  EXPECT_GT(after.budget, 0u);
  EXPECT_NE(memory_report_line(device()).find("within_budget=yes"), std::string::npos) << memory_report_line(device());
}

// On a CPU device the freed memory goes back to the system after every
// kTrimAfterBytes (gpu/memory.h); elsewhere it is the driver's to keep.
TEST_F(DeviceTest, FreedMemoryOfACpuDeviceIsTrimmed) {
  const uint64_t before = device().memory_use.trims.load();
  Buffer big = create_buffer(device(), kTrimAfterBytes + (1 << 20), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, 0);
  destroy_buffer(device(), big);
  const bool cpu = device().properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_EQ(device().memory_use.trims.load(), before + (cpu ? 1 : 0));
  EXPECT_LT(device().memory_use.freed_since_trim.load(), kTrimAfterBytes);
}

TEST_F(DeviceTest, LimitsAreRead) {
  const DeviceLimits& l = device().limits;
  EXPECT_GE(l.maxStorageBufferRange, 1u << 27);  // spec minimum is 128 MiB
  EXPECT_GT(l.maxImageArrayLayers, 0u);
  EXPECT_GT(l.maxImageDimension2D, 0u);
  EXPECT_GE(l.maxMultiviewViewCount, 6u);
  EXPECT_GE(l.maxPushConstantsSize, 128u);
  EXPECT_GT(l.maxBufferSize, 0u);
  for (uint32_t count : l.maxComputeWorkGroupCount) EXPECT_GE(count, 65535u);
  EXPECT_GT(l.timestampPeriod, 0.0f);
  EXPECT_GT(l.timestampValidBits, 0u);
  EXPECT_GT(l.subgroupSize, 0u);
  EXPECT_EQ(l.conservativeRasterization, device().extensions.conservative_rasterization);
}

TEST_F(DeviceTest, OptionalFeaturesAreRecorded) {
  const DeviceFeatures& f = device().features;
  EXPECT_FALSE(f.optional_enabled.empty());
  const bool listed = std::find(f.optional_enabled.begin(), f.optional_enabled.end(), "geometryShader") !=
                      f.optional_enabled.end();
  EXPECT_EQ(listed, f.core.geometryShader == VK_TRUE);
}

TEST_F(DeviceTest, CommandsAndTimelineRoundTrip) {
  Timeline timeline = create_timeline(device());
  VkCommandBuffer cmd = allocate_command_buffer(device());
  for (uint64_t frame = 1; frame <= 3; ++frame) {
    begin_commands(cmd);
    begin_label(device(), cmd, "frame");
    end_label(device(), cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    const uint64_t value = submit_signal_timeline(device(), cmd, timeline);
    EXPECT_EQ(value, frame);
    EXPECT_TRUE(wait_timeline(device(), timeline, value));
    EXPECT_GE(timeline_completed_value(device(), timeline), value);
  }
  // Nothing will signal value 100: a short wait times out.
  EXPECT_FALSE(wait_timeline(device(), timeline, 100, 1'000'000));
  free_command_buffer(device(), cmd);
  destroy_timeline(device(), timeline);
}

TEST_F(DeviceTest, ObjectNamesAreAccepted) {
  ASSERT_TRUE(device().extensions.debug_utils);
  Buffer buffer = create_buffer(device(), 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  name_object(device(), buffer.buffer, "named buffer");
  destroy_buffer(device(), buffer);
}

TEST_F(DeviceTest, InvalidUseIsCaughtByTheMessenger) {
  VkCommandBuffer cmd = begin_one_time_commands(device());
  vkCmdDispatch(cmd, 1, 1, 1);  // no compute pipeline bound: a validation error
  EXPECT_GE(device().validation_error_count(), 1u);
  ASSERT_FALSE(device().validation_errors().empty());
  VK_CHECK(vkEndCommandBuffer(cmd));
  free_command_buffer(device(), cmd);  // never submitted
  device().reset_validation_counts();  // the error was the point; keep TearDown green
  EXPECT_EQ(device().validation_error_count(), 0u);
}

TEST_F(DeviceTest, LeakedObjectsAreReportedAtDestruction) {
  // The fixture relies on this: a leaked buffer is an error at vkDestroyDevice.
  if (kLeakSanitizer) GTEST_SKIP() << "leaks on purpose; LeakSanitizer would rightly report it";
  Buffer leaked = create_buffer(device(), 64, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  (void)leaked;
  destroy_device(device());
  EXPECT_GE(device().validation_error_count(), 1u);
  device().reset_validation_counts();
}

TEST_F(DeviceTest, LimitChecksNameTheLimit) {
  Status too_big = check_buffer_limits(device(), VkDeviceSize{device().limits.maxStorageBufferRange} + 4,
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  ASSERT_FALSE(too_big.ok());
  EXPECT_NE(too_big.error().message.find("maxStorageBufferRange"), std::string::npos) << too_big.error().message;
  // Bound in ranges that each fit, the same buffer is fine; one range too big is not.
  const VkDeviceSize range = device().limits.maxStorageBufferRange;
  EXPECT_TRUE(check_buffer_limits(device(), 2 * range, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, range).ok());
  EXPECT_FALSE(check_buffer_limits(device(), 2 * range, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, range + 16).ok());

  ImageCreateInfo layers;
  layers.format = VK_FORMAT_R32_UINT;
  layers.extent = {16, 16};
  layers.layers = device().limits.maxImageArrayLayers + 1;
  layers.usage = VK_IMAGE_USAGE_STORAGE_BIT;
  Status too_many = check_image_limits(device(), layers);
  ASSERT_FALSE(too_many.ok());
  EXPECT_NE(too_many.error().message.find("maxImageArrayLayers"), std::string::npos);

  ImageCreateInfo wide = layers;
  wide.layers = 1;
  wide.extent = {device().limits.maxImageDimension2D + 1, 4};
  Status too_wide = check_image_limits(device(), wide);
  ASSERT_FALSE(too_wide.ok());
  EXPECT_NE(too_wide.error().message.find("maxImageDimension2D"), std::string::npos);
}

// Device selection runs without the fixture: it makes its own devices.
TEST(DeviceSelection, LavapipeByName) {
  DeviceOptions options;
  options.validate = true;
  options.device_name = "LLVMPIPE";  // case-insensitive
  auto device = create_device(options);
  ASSERT_TRUE(device.ok()) << device.error().message;
  EXPECT_NE(std::string(device.value()->properties.deviceName).find("llvmpipe"), std::string::npos);
  destroy_device(*device.value());
  EXPECT_EQ(device.value()->validation_error_count(), 0u);
}

TEST(DeviceSelection, UnknownNameListsTheDevices) {
  DeviceOptions options;
  options.device_name = "no such gpu 9000";
  auto device = create_device(options);
  ASSERT_FALSE(device.ok());
  const std::string& message = device.error().message;
  EXPECT_NE(message.find("no such gpu 9000"), std::string::npos) << message;
  EXPECT_NE(message.find("available: "), std::string::npos) << message;
  EXPECT_NE(message.find("llvmpipe"), std::string::npos) << message;
}

TEST(DeviceSelection, WithoutValidation) {
  auto device = create_device(DeviceOptions{});
  ASSERT_TRUE(device.ok()) << device.error().message;
  EXPECT_FALSE(device.value()->validation_enabled);
  EXPECT_EQ(device.value()->messenger, VK_NULL_HANDLE);
}

}  // namespace
}  // namespace penumbra
