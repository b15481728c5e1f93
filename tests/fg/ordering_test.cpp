// Ordering: declaration order as tie-break, write-after-read, cycles.
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Ordering : public FgTest {};

const ImageDesc kColor{.width = 8, .height = 8, .format = Format::RGBA8Unorm};
struct Data { ImageHandle a; };

std::vector<std::string> order_of(const FrameGraph& g) {
  std::vector<std::string> names;
  for (const CompiledPass& p : g.compiled().passes) names.push_back(p.name);
  return names;
}

void side_effect_pass(FrameGraph& g, const char* name) {
  g.add_pass<Data>(name, [](PassBuilder& b, Data&) { b.side_effect(); }, kNoExecute);
}

TEST_F(Ordering, IndependentPassesRunInDeclarationOrder) {
  FrameGraph g;
  for (const char* name : {"c", "a", "d", "b"}) side_effect_pass(g, name);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(order_of(g), (std::vector<std::string>{"c", "a", "d", "b"}));
}

TEST_F(Ordering, ExplicitDependencyReorders) {
  FrameGraph g;
  for (const char* name : {"a", "b", "c"}) side_effect_pass(g, name);
  g.add_dependency("c", "a");
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(order_of(g), (std::vector<std::string>{"b", "c", "a"}));
}

TEST_F(Ordering, WriteAfterReadRunsTheReaderFirst) {
  // The reader of v1 depends on `late`, declared after the writer of v2. The
  // write-after-read edge must still hold the writer back until the reader ran.
  FrameGraph g;
  const ImageHandle x = g.import_image("x", kColor, 1, ResourceState::undefined());
  ImageHandle v1;
  g.add_pass<Data>("a", [&](PassBuilder& b, Data&) { v1 = b.write(x, Use::ColorAttachment); }, kNoExecute);
  g.add_pass<Data>(
      "reader",
      [&](PassBuilder& b, Data& d) {
        d.a = b.read(v1, Use::SampledRead, Stage::Fragment);
        b.side_effect();
      },
      kNoExecute);
  g.add_pass<Data>("overwrite", [&](PassBuilder& b, Data& d) { d.a = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  side_effect_pass(g, "late");
  g.add_dependency("late", "reader");
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(order_of(g), (std::vector<std::string>{"a", "late", "reader", "overwrite"}));
}

TEST_F(Ordering, CycleIsReportedWithThePasses) {
  FrameGraph g;
  ImageHandle v1;
  g.add_pass<Data>("depth", [&](PassBuilder& b, Data&) { v1 = b.write(b.create_image("z", ImageDesc{.width = 8, .height = 8, .format = Format::D32F}), Use::DepthAttachmentWrite); },
                   kNoExecute);
  g.add_pass<Data>(
      "shade",
      [&](PassBuilder& b, Data& d) {
        d.a = b.read(v1, Use::DepthAttachmentRead);
        b.side_effect();
      },
      kNoExecute);
  side_effect_pass(g, "unrelated");
  g.add_dependency("shade", "depth");
  const Status status = g.compile();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message,
            "frame graph has a dependency cycle: 'depth' -> 'shade' (reads 'z' v1), 'shade' -> 'depth' (add_dependency())");
  EXPECT_FALSE(g.is_compiled());
}

TEST_F(Ordering, LongerCycleNamesEveryPass) {
  FrameGraph g;
  for (const char* name : {"a", "b", "c"}) side_effect_pass(g, name);
  g.add_dependency("a", "b");
  g.add_dependency("b", "c");
  g.add_dependency("c", "a");
  const Status status = g.compile();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message,
            "frame graph has a dependency cycle: 'a' -> 'b' (add_dependency()), 'b' -> 'c' (add_dependency()), "
            "'c' -> 'a' (add_dependency())");
}

TEST_F(Ordering, DependencyOnACulledPassIsIgnored) {
  FrameGraph g;
  side_effect_pass(g, "kept");
  g.add_pass<Data>("culled", [](PassBuilder&, Data&) {}, kNoExecute);
  g.add_dependency("culled", "kept");
  g.add_dependency("kept", "culled");
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(order_of(g), (std::vector<std::string>{"kept"}));
}

}  // namespace
}  // namespace penumbra::fg::testing
