#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/commands.h"
#include "gpu/debug_label.h"
#include "gpu/descriptors.h"
#include "gpu/shader.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "gpu/vk_check.h"
#include "test_pipelines.h"

namespace penumbra {
namespace {

using test::create_fill_pipeline;
using test::destroy_fill_pipeline;
using test::expected_fill;
using test::FillPipeline;
using test::record_fill;

void fill_and_check(const Device& device, bool host_visible_output) {
  FillPipeline fill = create_fill_pipeline(device);
  ASSERT_NE(fill.pipeline, VK_NULL_HANDLE);
  const uint32_t count = 10'000;
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  Buffer buffer = create_buffer(device, count * sizeof(uint32_t), usage, host_visible_output);
  DescriptorArena arena = create_descriptor_arena(device, 4);

  VkCommandBuffer cmd = begin_one_time_commands(device);
  {
    ScopedLabel label(device, cmd, "fill");
    record_fill(device, cmd, fill, buffer, {count, 7, 2}, &arena);
  }
  submit_and_wait(device, cmd);

  std::vector<uint8_t> bytes = read_buffer(device, buffer);
  std::vector<uint32_t> values(count);
  std::memcpy(values.data(), bytes.data(), bytes.size());
  for (uint32_t i = 0; i < count; ++i) ASSERT_EQ(values[i], expected_fill(i, 7, 2)) << "at " << i;

  destroy_descriptor_arena(device, arena);
  destroy_buffer(device, buffer);
  destroy_fill_pipeline(device, fill);
}

class ComputeTest : public GpuTest {};

TEST_F(ComputeTest, FillWritesThePatternWithPushDescriptors) {
  EXPECT_TRUE(device().extensions.push_descriptor);  // lavapipe has VK_KHR_push_descriptor
  fill_and_check(device(), /*host_visible_output=*/false);
}

TEST_F(ComputeTest, FillIntoAMappedBuffer) { fill_and_check(device(), /*host_visible_output=*/true); }

class ComputeWithoutPushTest : public GpuTest {
  DeviceOptions device_options() const override {
    DeviceOptions options = GpuTest::device_options();
    options.use_push_descriptors = false;
    return options;
  }
};

TEST_F(ComputeWithoutPushTest, FillWritesThePatternWithPooledSets) {
  EXPECT_FALSE(device().extensions.push_descriptor);
  fill_and_check(device(), false);
}

TEST_F(ComputeTest, UploadThenReadBack) {
  std::vector<uint32_t> data(1000);
  for (uint32_t i = 0; i < data.size(); ++i) data[i] = i * i;
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  Buffer buffer = create_buffer(device(), data.size() * 4, usage, false);
  upload_buffer(device(), buffer, data.data(), data.size() * 4);
  std::vector<uint8_t> bytes = read_buffer(device(), buffer);
  EXPECT_EQ(std::memcmp(bytes.data(), data.data(), bytes.size()), 0);
  destroy_buffer(device(), buffer);
}

TEST_F(ComputeTest, MissingShaderNamesThePath) {
  auto shader = load_shader(device(), "does_not_exist.comp");
  ASSERT_FALSE(shader.ok());
  EXPECT_NE(shader.error().message.find(shader_directory() + "/does_not_exist.comp.spv"), std::string::npos)
      << shader.error().message;
}

// Synchronization validation must see a missing barrier: a transfer write
// then a dispatch writing the same buffer is a write-after-write hazard.
// (The layer in Debian 12, 1.3.239, does not flag dispatch-after-dispatch
// on one storage buffer, so the test pairs a copy with a dispatch.)
class SyncValidationTest : public GpuTest, public ::testing::WithParamInterface<bool> {
  DeviceOptions device_options() const override {
    DeviceOptions options = GpuTest::device_options();
    options.sync_validation = true;
    options.use_push_descriptors = GetParam();
    return options;
  }
};

TEST_P(SyncValidationTest, MissingBarrierIsAHazard) {
  if (kLeakSanitizer) GTEST_SKIP() << "the 1.3.239 layer's synchronization validation leaks under LeakSanitizer";
  ASSERT_TRUE(device().sync_validation_enabled);
  EXPECT_EQ(device().extensions.push_descriptor, GetParam());
  FillPipeline fill = create_fill_pipeline(device());
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  Buffer buffer = create_buffer(device(), 64 * sizeof(uint32_t), usage, false);
  DescriptorArena arena = create_descriptor_arena(device(), 4);
  VkCommandBuffer cmd = begin_one_time_commands(device());
  vkCmdFillBuffer(cmd, buffer.buffer, 0, VK_WHOLE_SIZE, 0);
  EXPECT_EQ(device().validation_error_count(), 0u);
  record_fill(device(), cmd, fill, buffer, {64, 1, 0}, &arena);  // no barrier after the fill
  EXPECT_GE(device().validation_error_count(), 1u);
  device().reset_validation_counts();

  // With a barrier it is clean.
  const VkBufferMemoryBarrier2 barrier =
      buffer_barrier(buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  pipeline_barrier(cmd, {}, {&barrier, 1});
  vkCmdFillBuffer(cmd, buffer.buffer, 0, VK_WHOLE_SIZE, 0);
  EXPECT_EQ(device().validation_error_count(), 0u);
  VK_CHECK(vkEndCommandBuffer(cmd));
  free_command_buffer(device(), cmd);  // recorded for the checks only
  destroy_descriptor_arena(device(), arena);
  destroy_buffer(device(), buffer);
  destroy_fill_pipeline(device(), fill);
}

INSTANTIATE_TEST_SUITE_P(PushAndPooled, SyncValidationTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param_info) { return param_info.param ? "Push" : "Pooled"; });

}  // namespace
}  // namespace penumbra
