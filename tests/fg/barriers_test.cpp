// Barrier derivation: one batch per pass, from each resource's previous use.
#include "fg/plan_dump.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Barriers : public FgTest {};

const ImageDesc kColor{.width = 16, .height = 16, .format = Format::RGBA8Unorm};
struct Data { ImageHandle image; BufferHandle buffer; };

const CompiledPass& pass(const FrameGraph& g, const std::string& name) {
  for (const CompiledPass& p : g.compiled().passes) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no executed pass " + name);
}

// A pass reading `image` with `use` at `stage`, kept alive by a side effect.
void reader(FrameGraph& g, const char* name, ImageHandle image, Use use, Stage stage) {
  g.add_pass<Data>(
      name,
      [=](PassBuilder& b, Data& d) {
        d.image = b.read(image, use, stage);
        b.side_effect();
      },
      kNoExecute);
}

ImageHandle drawn_image(FrameGraph& g) {
  ImageHandle out;
  g.add_pass<Data>("draw", [&](PassBuilder& b, Data&) { out = b.write(b.create_image("img", kColor), Use::ColorAttachment); },
                   kNoExecute);
  return out;
}

TEST_F(Barriers, FirstUseOfATransientTransitionsFromUndefined) {
  FrameGraph g;
  g.read_back(drawn_image(g));
  ASSERT_TRUE(g.compile().ok());
  const auto& batch = pass(g, "draw").barriers;
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(describe(batch[0]), "'img' none@None/Undefined -> ColorAttachment@ColorOutput/ColorAttachment");
  EXPECT_TRUE(batch[0].is_image);
  EXPECT_EQ(batch[0].image, kColor);
}

TEST_F(Barriers, WriteThenReadGetsABarrierWithTheLayouts) {
  FrameGraph g;
  reader(g, "sample", drawn_image(g), Use::SampledRead, Stage::Fragment);
  ASSERT_TRUE(g.compile().ok());
  const auto& batch = pass(g, "sample").barriers;
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(batch[0].src.layout, Layout::ColorAttachment);
  EXPECT_EQ(batch[0].dst.layout, Layout::ShaderReadOnly);
  EXPECT_EQ(batch[0].src.stages, Stage::ColorOutput);
  EXPECT_EQ(batch[0].dst.stages, Stage::Fragment);
  EXPECT_TRUE(has_use(batch[0].src.uses, Use::ColorAttachment));
  EXPECT_TRUE(has_use(batch[0].dst.uses, Use::SampledRead));
}

