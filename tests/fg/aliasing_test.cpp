// Aliasing (compile step 5, transient_assignment.cpp): a transient whose
// lifetime starts after an earlier transient of the same description ended
// takes that one's slot, so one object serves both; one of another
// description shares the earlier one's memory (a memory group); either way
// its first barrier waits for the earlier one's last use, and the plan
// reports the bytes saved.
#include "fg/null_backend.h"
#include "fg/plan_dump.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Aliasing : public FgTest {};

const ImageDesc kTarget{.width = 64, .height = 32, .format = Format::RGBA16F};
const ImageDesc kOther{.width = 64, .height = 32, .format = Format::R32F};

struct Out { ImageHandle out; };
struct InOut { ImageHandle in, out; };

// first -> middle -> last -> sink: `first` and `last` have kTarget's
// description; with `first_read_late`, `last`'s pass reads `first` too, so
// their lifetimes overlap.
const CompiledGraph& build(FrameGraph& g, bool first_read_late) {
  g.reset();
  const ImageHandle first = g.add_pass<Out>(
      "first", [&](PassBuilder& b, Out& d) { d.out = b.write(b.create_image("first", kTarget), Use::ColorAttachment); },
      kNoExecute).out;
  const ImageHandle middle = g.add_pass<InOut>(
      "middle",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(first, Use::SampledRead, Stage::Fragment);
        d.out = b.write(b.create_image("middle", kOther), Use::ColorAttachment);
      },
      kNoExecute).out;
  struct Last { ImageHandle middle, first, out; };
  const ImageHandle last = g.add_pass<Last>(
      "last",
      [&](PassBuilder& b, Last& d) {
        d.middle = b.read(middle, Use::SampledRead, Stage::Fragment);
        if (first_read_late) d.first = b.read(first, Use::SampledRead, Stage::Fragment);
        d.out = b.write(b.create_image("last", kTarget), Use::ColorAttachment);
      },
      kNoExecute).out;
  g.add_pass<InOut>(
      "sink",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(last, Use::SampledRead, Stage::Fragment);
        b.side_effect();
      },
      kNoExecute);
  EXPECT_TRUE(g.compile().ok());
  return g.compiled();
}

TEST_F(Aliasing, ALaterTransientTakesTheSlotOfOneThatEnded) {
  FrameGraph g;
  const CompiledGraph& c = build(g, false);
  const ResourceInfo& first = c.resources[0];
  const ResourceInfo& last = c.resources[2];
  ASSERT_EQ(first.name, "first");
  ASSERT_EQ(last.name, "last");
  EXPECT_EQ(last.pool_slot, first.pool_slot);
  EXPECT_EQ(last.aliases, first.id);
  EXPECT_NE(c.resources[1].pool_slot, first.pool_slot) << "another description, another slot";
  EXPECT_EQ(c.aliased_bytes, 64u * 32u * 8u);
  // Its first barrier waits for `middle`'s read of `first`, contents discarded.
  EXPECT_EQ(last.initial.stages, Stage::Fragment);
  EXPECT_EQ(last.initial.layout, Layout::Undefined);
  bool waits = false;
  for (const CompiledPass& p : c.passes)
    for (const Barrier& b : p.barriers)
      waits = waits || (p.name == "last" && b.name == "last" && b.src.stages == Stage::Fragment);
  EXPECT_TRUE(waits) << plan_text(g);
  EXPECT_NE(plan_text(g).find("aliases 'first'"), std::string::npos) << plan_text(g);
  EXPECT_NE(plan_text(g).find("aliasing: 16384 bytes"), std::string::npos) << plan_text(g);

  NullBackend backend;  // one object behind both
  g.execute(backend);
  EXPECT_EQ(backend.live_objects(), 2u);
  g.release_transients(backend);
}

TEST_F(Aliasing, OverlappingLifetimesNeverShare) {
  FrameGraph g;
  const CompiledGraph& c = build(g, true);
  EXPECT_NE(c.resources[2].pool_slot, c.resources[0].pool_slot);
  EXPECT_EQ(c.resources[2].aliases, kInvalidResource);
  EXPECT_EQ(c.aliased_bytes, 0u);
  EXPECT_EQ(plan_text(g).find("aliasing:"), std::string::npos);
}

// A sink's contents are what the frame is for: nothing takes its slot.
TEST_F(Aliasing, ASinkKeepsItsSlot) {
  FrameGraph g;
  const ImageHandle shown = g.add_pass<Out>(
      "shown", [&](PassBuilder& b, Out& d) { d.out = b.write(b.create_image("shown", kTarget), Use::ColorAttachment); },
      kNoExecute).out;
  g.read_back(shown);
  // Begins after `shown`'s last use: only the sink rule keeps them apart.
  const ImageHandle after = g.add_pass<Out>(
      "after", [&](PassBuilder& b, Out& d) { d.out = b.write(b.create_image("after", kTarget), Use::ColorAttachment); },
      kNoExecute).out;
  g.add_pass<InOut>("use", [&](PassBuilder& b, InOut& d) {
    d.in = b.read(after, Use::SampledRead, Stage::Fragment);
    b.side_effect();
  }, kNoExecute);
  ASSERT_TRUE(g.compile().ok());
  ASSERT_LT(g.compiled().resources[0].last_pass, g.compiled().resources[1].first_pass) << plan_text(g);
  EXPECT_EQ(g.compiled().aliased_bytes, 0u);
  EXPECT_NE(g.compiled().resources[0].pool_slot, g.compiled().resources[1].pool_slot);
}

