// Versioned handles: renaming on write, stale handles, and accesses in
// execute that setup did not declare.
#include "fg/null_backend.h"
#include "fg/plan_dump.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Versioning : public FgTest {};

const ImageDesc kColor{.width = 8, .height = 8, .format = Format::RGBA8Unorm};
struct Data { ImageHandle a, b; BufferHandle buf; };

TEST_F(Versioning, WriteReturnsANewVersionOfTheSameResource) {
  FrameGraph g;
  ImageHandle v0, v1, v2;
  g.add_pass<Data>(
      "first",
      [&](PassBuilder& b, Data&) {
        v0 = b.create_image("x", kColor);
        v1 = b.write(v0, Use::ColorAttachment);
      },
      kNoExecute);
  g.add_pass<Data>("second", [&](PassBuilder& b, Data&) { v2 = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  EXPECT_EQ(v0.id, v1.id);
  EXPECT_EQ(v1.id, v2.id);
  EXPECT_EQ(v0.version, 0u);
  EXPECT_EQ(v1.version, 1u);
  EXPECT_EQ(v2.version, 2u);
  g.read_back(v2);
  ASSERT_TRUE(g.compile().ok());
  const std::string plan = plan_text(g);
  EXPECT_NE(plan.find("write 'x' v0 -> v1 as ColorAttachment"), std::string::npos) << plan;
  EXPECT_NE(plan.find("write 'x' v1 -> v2 as ColorAttachment"), std::string::npos) << plan;
}

TEST_F(Versioning, TheLatestImageOfANameIsItsNewestVersion) {
  FrameGraph g;
  EXPECT_FALSE(g.latest_image("x").valid()) << "nothing declared yet";
  ImageHandle v1, v2;
  g.add_pass<Data>(
      "first",
      [&](PassBuilder& b, Data&) {
        b.create_image("other", kColor);
        v1 = b.write(b.create_image("x", kColor), Use::ColorAttachment);
      },
      kNoExecute);
  EXPECT_EQ(g.latest_image("x"), v1);
  g.add_pass<Data>("second", [&](PassBuilder& b, Data&) { v2 = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  const BufferHandle buffer = g.create_buffer("y", {64});
  EXPECT_EQ(g.latest_image("x"), v2);
  EXPECT_EQ(g.latest_image("x").version, 2u);
  EXPECT_FALSE(g.latest_image("y").valid()) << "a buffer is not an image: " << buffer.id;
  EXPECT_FALSE(g.latest_image("z").valid());
  g.reset();
  EXPECT_FALSE(g.latest_image("x").valid()) << "handles end with the frame";
}

TEST_F(Versioning, ReadReturnsTheSameHandle) {
  FrameGraph g;
  const ImageHandle x = g.import_image("x", kColor, 1, ResourceState::of(Use::SampledRead, Stage::Fragment));
  ImageHandle seen;
  g.add_pass<Data>("reader", [&](PassBuilder& b, Data&) { seen = b.read(x, Use::SampledRead, Stage::Fragment); },
                   kNoExecute);
  EXPECT_EQ(seen, x);
}

TEST_F(Versioning, ReadingTheNewVersionOrdersAfterItsWriter) {
  // write2 is held back behind `late` (declared after the reader), so only
  // the v2 dependency keeps the reader from running before write2.
  FrameGraph g;
  ImageHandle v1, v2;
  g.add_pass<Data>("write1", [&](PassBuilder& b, Data&) { v1 = b.write(b.create_image("x", kColor), Use::ColorAttachment); },
                   kNoExecute);
  g.add_pass<Data>("write2", [&](PassBuilder& b, Data&) { v2 = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  g.add_pass<Data>(
      "reader",
      [&](PassBuilder& b, Data& d) {
        d.a = b.read(v2, Use::SampledRead, Stage::Fragment);
        b.side_effect();
      },
      kNoExecute);
  g.add_pass<Data>("late", [&](PassBuilder& b, Data&) { b.side_effect(); }, kNoExecute);
  g.add_dependency("late", "write2");
  ASSERT_TRUE(g.compile().ok());
  std::vector<std::string> order;
  for (const CompiledPass& p : g.compiled().passes) order.push_back(p.name);
  EXPECT_EQ(order, (std::vector<std::string>{"write1", "late", "write2", "reader"}));
  const std::string plan = plan_text(g);
  EXPECT_NE(plan.find("read  'x' v2 as SampledRead"), std::string::npos) << plan;
}

TEST_F(Versioning, StaleReadAssertsWithPassResourceAndVersions) {
  FrameGraph g;
  ImageHandle v1;
  g.add_pass<Data>("gbuffer", [&](PassBuilder& b, Data&) { v1 = b.write(b.create_image("albedo", kColor), Use::ColorAttachment); },
                   kNoExecute);
  g.add_pass<Data>("decals", [&](PassBuilder& b, Data& d) { d.a = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  expect_assert(
      [&] {
        g.add_pass<Data>("lighting", [&](PassBuilder& b, Data& d) { d.a = b.read(v1, Use::SampledRead, Stage::Fragment); },
                         kNoExecute);
      },
      {"pass 'lighting'", "stale handle 'albedo' v1", "'decals' wrote v2", "latest is v2"});
}

TEST_F(Versioning, StaleWriteAsserts) {
  FrameGraph g;
  ImageHandle v1;
  g.add_pass<Data>("a", [&](PassBuilder& b, Data&) { v1 = b.write(b.create_image("x", kColor), Use::ColorAttachment); },
                   kNoExecute);
  g.add_pass<Data>("b", [&](PassBuilder& b, Data& d) { d.a = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  expect_assert(
      [&] { g.add_pass<Data>("c", [&](PassBuilder& b, Data& d) { d.a = b.write(v1, Use::ColorAttachment); }, kNoExecute); },
      {"pass 'c'", "'x' v1", "v2"});
}

TEST_F(Versioning, StaleHandleToPresentAsserts) {
  FrameGraph g;
  const ImageHandle swap = g.import_image("swapchain", kColor, 1, ResourceState::undefined());
  g.add_pass<Data>("draw", [&](PassBuilder& b, Data& d) { d.a = b.write(swap, Use::ColorAttachment); }, kNoExecute);
  expect_assert([&] { g.present(swap); }, {"present()", "'swapchain' v0", "v1 is the latest"});
}

TEST_F(Versioning, UndeclaredAccessInExecuteAsserts) {
  FrameGraph g;
  const ImageHandle other = g.import_image("other", kColor, 2, ResourceState::undefined());
  const ImageHandle mine = g.import_image("mine", kColor, 3, ResourceState::undefined());
  g.add_pass<Data>(
      "sneaky",
      [&](PassBuilder& b, Data& d) { d.a = b.write(mine, Use::ColorAttachment); },
      [&](const Data&, PassContext& ctx) { (void)ctx.image(other); });
  ASSERT_TRUE(g.compile().ok());
  NullBackend backend;
  expect_assert([&] { g.execute(backend); }, {"pass 'sneaky'", "'other' v0", "did not declare it in setup"});
}

TEST_F(Versioning, WrongVersionInExecuteAsserts) {
  FrameGraph g;
  ImageHandle v1;
  g.add_pass<Data>("a", [&](PassBuilder& b, Data&) { v1 = b.write(b.create_image("x", kColor), Use::ColorAttachment); },
                   kNoExecute);
  g.add_pass<Data>("b", [&](PassBuilder& b, Data& d) { d.a = b.write(v1, Use::ColorAttachment); }, kNoExecute);
  g.add_pass<Data>(
      "d",
      [&](PassBuilder& b, Data& d) {
        d.a = b.read(ImageHandle{v1.id, 2}, Use::SampledRead, Stage::Fragment);
        b.side_effect();
      },
      [&](const Data&, PassContext& ctx) { (void)ctx.image(v1); });  // declared v2, asks for v1
  ASSERT_TRUE(g.compile().ok());
  NullBackend backend;
  expect_assert([&] { g.execute(backend); }, {"pass 'd'", "'x' v1", "declared it in setup as v2 (read)"});
  g.release_transients(backend);
}

TEST_F(Versioning, DeclaredAccessInExecuteGivesThePhysicalObject) {
  FrameGraph g;
  const ImageHandle swap = g.import_image("swapchain", kColor, 0xABC, ResourceState::undefined());
  PhysicalImage seen;
  const Data& d = g.add_pass<Data>(
      "draw", [&](PassBuilder& b, Data& data) { data.a = b.write(swap, Use::ColorAttachment); },
      [&](const Data& data, PassContext& ctx) { seen = ctx.image(data.a); });
  g.present(d.a);
  ASSERT_TRUE(g.compile().ok());
  NullBackend backend;
  g.execute(backend);
  EXPECT_EQ(seen.handle, 0xABCu);
  EXPECT_EQ(seen.layout, Layout::ColorAttachment);
  EXPECT_EQ(seen.desc, kColor);
  EXPECT_TRUE(has_use(seen.uses, Use::ColorAttachment));
}

TEST_F(Versioning, MisusesAssertWithTheirNames) {
  FrameGraph g;
  const ImageHandle color = g.import_image("color", kColor, 1, ResourceState::undefined());
  const BufferHandle buf = g.import_buffer("args", BufferDesc{16}, 2, ResourceState::undefined());
  auto pass = [&](const char* name, auto&& setup) { g.add_pass<Data>(name, setup, kNoExecute); };
  expect_assert([&] { pass("p1", [&](PassBuilder& b, Data& d) { d.a = b.read(color, Use::ColorAttachment); }); },
                {"pass 'p1'", "'color' v0", "declare it with write()"});
  expect_assert([&] { pass("p2", [&](PassBuilder& b, Data& d) { d.a = b.read(color, Use::SampledRead); }); },
                {"pass 'p2'", "'color'", "shader stage"});
  expect_assert([&] { pass("p3", [&](PassBuilder& b, Data& d) { d.a = b.write(color, Use::DepthAttachmentWrite); }); },
                {"pass 'p3'", "not a depth format"});
  expect_assert([&] { pass("p4", [&](PassBuilder& b, Data& d) { d.buf = b.read(buf, Use::SampledRead, Stage::Fragment); }); },
                {"pass 'p4'", "'args'", "not a use for a buffer"});
  expect_assert(
      [&] {
        pass("p5", [&](PassBuilder& b, Data& d) {
          d.a = b.read(color, Use::SampledRead, Stage::Fragment);
          d.a = b.write(color, Use::StorageWrite, Stage::Compute);
        });
      },
      {"pass 'p5'", "'color'", "one layout"});
  expect_assert(
      [&] {
        pass("p6", [&](PassBuilder& b, Data& d) {
          d.a = b.read(b.create_image("fresh", kColor), Use::SampledRead, Stage::Fragment);
        });
      },
      {"pass 'p6'", "'fresh' v0", "nothing wrote it"});
  expect_assert([&] { pass("p1", [](PassBuilder&, Data&) {}); }, {"two passes are named 'p1'"});
  expect_assert([&] { g.present(ImageHandle{}); }, {"present()", "invalid"});
  expect_assert([&] { g.add_dependency("p1", "nope"); }, {"no pass named 'nope'"});
}

}  // namespace
}  // namespace penumbra::fg::testing
