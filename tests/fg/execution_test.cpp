// execute() on the null backend: call order, callbacks, timings.
#include <chrono>
#include <thread>

#include "fg/null_backend.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Execution : public FgTest {};

struct Data { ImageHandle image; BufferHandle buffer; };

// upload -> blit into the swapchain -> present, and a pass nothing needs.
void build(FrameGraph& g) {
  const ImageHandle swap = g.import_image("swapchain", ImageDesc{.width = 4, .height = 4}, 0x5000,
                                          ResourceState::undefined(Stage::Transfer));
  const Data& upload = g.add_pass<Data>(
      "upload",
      [&](PassBuilder& b, Data& d) {
        d.image = b.write(b.create_image("staging", ImageDesc{.width = 4, .height = 4}), Use::TransferDst);
      },
      [](const Data& d, PassContext& ctx) {
        ctx.backend<NullBackend>().record("  upload into " + std::to_string(ctx.image(d.image).handle));
      });
  g.add_pass<Data>(
      "unneeded", [&](PassBuilder& b, Data& d) { d.image = b.write(b.create_image("junk", ImageDesc{}), Use::ColorAttachment); },
      [](const Data&, PassContext& ctx) { ctx.backend<NullBackend>().record("  unneeded ran!"); });
  const Data& blit = g.add_pass<Data>(
      "blit",
      [&](PassBuilder& b, Data& d) {
        b.read(upload.image, Use::TransferSrc);
        d.image = b.write(swap, Use::TransferDst);
      },
      [](const Data& d, PassContext& ctx) {
        const PhysicalImage dst = ctx.image(d.image);
        ctx.backend<NullBackend>().record("  blit into " + std::to_string(dst.handle) + " in " + to_string(dst.layout));
      });
  g.present(blit.image);
}

TEST_F(Execution, RunsBarriersPassesAndCallbacksInOrder) {
  FrameGraph g;
  NullBackend backend;
  build(g);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  EXPECT_EQ(backend.log_text(),
            "begin_frame 0\n"
            "create_image 0x1000 'staging' 4x4 RGBA8Unorm usage=TransferSrc|TransferDst\n"
            "barriers 'upload': 1\n"
            "  'staging' none@None/Undefined -> TransferDst@Transfer/TransferDst on 0x1000\n"
            "begin_pass 'upload'\n"
            "  upload into 4096\n"
            "end_pass 'upload'\n"
            "barriers 'blit': 2\n"
            "  'swapchain' none@Transfer/Undefined -> TransferDst@Transfer/TransferDst on 0x5000\n"
            "  'staging' TransferDst@Transfer/TransferDst -> TransferSrc@Transfer/TransferSrc on 0x1000\n"
            "begin_pass 'blit'\n"
            "  blit into 20480 in TransferDst\n"
            "end_pass 'blit'\n"
            "final_barriers: 1\n"
            "  'swapchain' TransferDst@Transfer/TransferDst -> Present@None/Present on 0x5000\n"
            "end_frame\n");
  g.release_transients(backend);
}

TEST_F(Execution, TimingsForEveryExecutedPass) {
  FrameGraph g;
  NullBackend backend;
  backend.gpu_ms_by_pass["blit"] = 0.25;
  backend.cpu_fallback = true;
  build(g);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  const FrameTimings& t = g.last_timings();
  EXPECT_EQ(t.frame_index, 0u);
  ASSERT_EQ(t.passes.size(), 2u);
  EXPECT_EQ(t.passes[0].name, "upload");
  EXPECT_EQ(t.passes[1].name, "blit");
  EXPECT_GE(t.passes[1].cpu_start_ms, t.passes[0].cpu_start_ms + t.passes[0].cpu_ms);
  EXPECT_EQ(t.passes[0].gpu_clock, GpuClock::CpuFallback);
  EXPECT_EQ(t.passes[0].gpu_ms, t.passes[0].cpu_ms);
  EXPECT_EQ(t.passes[1].gpu_clock, GpuClock::GpuTimestamp);
  EXPECT_EQ(t.passes[1].gpu_ms, 0.25);
  ASSERT_EQ(t.culled.size(), 1u);
  EXPECT_EQ(t.culled[0].name, "unneeded");

  // A later collection (after the fence) may fill in what was unknown.
  backend.gpu_ms_by_pass["upload"] = 0.5;
  g.collect_gpu_timings(backend);
  EXPECT_EQ(g.last_timings().passes[0].gpu_clock, GpuClock::GpuTimestamp);
  EXPECT_EQ(g.last_timings().passes[0].gpu_ms, 0.5);
  EXPECT_STREQ(to_string(GpuClock::CpuFallback), "cpu-fallback");

  g.reset();
  build(g);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  EXPECT_EQ(g.last_timings().frame_index, 1u);
  g.release_transients(backend);
}

// A pass's CPU time is the time its body took: a body that sleeps 20 ms
// reads at least 20 ms, and the next pass starts after it ends.
TEST_F(Execution, CpuTimeCoversThePassBody) {
  static constexpr double kSleepMs = 20.0;
  FrameGraph g;
  NullBackend backend;
  g.add_pass<Data>("sleeps", [](PassBuilder& b, Data&) { b.side_effect(); },
                   [](const Data&, PassContext&) {
                     std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(kSleepMs));
                   });
  g.add_pass<Data>("after", [](PassBuilder& b, Data&) { b.side_effect(); }, kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  const FrameTimings& t = g.last_timings();
  ASSERT_EQ(t.passes.size(), 2u);
  EXPECT_GE(t.passes[0].cpu_ms, kSleepMs);
  EXPECT_GE(t.passes[1].cpu_start_ms, t.passes[0].cpu_start_ms + kSleepMs);
  EXPECT_LT(t.passes[1].cpu_ms, t.passes[0].cpu_ms) << "the empty pass is not charged the sleep";
}

TEST_F(Execution, WithoutGpuTimesTheClockSaysNone) {
  FrameGraph g;
  NullBackend backend;
  build(g);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  for (const PassTiming& p : g.last_timings().passes) EXPECT_EQ(p.gpu_clock, GpuClock::None);
  g.release_transients(backend);
}

TEST_F(Execution, ExecuteBeforeCompileAsserts) {
  FrameGraph g;
  NullBackend backend;
  build(g);
  expect_assert([&] { g.execute(backend); }, {"compile()"});
}

TEST_F(Execution, BackendOfAnotherTypeAsserts) {
  struct OtherBackend : NullBackend {};
  struct Unrelated : Backend {
    uint64_t create_image(const ImageDesc&, UseMask, std::string_view) override { return 1; }
    uint64_t create_buffer(const BufferDesc&, UseMask, std::string_view) override { return 1; }
    void destroy_image(uint64_t) override {}
    void destroy_buffer(uint64_t) override {}
    void barriers(const CompiledPass&, std::span<const Barrier>) override {}
    void begin_pass(const CompiledPass&) override {}
    void end_pass(const CompiledPass&) override {}
    void final_barriers(std::span<const Barrier>) override {}
  };
  FrameGraph g;
  g.add_pass<Data>("p", [](PassBuilder& b, Data&) { b.side_effect(); },
                   [](const Data&, PassContext& ctx) { (void)ctx.backend<OtherBackend>(); });
  ASSERT_TRUE(g.compile().ok());
  Unrelated backend;
  expect_assert([&] { g.execute(backend); }, {"pass 'p'", "backend of another type"});
}

}  // namespace
}  // namespace penumbra::fg::testing
