// Lifetimes (compile step 4) and the transient pool across frames (step 5).
#include "fg/null_backend.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Pool : public FgTest {};

const ResourceInfo& resource(const FrameGraph& g, const std::string& name) {
  for (const ResourceInfo& r : g.compiled().resources) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no resource " + name);
}

size_t count_lines(const NullBackend& backend, const std::string& prefix) {
  size_t n = 0;
  for (const std::string& line : backend.log()) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

TEST_F(Pool, LifetimesSpanFirstToLastExecutedUse) {
  FrameGraph g;
  build_first_frame(g, true);
  ASSERT_TRUE(g.compile().ok());
  // Executed: 0 upload_constants, 1 depth_prepass, 2 shadow_map, 3 shading.
  EXPECT_EQ(resource(g, "frame_constants").first_pass, 0u);
  EXPECT_EQ(resource(g, "frame_constants").last_pass, 3u);
  EXPECT_EQ(resource(g, "depth").first_pass, 1u);
  EXPECT_EQ(resource(g, "depth").last_pass, 3u) << "the culled debug overlay's read does not extend it";
  EXPECT_EQ(resource(g, "shadow_map").first_pass, 2u);
  EXPECT_EQ(resource(g, "shadow_map").last_pass, 3u);
  EXPECT_EQ(resource(g, "swapchain").first_pass, 3u);
  EXPECT_EQ(resource(g, "swapchain").last_pass, 3u);
  EXPECT_FALSE(resource(g, "debug_view").used());
  EXPECT_EQ(resource(g, "debug_view").pool_slot, -1);
  EXPECT_EQ(resource(g, "swapchain").pool_slot, -1) << "imported resources are not pooled";
}

TEST_F(Pool, SameDescriptorGetsTheSamePhysicalObjectNextFrame) {
  FrameGraph g;
  NullBackend backend;
  build_first_frame(g, true);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  EXPECT_EQ(count_lines(backend, "create_"), 3u) << backend.log_text();
  const int depth_slot = resource(g, "depth").pool_slot;
  const uint64_t depth_physical = g.pool().slot(static_cast<uint32_t>(depth_slot)).physical;
  EXPECT_NE(depth_physical, 0u);

  backend.clear_log();
  g.reset();
  build_first_frame(g, true);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(resource(g, "depth").pool_reused);
  EXPECT_EQ(resource(g, "depth").pool_slot, depth_slot);
  g.execute(backend);
  EXPECT_EQ(count_lines(backend, "create_"), 0u) << backend.log_text();
  EXPECT_EQ(g.pool().slot(static_cast<uint32_t>(depth_slot)).physical, depth_physical);
  g.release_transients(backend);
  EXPECT_EQ(backend.live_objects(), 0u);
}

TEST_F(Pool, NextFrameWaitsForWhatTheLastFrameLeft) {
  FrameGraph g;
  NullBackend backend;
  build_first_frame(g, true);
  ASSERT_TRUE(g.compile().ok());
  g.execute(backend);
  g.reset();
  build_first_frame(g, true);
  ASSERT_TRUE(g.compile().ok());
  // frame_constants was last read as a uniform; this frame's upload overwrites it.
  const CompiledPass& upload = g.compiled().passes[0];
  ASSERT_EQ(upload.barriers.size(), 1u);
  EXPECT_EQ(upload.barriers[0].src.stages, Stage::Vertex | Stage::Fragment);
  EXPECT_TRUE(has_use(upload.barriers[0].src.uses, Use::UniformBuffer));
  EXPECT_TRUE(has_use(upload.barriers[0].dst.uses, Use::TransferDst));
  // depth is discarded: the transition starts from Undefined after last frame's read.
  const CompiledPass& prepass = g.compiled().passes[1];
  ASSERT_EQ(prepass.barriers.size(), 2u);
  EXPECT_EQ(prepass.barriers[1].name, "depth");
  EXPECT_EQ(prepass.barriers[1].src.layout, Layout::Undefined);
  EXPECT_EQ(prepass.barriers[1].src.stages, Stage::DepthTests);
  g.release_transients(backend);
}

TEST_F(Pool, DifferentDescriptorGetsADifferentObject) {
  FrameGraph g(/*pool_max_idle_frames=*/1);
  NullBackend backend;
  struct Data { ImageHandle out; };
  auto frame = [&](uint32_t width) {
    const Data& d = g.add_pass<Data>(
        "draw",
        [&](PassBuilder& b, Data& data) {
          data.out = b.write(b.create_image("target", ImageDesc{.width = width, .height = 8}), Use::ColorAttachment);
        },
        kNoExecute);
    g.read_back(d.out);
    EXPECT_TRUE(g.compile().ok());
    g.execute(backend);
    const int slot = g.compiled().resources[0].pool_slot;
    g.reset();
    return g.pool().slot(static_cast<uint32_t>(slot)).physical;
  };
  const uint64_t small = frame(8);
  const uint64_t large = frame(16);
  EXPECT_NE(small, large);
  EXPECT_EQ(backend.live_objects(), 2u) << "the 8-wide target is kept for a frame";
  frame(16);
  frame(16);
  EXPECT_EQ(backend.live_objects(), 1u) << "unused for more than one frame: destroyed\n" << backend.log_text();
  EXPECT_EQ(count_lines(backend, "destroy_image"), 1u);
  g.release_transients(backend);
  EXPECT_EQ(backend.live_objects(), 0u);
}

TEST_F(Pool, TwoTransientsWithOneDescriptorInOneFrameGetTwoObjects) {
  FrameGraph g;
  struct Data { ImageHandle a, b; };
  const Data& d = g.add_pass<Data>(
      "mrt",
      [&](PassBuilder& b, Data& data) {
        data.a = b.write(b.create_image("a", ImageDesc{.width = 4, .height = 4}), Use::ColorAttachment);
        data.b = b.write(b.create_image("b", ImageDesc{.width = 4, .height = 4}), Use::ColorAttachment);
      },
      kNoExecute);
  g.read_back(d.a);
  g.read_back(d.b);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_NE(g.compiled().resources[0].pool_slot, g.compiled().resources[1].pool_slot);
}

TEST_F(Pool, UsageIsPartOfTheKey) {
  TransientPool pool;
  const PoolKey sampled{true, ImageDesc{}, BufferDesc{}, use_bit(Use::SampledRead) | use_bit(Use::ColorAttachment)};
  const PoolKey storage{true, ImageDesc{}, BufferDesc{}, use_bit(Use::StorageWrite)};
  bool reused = true;
  pool.begin_acquire();
  EXPECT_EQ(pool.acquire(sampled, 0, "a", &reused), 0u);
  EXPECT_FALSE(reused);
  EXPECT_EQ(pool.acquire(storage, 0, "b", &reused), 1u);
  pool.begin_acquire();
  EXPECT_EQ(pool.acquire(storage, 1, "b", &reused), 1u);
  EXPECT_TRUE(reused);
}

}  // namespace
}  // namespace penumbra::fg::testing
