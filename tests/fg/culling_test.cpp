// Culling from sinks: what survives, what is culled, and the reason given.
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Culling : public FgTest {};

const ImageDesc kColor{.width = 64, .height = 64, .format = Format::RGBA8Unorm};

struct One { ImageHandle out; };
struct Two { ImageHandle in, out; };

// A pass writing a fresh transient image called `name`.
const One& producer(FrameGraph& g, const char* pass, const char* name) {
  return g.add_pass<One>(
      pass, [&](PassBuilder& b, One& d) { d.out = b.write(b.create_image(name, kColor), Use::ColorAttachment); },
      kNoExecute);
}

bool culled(const FrameGraph& g, const std::string& pass) {
  for (const CulledPass& c : g.compiled().culled) {
    if (c.name == pass) return true;
  }
  return false;
}

std::string reason(const FrameGraph& g, const std::string& pass) {
  for (const CulledPass& c : g.compiled().culled) {
    if (c.name == pass) return c.reason;
  }
  return "(not culled)";
}

TEST_F(Culling, UnconsumedPassIsCulledWithReason) {
  FrameGraph g;
  producer(g, "shadow", "shadow_map");
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(g.compiled().passes.empty());
  EXPECT_EQ(reason(g, "shadow"), "nothing reads 'shadow_map' v1");
}

// A pass a system chose not to add (its output from an earlier frame holds)
// is listed as skipped, with the reason, in the plan; reset() forgets it.
TEST_F(Culling, SkippedPassesAreListedInThePlan) {
  FrameGraph g;
  g.skip_pass("vir_points_static", "cached points");
  g.add_pass<One>("screenshot", [](PassBuilder& b, One&) { b.side_effect(); }, kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_NE(plan_text(g).find("skipped:\n  vir_points_static: cached points\n"), std::string::npos) << plan_text(g);
  g.reset();
  g.add_pass<One>("screenshot", [](PassBuilder& b, One&) { b.side_effect(); }, kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(plan_text(g).find("skipped:"), std::string::npos) << "a frame without skips prints no section";
}

TEST_F(Culling, SideEffectPassSurvives) {
  FrameGraph g;
  g.add_pass<One>("screenshot", [](PassBuilder& b, One&) { b.side_effect(); }, kNoExecute);
  g.add_pass<One>("idle", [](PassBuilder&, One&) {}, kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  ASSERT_EQ(g.compiled().passes.size(), 1u);
  EXPECT_EQ(g.compiled().passes[0].name, "screenshot");
  EXPECT_TRUE(g.compiled().passes[0].side_effect);
  EXPECT_EQ(reason(g, "idle"), "writes nothing and has no side effect");
}

TEST_F(Culling, SideEffectKeepsItsProducers) {
  FrameGraph g;
  const One& a = producer(g, "a", "x");
  g.add_pass<Two>(
      "sink", [&](PassBuilder& b, Two& d) { d.in = b.read(a.out, Use::SampledRead, Stage::Fragment); b.side_effect(); },
      kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(g.compiled().passes.size(), 2u);
  EXPECT_TRUE(g.compiled().culled.empty());
}

TEST_F(Culling, ChainIsCulledTransitively) {
  FrameGraph g;
  const One& a = producer(g, "a", "x");
  g.add_pass<Two>(
      "b",
      [&](PassBuilder& b, Two& d) {
        d.in = b.read(a.out, Use::SampledRead, Stage::Fragment);
        d.out = b.write(b.create_image("y", kColor), Use::ColorAttachment);
      },
      kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(g.compiled().passes.empty());
  EXPECT_EQ(reason(g, "b"), "nothing reads 'y' v1");
  EXPECT_EQ(reason(g, "a"), "'x' v1 is read only by culled passes 'b'");
}

// The same two passes, with and without the consumer that presents.
void build_consumer_graph(FrameGraph& g, bool with_consumer) {
  const ImageHandle swap = g.import_image("swapchain", kColor, 7, ResourceState::undefined());
  const One& a = producer(g, "producer", "x");
  if (!with_consumer) return;
  const Two& c = g.add_pass<Two>(
      "consumer",
      [&](PassBuilder& b, Two& d) {
        d.in = b.read(a.out, Use::SampledRead, Stage::Fragment);
        d.out = b.write(swap, Use::ColorAttachment);
      },
      kNoExecute);
  g.present(c.out);
}

TEST_F(Culling, RemovingTheConsumerCullsItsProducer) {
  FrameGraph g;
  build_consumer_graph(g, true);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_FALSE(culled(g, "producer"));
  EXPECT_EQ(g.compiled().passes.size(), 2u);
  g.reset();
  build_consumer_graph(g, false);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_TRUE(culled(g, "producer"));
  EXPECT_EQ(reason(g, "producer"), "nothing reads 'x' v1");
}

TEST_F(Culling, WritingAnImportedResourceSurvives) {
  FrameGraph g;
  const BufferHandle history = g.import_buffer("history", BufferDesc{64}, 9, ResourceState::undefined());
  struct W { BufferHandle out; };
  g.add_pass<W>("accumulate", [&](PassBuilder& b, W& d) { d.out = b.write(history, Use::StorageWrite, Stage::Compute); },
                kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(g.compiled().passes.size(), 1u);
}

TEST_F(Culling, ReadBackKeepsTheWriterAlive) {
  FrameGraph g;
  const One& a = producer(g, "render", "image");
  g.read_back(a.out);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_FALSE(culled(g, "render"));
}

TEST_F(Culling, OverwritingKeepsThePreviousWriter) {
  // b draws on top of what a drew (writing keeps contents), so a must run.
  FrameGraph g;
  const One& a = producer(g, "a", "x");
  const Two& b = g.add_pass<Two>(
      "b", [&](PassBuilder& pb, Two& d) { d.out = pb.write(a.out, Use::ColorAttachment); }, kNoExecute);
  g.read_back(b.out);
  ASSERT_TRUE(g.compile().ok());
  ASSERT_EQ(g.compiled().passes.size(), 2u);
  EXPECT_EQ(g.compiled().passes[0].name, "a");
  EXPECT_EQ(g.compiled().passes[1].name, "b");
}

TEST_F(Culling, PassWithOneNeededOutputSurvives) {
  FrameGraph g;
  const Two& both = g.add_pass<Two>(
      "both",
      [&](PassBuilder& b, Two& d) {
        d.in = b.write(b.create_image("unused", kColor), Use::ColorAttachment);
        d.out = b.write(b.create_image("used", kColor), Use::ColorAttachment);
      },
      kNoExecute);
  g.read_back(both.out);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_FALSE(culled(g, "both"));
}

}  // namespace
}  // namespace penumbra::fg::testing
