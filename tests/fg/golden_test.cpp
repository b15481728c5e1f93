// The first-frame-like graph as text plan and Graphviz, shadows on and off,
// against reviewed golden files.
#include "fg/plan_dump.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Golden : public FgTest {};

std::string compiled_plan(bool shadows, bool dot) {
  FrameGraph graph;
  build_first_frame(graph, shadows);
  EXPECT_TRUE(graph.compile().ok());
  return dot ? plan_dot(graph) : plan_text(graph);
}

TEST_F(Golden, FirstFrameShadowsOnText) { expect_golden("first_frame_shadows_on.txt", compiled_plan(true, false)); }
TEST_F(Golden, FirstFrameShadowsOnDot) { expect_golden("first_frame_shadows_on.dot", compiled_plan(true, true)); }
TEST_F(Golden, FirstFrameShadowsOffText) { expect_golden("first_frame_shadows_off.txt", compiled_plan(false, false)); }
TEST_F(Golden, FirstFrameShadowsOffDot) { expect_golden("first_frame_shadows_off.dot", compiled_plan(false, true)); }

TEST_F(Golden, SameGraphTwiceGivesIdenticalDumps) {
  EXPECT_EQ(compiled_plan(true, false), compiled_plan(true, false));
  EXPECT_EQ(compiled_plan(true, true), compiled_plan(true, true));
  EXPECT_NE(compiled_plan(true, false), compiled_plan(false, false));
}

TEST_F(Golden, RebuiltFrameOnSameGraphPlansTheSamePasses) {
  // Frame 1 on the same graph differs only where the pool now remembers frame 0.
  FrameGraph graph;
  build_first_frame(graph, true);
  ASSERT_TRUE(graph.compile().ok());
  const std::string first = plan_text(graph);
  graph.reset();
  build_first_frame(graph, true);
  ASSERT_TRUE(graph.compile().ok());
  const std::string second = plan_text(graph);
  EXPECT_NE(second.find("frame 1"), std::string::npos);
  // Compiling without executing leaves no state history, so only the pool
  // assignment differs: the slots frame 0 created are reused.
  std::string expected = first.substr(first.find("execution order"));
  for (size_t at; (at = expected.find("(new)")) != std::string::npos;) expected.replace(at, 5, "(reused)");
  EXPECT_EQ(expected, second.substr(second.find("execution order")));
}

}  // namespace
}  // namespace penumbra::fg::testing
