// Per-pass GPU timing on the Vulkan backend. Lavapipe's compute timestamps
// read about 0 once anything has been drawn in the process; the backend's
// Auto mode must notice (calibration frame) and report such passes on the
// host clock instead. The assertions hold on any driver: after calibration
// every pass that does real work reports a plausible (non-zero) GPU time and
// names its clock.
#include <gtest/gtest.h>

#include "fg/frame_graph.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "frame/frame_loop.h"
#include "tests/gpu/test_pipelines.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

class TimingFallbackTest : public GpuTest {};

TEST_F(TimingFallbackTest, ComputePassAfterDrawingGetsAPlausibleClock) {
  {
    // Draw something first: that is what breaks lavapipe's compute timestamps.
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    auto loop = FrameLoop::create(device(), options);
    ASSERT_TRUE(loop.ok()) << loop.error().message;
    ASSERT_TRUE(loop.value()->render_offscreen().ok());
    test_support::captured_pixels(*loop.value());
  }

  test::FillPipeline fill = test::create_fill_pipeline(device());
  ASSERT_NE(fill.pipeline, VK_NULL_HANDLE);
  constexpr uint32_t kCount = 1u << 20;
  // Runs a one-pass compute frame graph for `frames` frames; the last frame's timing.
  auto run = [&](fg_vulkan::TimingMode mode, int frames) {
    fg_vulkan::VulkanBackend backend(device(), {.frames_in_flight = 1, .timing = mode});
    fg::FrameGraph graph;
    fg::PassTiming last;
    for (int frame = 0; frame < frames; ++frame) {
      graph.reset();
      struct Fill { fg::BufferHandle values; };
      graph.add_pass<Fill>(
          "fill",
          [&](fg::PassBuilder& b, Fill& d) {
            d.values = b.write(b.create_buffer("values", {kCount * 4}), fg::Use::StorageWrite, fg::Stage::Compute);
            b.side_effect();
          },
          [&](const Fill& d, fg::PassContext& ctx) {
            record_fill(device(), ctx.backend<fg_vulkan::VulkanBackend>().command_buffer(), fill,
                        fg_vulkan::buffer_of(ctx.buffer(d.values).handle), {kCount, 7, 64}, nullptr);
          });
      EXPECT_TRUE(graph.compile().ok());
      graph.execute(backend);
      backend.wait_all();
      last = graph.last_timings().passes.at(0);
    }
    graph.release_transients(backend);
    return last;
  };
  const fg::PassTiming host = run(fg_vulkan::TimingMode::HostWaitPerPass, 2);
  const fg::PassTiming automatic = run(fg_vulkan::TimingMode::Auto, 4);
  std::printf("fill: host-wait %.3f ms; auto %.3f ms on %s\n", host.gpu_ms, automatic.gpu_ms,
              fg::to_string(automatic.gpu_clock));
  EXPECT_EQ(host.gpu_clock, fg::GpuClock::CpuFallback);
  EXPECT_NE(automatic.gpu_clock, fg::GpuClock::None);
  // The host figure includes submit latency, so it bounds the work from
  // above; an honest clock cannot report less than a quarter of it for a
  // pass this long.
  ASSERT_GT(host.gpu_ms, 1.0) << "the fill pass must do measurable work";
  EXPECT_GT(automatic.gpu_ms, 0.25 * host.gpu_ms) << "clock " << fg::to_string(automatic.gpu_clock);
  test::destroy_fill_pipeline(device(), fill);
}

// A pass that runs once and is then skipped (as the kept static maps' splat
// is) gets no verdict, and must not make every later frame a calibration
// frame, which submits each pass alone: one calibration, for the pass that
// keeps running. (Before the fix: a calibration every frame after the first.)
TEST_F(TimingFallbackTest, APassThatStopsRunningIsNotCalibratedForever) {
  test::FillPipeline fill = test::create_fill_pipeline(device());
  ASSERT_NE(fill.pipeline, VK_NULL_HANDLE);
  fg_vulkan::VulkanBackend backend(device(), {.frames_in_flight = 1, .timing = fg_vulkan::TimingMode::Auto});
  fg::FrameGraph graph;
  constexpr int kFrames = 8;
  for (int frame = 0; frame < kFrames; ++frame) {
    graph.reset();
    struct Fill { fg::BufferHandle values; };
    auto add_fill = [&](const char* name, uint32_t count) {
      graph.add_pass<Fill>(
          name,
          [&](fg::PassBuilder& b, Fill& d) {
            d.values = b.write(b.create_buffer(name, {count * 4}), fg::Use::StorageWrite, fg::Stage::Compute);
            b.side_effect();
          },
          [this, &fill, count](const Fill& d, fg::PassContext& ctx) {
            record_fill(device(), ctx.backend<fg_vulkan::VulkanBackend>().command_buffer(), fill,
                        fg_vulkan::buffer_of(ctx.buffer(d.values).handle), {count, 7, 64}, nullptr);
          });
    };
    if (frame == 0) add_fill("once", 1024);
    add_fill("every_frame", 1024);
    ASSERT_TRUE(graph.compile().ok());
    graph.execute(backend);
    backend.wait_all();
  }
  graph.release_transients(backend);
  std::printf("%llu calibration frames in %d\n", static_cast<unsigned long long>(backend.calibration_frames()),
              kFrames);
  EXPECT_EQ(backend.calibration_frames(), 1u);
  test::destroy_fill_pipeline(device(), fill);
}

}  // namespace
}  // namespace penumbra::render
