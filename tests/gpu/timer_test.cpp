#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "gpu/barrier.h"
#include "gpu/commands.h"
#include "gpu/gpu_timer.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "test_pipelines.h"

namespace penumbra {
namespace {

class TimerTest : public GpuTest {};

constexpr uint32_t kCount = 1u << 16;
constexpr uint32_t kIterations = 2000;  // a few ms of compute on lavapipe

TEST_F(TimerTest, TimestampsAreFiniteAndOrdered) {
  test::FillPipeline fill = test::create_fill_pipeline(device());
  ASSERT_NE(fill.pipeline, VK_NULL_HANDLE);
  Buffer buffer = create_buffer(device(), kCount * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  GpuTimer timer = create_gpu_timer(device(), 4);
  ASSERT_TRUE(timer.supported);

  VkCommandBuffer cmd = begin_one_time_commands(device());
  timer.reset(cmd);
  timer.begin(cmd, 0);
  test::record_fill(device(), cmd, fill, buffer, {kCount, 1, kIterations}, nullptr);
  timer.end(cmd, 0);
  const VkBufferMemoryBarrier2 barrier =
      buffer_barrier(buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  pipeline_barrier(cmd, {}, {&barrier, 1});
  timer.begin(cmd, 2);
  test::record_fill(device(), cmd, fill, buffer, {kCount, 2, 1}, nullptr);
  timer.end(cmd, 2);
  const auto submitted = std::chrono::steady_clock::now();
  submit_and_wait(device(), cmd);
  const double host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted).count();

  const std::vector<PassTime>& times = timer.resolve(device());
  for (uint32_t pass : {0u, 2u}) {
    EXPECT_TRUE(times[pass].available) << "pass " << pass;
    EXPECT_GE(times[pass].end_ticks, times[pass].begin_ticks);
    // The conversion: ticks times the device's period, in milliseconds.
    const double expected_ms = static_cast<double>(times[pass].end_ticks - times[pass].begin_ticks) *
                               static_cast<double>(device().properties.limits.timestampPeriod) * 1e-6;
    EXPECT_NEAR(times[pass].ms, expected_ms, 1e-9 + 1e-9 * expected_ms) << "pass " << pass;
    // Both passes ran inside the submission the host waited for: neither can
    // have taken longer (a wrong period or mask reads far off).
    EXPECT_LE(times[pass].ms, host_ms) << "pass " << pass;
  }
  EXPECT_GE(times[2].begin_ticks, times[0].end_ticks);
  EXPECT_FALSE(times[1].available) << "pass 1 was never timed";
  EXPECT_FALSE(times[3].available);

  destroy_gpu_timer(device(), timer);
  destroy_buffer(device(), buffer);
  test::destroy_fill_pipeline(device(), fill);
}

TEST(TimingCalibration, ImplausibleZerosSwitchToHostClock) {
  EXPECT_TRUE(timestamps_implausible(0.0, 5.0));
  EXPECT_TRUE(timestamps_implausible(0.0218, 227.8)) << "lavapipe's reading for compute after a draw";
  EXPECT_FALSE(timestamps_implausible(0.0, 0.05)) << "a tiny pass may really take no time";
  EXPECT_FALSE(timestamps_implausible(4.0, 5.0));
  EXPECT_FALSE(timestamps_implausible(0.2, 0.6)) << "submit latency is a large share of a short pass";

  TimingCalibration calibration;
  EXPECT_EQ(calibration.clock_for("splat"), TimingClock::GpuTimestamp);
  calibration.observe("mvr", 12.0, 12.5);
  calibration.observe("splat", 0.0, 8.0);
  calibration.observe("splat", 7.0, 8.0);  // once unreliable, stays so
  EXPECT_EQ(calibration.clock_for("mvr"), TimingClock::GpuTimestamp);
  EXPECT_EQ(calibration.clock_for("splat"), TimingClock::HostWaitPerPass);
  EXPECT_STREQ(timing_clock_name(calibration.clock_for("splat")), "host-wait-per-pass");
  EXPECT_STREQ(timing_clock_name(TimingClock::GpuTimestamp), "gpu-timestamp");
}

// Lavapipe's known bug: compute timestamps read ~0 after anything has been
// drawn. Draw first, then time one compute pass on both clocks and check the
// calibration picks the clock the readings justify.
TEST_F(TimerTest, ComputeAfterDrawPicksATrustworthyClock) {
  ImageCreateInfo color_info;
  color_info.format = VK_FORMAT_R8G8B8A8_UNORM;
  color_info.extent = {64, 64};
  color_info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  Image color = create_image(device(), color_info);
  ImageCreateInfo depth_info = color_info;
  depth_info.format = VK_FORMAT_D32_SFLOAT;
  depth_info.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  Image depth = create_image(device(), depth_info);
  test::TrianglePipeline triangle = test::create_triangle_pipeline(device(), color.format, depth.format);
  test::FillPipeline fill = test::create_fill_pipeline(device());
  ASSERT_TRUE(triangle.pipeline && fill.pipeline);
  Buffer buffer = create_buffer(device(), kCount * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  GpuTimer timer = create_gpu_timer(device(), 2);

  VkCommandBuffer cmd = begin_one_time_commands(device());
  timer.reset(cmd);
  timer.begin(cmd, 0);
  test::record_triangle(cmd, triangle, color, depth);
  timer.end(cmd, 0);
  submit_and_wait(device(), cmd);

  // HostWaitPerPass: the compute pass alone in its own submission.
  cmd = begin_one_time_commands(device());
  timer.begin(cmd, 1);
  test::record_fill(device(), cmd, fill, buffer, {kCount, 3, kIterations}, nullptr);
  timer.end(cmd, 1);
  const double host_ms = submit_and_wait_timed(device(), cmd);
  const std::vector<PassTime>& times = timer.resolve(device());
  ASSERT_TRUE(times[0].available && times[1].available);

  TimingCalibration calibration;
  calibration.observe("raster", times[0].ms, host_ms);
  calibration.observe("compute", times[1].ms, host_ms);
  const TimingClock expected =
      timestamps_implausible(times[1].ms, host_ms) ? TimingClock::HostWaitPerPass : TimingClock::GpuTimestamp;
  EXPECT_EQ(calibration.clock_for("compute"), expected);
  EXPECT_GT(host_ms, 0.0);
  std::printf("compute pass after a draw: gpu %.4f ms, host wait %.4f ms -> %s\n", times[1].ms, host_ms,
              timing_clock_name(calibration.clock_for("compute")));
  if (expected == TimingClock::GpuTimestamp) {
    EXPECT_LE(times[1].ms, host_ms * 1.5 + 1.0);
  }

  destroy_gpu_timer(device(), timer);
  destroy_buffer(device(), buffer);
  test::destroy_fill_pipeline(device(), fill);
  test::destroy_triangle_pipeline(device(), triangle);
  destroy_image(device(), depth);
  destroy_image(device(), color);
}

}  // namespace
}  // namespace penumbra
