// The first real frame on lavapipe, under validation (GpuTest fails on any
// error; the ctest entry *_sync runs it again with synchronization validation):
// the hard shadow is where it must be, a broken shadow pass is caught, turning
// the shadow off culls its pass from plan and trace, frames are deterministic,
// and the image matches a reference within a stated tolerance.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fg/trace.h"
#include "gpu/readback.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "image_compare.h"
#include "frame/frame_loop.h"
#include "support/shadow_probe.h"
#include "support/broken_variants.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

// The check the issue asks for: the shadowed ground is darker than the lit
// ground by a stated margin. Shadowed receives ambient only (0.18 of the
// lit value at this light angle, ratio about 0.2); 0.6 leaves room for PCF
// edges while a missing shadow (ratio about 1) fails clearly.
constexpr float kMaxShadowedToLitRatio = 0.6f;
// Reference image tolerance: RMSE on the 0..255 scale. Lavapipe renders the
// same image bit for bit run to run; 2.0 allows another driver's rasterization
// rules on edges, while the missing shadow alone moves it past 6.
constexpr double kReferenceRmseTolerance = 2.0;
constexpr uint32_t kWidth = 320, kHeight = 180;

class FirstFrameTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(bool shadows = true) {
    FrameLoopOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.shadows = shadows;
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }

  static testing::RgbaImage render_frames(FrameLoop& loop, int frames) {
    for (int i = 0; i < frames; ++i) {
      Status status = loop.render_offscreen();
      EXPECT_TRUE(status.ok()) << status.error().message;
    }
    return {loop.width(), loop.height(), test_support::captured_pixels(loop)};
  }

  static ShadowContrast contrast(const FrameLoop& loop, const testing::RgbaImage& image) {
    auto probe = find_shadow_probe(loop.packet(), image.width, image.height);
    EXPECT_TRUE(probe.has_value()) << "the built-in scene must have a shadowed and a lit ground point in view";
    return probe ? measure_shadow_contrast(image.pixels, image.width, image.height, *probe) : ShadowContrast{};
  }
};

TEST_F(FirstFrameTest, ShadowedGroundIsDarkerThanLitGround) {
  auto loop = make_loop();
  ASSERT_TRUE(loop);
  const testing::RgbaImage image = render_frames(*loop, 2);
  const ShadowContrast c = contrast(*loop, image);
  std::printf("shadowed %.3f lit %.3f ratio %.3f\n", c.shadowed_luminance, c.lit_luminance, c.ratio());
  EXPECT_GT(c.lit_luminance, 0.3f);
  EXPECT_LT(c.ratio(), kMaxShadowedToLitRatio)
      << "shadowed " << c.shadowed_luminance << " lit " << c.lit_luminance;
}

TEST_F(FirstFrameTest, BrokenShadowPassFailsTheShadowCheck) {
  auto loop = make_loop();
  ASSERT_TRUE(loop);
  test_support::empty_directional_shadow_map(*loop);
  const testing::RgbaImage image = render_frames(*loop, 2);
  const ShadowContrast c = contrast(*loop, image);
  std::printf("broken: shadowed %.3f lit %.3f ratio %.3f\n", c.shadowed_luminance, c.lit_luminance, c.ratio());
  EXPECT_GE(c.ratio(), kMaxShadowedToLitRatio) << "the check must catch a shadow pass that writes nothing";
}

TEST_F(FirstFrameTest, ShadowOffCullsTheShadowPassFromPlanAndTrace) {
  auto loop = make_loop(false);
  ASSERT_TRUE(loop);
  render_frames(*loop, 2);
  const fg::CompiledGraph& compiled = loop->graph().compiled();
  for (const fg::CompiledPass& pass : compiled.passes) EXPECT_NE(pass.name, "shadow_map");
  ASSERT_EQ(compiled.culled.size(), 1u);
  EXPECT_EQ(compiled.culled[0].name, "shadow_map");
  EXPECT_NE(loop->plan_text().find("shadow_map (declared 1, system directional_shadow): nothing reads 'shadow_map' v1"), std::string::npos)
      << loop->plan_text();

  fg::TraceWriter trace;
  trace.add_frame(loop->graph().last_timings());
  const std::string json = trace.json();
  EXPECT_EQ(json.find("\"name\":\"shadow_map\",\"ph\":\"X\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\":\"shade\""), std::string::npos);

  // And with the shadow on, the same frame executes it.
  loop->set_shadows(true);
  render_frames(*loop, 1);
  bool executed = false;
  for (const fg::CompiledPass& pass : loop->graph().compiled().passes) executed |= pass.name == "shadow_map";
  EXPECT_TRUE(executed);
  EXPECT_TRUE(loop->graph().compiled().culled.empty());
}

TEST_F(FirstFrameTest, SameInputsGiveTheSamePlanAndImage) {
  auto first = make_loop();
  auto second = make_loop();
  ASSERT_TRUE(first && second);
  const testing::RgbaImage a = render_frames(*first, 3);
  const testing::RgbaImage b = render_frames(*second, 3);
  EXPECT_EQ(first->plan_text(), second->plan_text());
  EXPECT_EQ(first->plan_dot(), second->plan_dot());
  EXPECT_TRUE(a.pixels == b.pixels) << "RMSE " << testing::rgb_rmse(a, b);
}

// The reference was written by this test with PENUMBRA_UPDATE_REFERENCE=1 on
// lavapipe (Mesa 22.3.6) and checked by eye: tests/render/reference/first_frame.png.
TEST_F(FirstFrameTest, MatchesReferenceImageAndBrokenVariantDoesNot) {
  const std::string reference_path = std::string(PENUMBRA_TEST_SOURCE_DIR) + "/reference/first_frame.png";
  auto loop = make_loop();
  ASSERT_TRUE(loop);
  const testing::RgbaImage image = render_frames(*loop, 2);
  // Updating is a step of its own that never passes: write, fail, look at the image, run again.
  if (const char* update = std::getenv("PENUMBRA_UPDATE_REFERENCE"); update && std::string(update) == "1") {
    ASSERT_TRUE(write_png(reference_path, image.width, image.height, image.pixels).ok());
    FAIL() << "rewrote " << reference_path << " (PENUMBRA_UPDATE_REFERENCE=1): check it by eye and run again "
           << "without the variable";
  }
  auto reference = testing::load_png(reference_path);
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  EXPECT_LE(testing::rgb_rmse(image, reference.value()), kReferenceRmseTolerance);

  auto broken = make_loop();
  ASSERT_TRUE(broken);
  test_support::empty_directional_shadow_map(*broken);
  const testing::RgbaImage broken_image = render_frames(*broken, 2);
  EXPECT_GT(testing::rgb_rmse(broken_image, reference.value()), kReferenceRmseTolerance)
      << "the reference comparison must catch a missing shadow";
}

}  // namespace
}  // namespace penumbra::render
