// FrameLoop::capture (frame/frame_capture.h): one readback API over the
// graph. What is asked for is copied with its description; what is not, or
// what the frame did not make, is an error saying which; and what only a
// capture reads is culled in frames that do not ask for it. GPU tests:
// lavapipe under validation.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "frame/frame_loop.h"
#include "gpu/testing/gpu_test_fixture.h"

namespace penumbra::render {
namespace {

const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

class CaptureTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(std::vector<std::string> captures, uint32_t sampling_view = 0) {
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    options.scene_path = kScene;
    ShadowSettings s;
    s.technique = ShadowTechnique::Vir;
    s.views = 4;
    s.resolution = 64;
    s.vir.sampling_view = sampling_view;
    options.shadow_settings = s;
    options.captures = std::move(captures);
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }
};

TEST_F(CaptureTest, WhatIsAskedForComesWithItsDescription) {
  auto loop = make_loop({"visibility", "shadow_maps"});
  ASSERT_TRUE(loop);
  ASSERT_TRUE(loop->render_offscreen().ok());
  const Result<Capture> color = loop->capture("color");
  ASSERT_TRUE(color) << color.error().message;
  EXPECT_EQ(color.value().desc.width, 160u);
  EXPECT_EQ(color.value().desc.height, 90u);
  EXPECT_EQ(color.value().bytes.size(), size_t{160} * 90 * 4);
  EXPECT_TRUE(color.value().floats().empty()) << "RGBA8 texels are not floats";
  const Result<Capture> visibility = loop->capture("visibility");
  ASSERT_TRUE(visibility) << visibility.error().message;
  EXPECT_EQ(visibility.value().desc.format, fg::Format::R32F);
  const std::vector<float> v = visibility.value().floats();
  ASSERT_EQ(v.size(), size_t{160} * 90);
  size_t lit = 0, shadowed = 0;
  for (float x : v) {
    EXPECT_TRUE(x >= 0.0f && x <= 1.0f) << x;
    lit += x > 0.99f;
    shadowed += x < 0.01f;
  }
  EXPECT_GT(lit, 0u);
  EXPECT_GT(shadowed, 0u) << "the scene's occluders shadow part of the ground";
  const Result<Capture> maps = loop->capture("shadow_maps");
  ASSERT_TRUE(maps) << maps.error().message;
  EXPECT_EQ(maps.value().desc.layers, 4u);
  EXPECT_EQ(maps.value().desc.width, 64u);
  EXPECT_EQ(maps.value().floats().size(), size_t{4} * 64 * 64);
  EXPECT_EQ(maps.value().frame, loop->graph().frame_index());
  EXPECT_NE(loop->plan_text().find("capture_shadow_maps (declared"), std::string::npos) << loop->plan_text();
}

TEST_F(CaptureTest, WhatIsNotThereIsAnErrorThatSaysWhy) {
  auto loop = make_loop({});
  ASSERT_TRUE(loop);
  const Status unknown = loop->set_capture("depth_of_field");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("no such capture point (there are color, visibility, shadow_maps"),
            std::string::npos)
      << unknown.error().message;
  ASSERT_TRUE(loop->render_offscreen().ok());
  const Result<Capture> not_asked = loop->capture("visibility");
  ASSERT_FALSE(not_asked);
  EXPECT_NE(not_asked.error().message.find("not asked for"), std::string::npos) << not_asked.error().message;
  EXPECT_EQ(loop->plan_text().find("capture_visibility"), std::string::npos) << "nothing copied that nobody asked for";

  // Asked for, but shadows off: the frame makes no visibility image.
  ASSERT_TRUE(loop->set_capture("visibility").ok());
  loop->set_shadows(false);
  ASSERT_TRUE(loop->render_offscreen().ok());
  const Result<Capture> off = loop->capture("visibility");
  ASSERT_FALSE(off);
  EXPECT_NE(off.error().message.find("made no such image"), std::string::npos) << off.error().message;
  // And on again: it is there.
  loop->set_shadows(true);
  ASSERT_TRUE(loop->render_offscreen().ok());
  EXPECT_TRUE(loop->capture("visibility").ok());
}