const BufferDesc kScratch{64u * 32u * 2u};  // half of kOther's bytes

// first (kTarget) -> middle (kOther) -> scratch (a buffer) -> sink: `first`
// ends before `scratch` begins; with `first_read_late` the scratch pass
// reads `first` too, so their lifetimes overlap.
const CompiledGraph& build_mixed(FrameGraph& g, bool first_read_late) {
  g.reset();
  const ImageHandle first = g.add_pass<Out>(
      "first", [&](PassBuilder& b, Out& d) { d.out = b.write(b.create_image("first", kTarget), Use::ColorAttachment); },
      kNoExecute).out;
  const ImageHandle middle = g.add_pass<InOut>(
      "middle",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(first, Use::SampledRead, Stage::Fragment);
        d.out = b.write(b.create_image("middle", kOther), Use::ColorAttachment);
      },
      kNoExecute).out;
  struct Scratch { ImageHandle middle, first; BufferHandle out; };
  const BufferHandle scratch = g.add_pass<Scratch>(
      "scratch",
      [&](PassBuilder& b, Scratch& d) {
        d.middle = b.read(middle, Use::SampledRead, Stage::Compute);
        if (first_read_late) d.first = b.read(first, Use::SampledRead, Stage::Compute);
        d.out = b.write(b.create_buffer("scratch", kScratch), Use::StorageWrite, Stage::Compute);
      },
      kNoExecute).out;
  struct Sink { BufferHandle in; };
  g.add_pass<Sink>(
      "sink",
      [&](PassBuilder& b, Sink& d) {
        d.in = b.read(scratch, Use::StorageRead, Stage::Compute);
        b.side_effect();
      },
      kNoExecute);
  EXPECT_TRUE(g.compile().ok());
  return g.compiled();
}

TEST_F(Aliasing, AnotherDescriptionSharesTheMemoryOfOneThatEnded) {
  FrameGraph g;
  NullBackend backend;
  for (int frame = 0; frame < 2; ++frame) {
    const CompiledGraph& c = build_mixed(g, false);
    const ResourceInfo& first = c.resources[0];
    const ResourceInfo& scratch = c.resources[2];
    ASSERT_EQ(scratch.name, "scratch");
    EXPECT_EQ(scratch.aliases, first.id);
    EXPECT_TRUE(scratch.aliases_memory);
    EXPECT_NE(scratch.pool_slot, first.pool_slot) << "an object of its own";
    EXPECT_EQ(c.aliased_bytes, 64u * 32u * 2u) << "the group holds the larger; the smaller is saved";
    EXPECT_NE(plan_text(g).find("aliases 'first' (its memory)"), std::string::npos) << plan_text(g);
    // Its first barrier waits for `middle`'s read of `first`.
    bool waits = false;
    for (const CompiledPass& p : c.passes)
      for (const Barrier& b : p.barriers)
        waits = waits || (p.name == "scratch" && b.name == "scratch" && b.src.stages == Stage::Fragment);
    EXPECT_TRUE(waits) << plan_text(g);
    if (frame == 1) {  // the group's memory was last left by `scratch` (the sink's read, in compute)
      EXPECT_EQ(first.initial.stages, Stage::Compute) << plan_text(g);
      EXPECT_EQ(first.initial.layout, Layout::Undefined);
    }
    backend.clear_log();
    g.execute(backend);
    const std::string log = backend.log_text();
    EXPECT_EQ(log.find("share memory: 'first', 'scratch'") != std::string::npos, frame == 0) << log;
    EXPECT_EQ(log.find("create_") != std::string::npos, frame == 0) << "the group is kept: " << log;
  }
  EXPECT_EQ(backend.live_objects(), 3u);
  g.release_transients(backend);
  EXPECT_EQ(backend.live_objects(), 0u);
}

TEST_F(Aliasing, OverlappingLifetimesShareNoMemory) {
  FrameGraph g;
  const CompiledGraph& c = build_mixed(g, true);
  EXPECT_EQ(c.resources[2].aliases, kInvalidResource);
  EXPECT_EQ(c.aliased_bytes, 0u);
  NullBackend backend;
  g.execute(backend);
  EXPECT_EQ(backend.log_text().find("share memory"), std::string::npos) << backend.log_text();
  g.release_transients(backend);
}

}  // namespace
}  // namespace penumbra::fg::testing
