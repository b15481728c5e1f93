// Persistent (history) resources: the graph imports one in the state the last
// compiled frame left it in, and starts it undefined when its physical
// object or its description changed (reallocated).
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Persistent : public FgTest {};

struct Write { BufferHandle out; };
struct Read { BufferHandle in; };

// One frame: a pass writes the persistent buffer `kept` and another reads it
// as vertices; returns the state the buffer started the frame in.
ResourceState frame(FrameGraph& g, uint64_t size, uint64_t physical, bool write) {
  g.reset();
  const BufferHandle kept = g.import_persistent_buffer("kept", {size}, physical);
  BufferHandle current = kept;
  if (write)
    current = g.add_pass<Write>(
                   "fill", [&](PassBuilder& b, Write& d) { d.out = b.write(kept, Use::StorageWrite, Stage::Compute); },
                   kNoExecute)
                  .out;
  g.add_pass<Read>(
      "draw",
      [&](PassBuilder& b, Read& d) {
        d.in = b.read(current, Use::VertexBuffer);
        b.side_effect();
      },
      kNoExecute);
  EXPECT_TRUE(g.compile().ok());
  return g.compiled().resources.at(kept.id).initial;
}

TEST_F(Persistent, TheStateCarriesOverFromTheLastFrameThatUsedIt) {
  FrameGraph g;
  EXPECT_EQ(frame(g, 256, 0x1000, true), ResourceState::undefined()) << "first frame: nothing to carry";
  const ResourceState after_draw = ResourceState::of(Use::VertexBuffer);
  EXPECT_EQ(frame(g, 256, 0x1000, false), after_draw) << "last frame ended reading it as vertices";
  EXPECT_EQ(frame(g, 256, 0x1000, false), after_draw);
  g.reset();
  ASSERT_TRUE(g.compile().ok());  // a frame that does not import it keeps its history
  EXPECT_EQ(frame(g, 256, 0x1000, true), after_draw);
}

TEST_F(Persistent, AReallocatedObjectStartsUndefined) {
  FrameGraph g;
  frame(g, 256, 0x1000, true);
  EXPECT_EQ(frame(g, 512, 0x1000, true), ResourceState::undefined()) << "it grew: contents discarded";
  EXPECT_EQ(frame(g, 512, 0x2000, true), ResourceState::undefined()) << "another object under the name";
  EXPECT_NE(frame(g, 512, 0x2000, true), ResourceState::undefined());
  g.clear_history();
  EXPECT_EQ(frame(g, 512, 0x2000, true), ResourceState::undefined()) << "the owner cleared the history";
}

}  // namespace
}  // namespace penumbra::fg::testing