// The sampling-rate view is read by a capture or a debug view only: without
// either the graph culls it (and the plan says so); with a capture it runs.
// The broken variant: the capture asked for on a frame without the view.
TEST_F(CaptureTest, WhatOnlyACaptureReadsIsCulledWithoutOne) {
  auto without = make_loop({}, 1);
  ASSERT_TRUE(without);
  ASSERT_TRUE(without->render_offscreen().ok());
  const std::string plan = without->plan_text();
  const size_t culled = plan.find("\nculled:\n");
  ASSERT_NE(culled, std::string::npos) << plan;
  EXPECT_NE(plan.find("  vir_sampling_view (declared", culled), std::string::npos) << plan;
  EXPECT_EQ(plan.find("] vir_sampling_view (declared"), std::string::npos) << plan;

  auto with = make_loop({"sampling_view"}, 1);
  ASSERT_TRUE(with);
  ASSERT_TRUE(with->render_offscreen().ok());
  EXPECT_NE(with->plan_text().find("] vir_sampling_view (declared"), std::string::npos) << with->plan_text();
  const Result<Capture> view = with->capture("sampling_view");
  ASSERT_TRUE(view) << view.error().message;
  EXPECT_EQ(view.value().desc.width, 64u);
  EXPECT_EQ(view.value().bytes.size(), size_t{64} * 64 * 4);

  auto no_view = make_loop({"sampling_view"}, 0);
  ASSERT_TRUE(no_view);
  ASSERT_TRUE(no_view->render_offscreen().ok());
  EXPECT_FALSE(no_view->capture("sampling_view").ok()) << "no sampling view was made";
}

// The frame's descriptor sets allocated (no push descriptors: the backend's
// per-slot arenas and the modules' own), two frames in flight: the same image,
// bit for bit, as pushed descriptors give, for the built-in scene and each
// area-light technique. Before the arenas filled the bindings a pass leaves
// out, this crashed lavapipe on the first frame.
class PooledDescriptorsTest : public GpuTest {
 protected:
  DeviceOptions device_options() const override {
    DeviceOptions options = GpuTest::device_options();
    options.use_push_descriptors = false;
    return options;
  }
  static std::vector<uint8_t> render(Device& device, std::optional<ShadowTechnique> technique) {
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    if (technique) options.scene_path = kScene;  // else the built-in scene
    options.frames_in_flight = 2;
    options.shadow_technique = technique;
    options.shadow_views = 4;
    options.shadow_resolution = 64;
    auto loop = FrameLoop::create(device, options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return {};
    for (int frame = 0; frame < 3; ++frame) EXPECT_TRUE(loop.value()->render_offscreen().ok());
    auto color = loop.value()->capture("color");
    EXPECT_TRUE(color) << color.error().message;
    return color ? color.value().bytes : std::vector<uint8_t>{};
  }
};

TEST_F(PooledDescriptorsTest, TheSameImageAsPushedDescriptors) {
  ASSERT_FALSE(device().extensions.push_descriptor);
  auto pushed = create_device(GpuTest::device_options());
  ASSERT_TRUE(pushed) << pushed.error().message;
  ASSERT_TRUE(pushed.value()->extensions.push_descriptor);
  const std::optional<ShadowTechnique> scenes[] = {std::nullopt, ShadowTechnique::Mvr, ShadowTechnique::Pcss,
                                                   ShadowTechnique::Vir};
  for (const std::optional<ShadowTechnique>& technique : scenes) {
    const std::vector<uint8_t> pooled = render(device(), technique);
    const std::vector<uint8_t> reference = render(*pushed.value(), technique);
    ASSERT_FALSE(pooled.empty());
    EXPECT_EQ(pooled, reference) << (technique ? "technique " + std::to_string(static_cast<int>(*technique))
                                               : std::string("the built-in scene"));
  }
}

}  // namespace
}  // namespace penumbra::render