TEST_F(Barriers, ReadAfterReadInTheSameLayoutNeedsNone) {
  FrameGraph g;
  const ImageHandle img = drawn_image(g);
  reader(g, "fragment_read", img, Use::SampledRead, Stage::Fragment);
  reader(g, "compute_read", img, Use::SampledRead, Stage::Compute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(pass(g, "compute_read").barriers.empty());
  const auto& first = pass(g, "fragment_read").barriers;
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(describe(first[0]), "'img' ColorAttachment@ColorOutput/ColorAttachment -> SampledRead@Fragment|Compute/ShaderReadOnly")
      << "the barrier into a group of reads covers every reader's stage";
}

TEST_F(Barriers, ReadAfterReadInAnotherLayoutTransitions) {
  FrameGraph g;
  const ImageHandle img = drawn_image(g);
  reader(g, "sample", img, Use::SampledRead, Stage::Fragment);
  reader(g, "copy", img, Use::TransferSrc, Stage::None);
  ASSERT_TRUE(g.compile().ok());
  const auto& batch = pass(g, "copy").barriers;
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(describe(batch[0]), "'img' SampledRead@Fragment/ShaderReadOnly -> TransferSrc@Transfer/TransferSrc");
}

TEST_F(Barriers, WriteAfterReadsWaitsForEveryReader) {
  FrameGraph g;
  const ImageHandle img = drawn_image(g);
  reader(g, "r1", img, Use::StorageRead, Stage::Fragment);
  reader(g, "r2", img, Use::StorageRead, Stage::Compute);
  g.add_pass<Data>(
      "rewrite",
      [&](PassBuilder& b, Data& d) {
        d.image = b.write(img, Use::StorageWrite, Stage::Compute);
        b.side_effect();
      },
      kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  const auto& batch = pass(g, "rewrite").barriers;
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(describe(batch[0]), "'img' StorageRead@Fragment|Compute/General -> StorageWrite@Compute/General");
}

TEST_F(Barriers, ImportedSwapchainEndsInPresent) {
  FrameGraph g;
  const ImageHandle swap = g.import_image("swapchain", kColor, 42, ResourceState::undefined(Stage::ColorOutput));
  const Data& d = g.add_pass<Data>("ui", [&](PassBuilder& b, Data& data) { data.image = b.write(swap, Use::ColorAttachment); },
                                   kNoExecute);
  g.present(d.image);
  ASSERT_TRUE(g.compile().ok());
  ASSERT_EQ(pass(g, "ui").barriers.size(), 1u);
  EXPECT_EQ(describe(pass(g, "ui").barriers[0]),
            "'swapchain' none@ColorOutput/Undefined -> ColorAttachment@ColorOutput/ColorAttachment");
  const auto& final_batch = g.compiled().final_barriers;
  ASSERT_EQ(final_batch.size(), 1u);
  EXPECT_EQ(describe(final_batch[0]), "'swapchain' ColorAttachment@ColorOutput/ColorAttachment -> Present@None/Present");
  EXPECT_EQ(g.end_state(swap.id).layout, Layout::Present);
}

TEST_F(Barriers, ImportedImageAlreadyInTheRightLayoutNeedsNone) {
  FrameGraph g;
  const ImageHandle tex = g.import_image("texture", kColor, 5, ResourceState{0, Stage::None, Layout::ShaderReadOnly});
  reader(g, "sample", tex, Use::SampledRead, Stage::Fragment);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(pass(g, "sample").barriers.empty());
  EXPECT_TRUE(g.compiled().final_barriers.empty());
}

TEST_F(Barriers, BufferBarriers) {
  FrameGraph g;
  BufferHandle args;
  g.add_pass<Data>(
      "cull",
      [&](PassBuilder& b, Data&) { args = b.write(b.create_buffer("draw_args", BufferDesc{64}), Use::StorageWrite, Stage::Compute); },
      kNoExecute);
  g.add_pass<Data>(
      "draw",
      [&](PassBuilder& b, Data& d) {
        d.buffer = b.read(args, Use::IndirectBuffer);
        b.side_effect();
      },
      kNoExecute);
  g.add_pass<Data>(
      "stats",
      [&](PassBuilder& b, Data& d) {
        d.buffer = b.read(args, Use::StorageRead, Stage::Compute);
        b.side_effect();
      },
      kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(pass(g, "cull").barriers.empty()) << "a fresh buffer has nothing to wait for";
  const auto& batch = pass(g, "draw").barriers;
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_FALSE(batch[0].is_image);
  EXPECT_EQ(batch[0].buffer.size, 64u);
  EXPECT_EQ(describe(batch[0]), "'draw_args' StorageWrite@Compute -> IndirectBuffer|StorageRead@DrawIndirect|Compute");
  EXPECT_TRUE(pass(g, "stats").barriers.empty()) << "reads after reads of a buffer need none";
}

TEST_F(Barriers, ImportedBufferWithAFinalStateGetsAFinalBarrier) {
  FrameGraph g;
  const BufferHandle readback = g.import_buffer("readback", BufferDesc{128}, 77, ResourceState::undefined());
  const Data& d = g.add_pass<Data>(
      "copy", [&](PassBuilder& b, Data& data) { data.buffer = b.write(readback, Use::TransferDst); }, kNoExecute);
  g.read_back(d.buffer);
  ASSERT_TRUE(g.compile().ok());
  ASSERT_EQ(g.compiled().final_barriers.size(), 1u);
  EXPECT_EQ(describe(g.compiled().final_barriers[0]), "'readback' TransferDst@Transfer -> HostRead@Host");
}

TEST_F(Barriers, EveryResourceOfAPassIsInItsOneBatch) {
  FrameGraph g;
  build_first_frame(g, true);
  ASSERT_TRUE(g.compile().ok());
  const auto& batch = pass(g, "shading").barriers;
  ASSERT_EQ(batch.size(), 3u);
  EXPECT_EQ(batch[0].name, "swapchain");
  EXPECT_EQ(batch[1].name, "depth");
  EXPECT_EQ(batch[2].name, "shadow_map");
}

}  // namespace
}  // namespace penumbra::fg::testing
