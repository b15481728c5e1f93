// The demo's overlay on lavapipe, under validation (GpuTest fails on any
// error; game_tests_sync_validation runs it again with synchronization
// validation): drawn through the frame graph's "overlay" pass, it changes the
// frame inside its windows and nothing far from them; an overlay that records
// nothing and one that clears instead of loading are both caught by the same
// check; resizes and forgotten targets leave no validation error behind; and
// the model comes from the frame graph's timings and pool and VIR's counts; the
// settings panel, driven by the mouse through ImGui's io, sends its edits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <tuple>
#include <cstdlib>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>

#include "fg/transient_pool.h"
#include "game/overlay.h"
#include "gpu/readback.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "points/vir_points.h"
#include "render/shadow_settings_schema.h"
#include "frame/frame_loop.h"
#include "support/frame_captures.h"

namespace penumbra::game {
namespace {

constexpr uint32_t kWidth = 960, kHeight = 540;
// Pixels this close to a window may differ by its border and anti-aliasing.
constexpr float kEdgeMargin = 4.0f;
// The statistics window's background covers the frame at 85% opacity, so
// nearly every pixel in it changes; 0.9 leaves room for pixels where the
// blend happens to round to the scene's colour, while an overlay that draws
// nothing changes none.
constexpr double kMinChangedInside = 0.9;

struct Frame {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
  bool differs_at(const Frame& other, uint32_t x, uint32_t y) const {
    const size_t i = (size_t{y} * width + x) * 4;
    return rgba[i] != other.rgba[i] || rgba[i + 1] != other.rgba[i + 1] || rgba[i + 2] != other.rgba[i + 2];
  }
};

bool inside(const OverlayRect& rect, float x, float y, float grow) {
  return x >= rect.x - grow && x < rect.x + rect.width + grow && y >= rect.y - grow && y < rect.y + rect.height + grow;
}

// The check the issue asks for: the overlay changed the pixels of its
// statistics window and none of the pixels far from every window.
struct OverlayCheck {
  double changed_inside = 0.0;  // fraction of the statistics window's pixels (its edges left out)
  uint64_t far_pixels = 0;      // pixels farther than kEdgeMargin from every window
  uint64_t changed_far = 0;     // of those, how many changed
  bool passed() const { return changed_inside >= kMinChangedInside && far_pixels > 0 && changed_far == 0; }
};

std::ostream& operator<<(std::ostream& out, const OverlayCheck& c) {
  return out << "changed inside " << c.changed_inside << ", changed far " << c.changed_far << " of " << c.far_pixels;
}

OverlayCheck check_overlay(const Frame& without, const Frame& with, std::span<const OverlayRect> windows) {
  EXPECT_EQ(without.rgba.size(), with.rgba.size());
  EXPECT_FALSE(windows.empty());
  OverlayCheck check;
  if (without.rgba.size() != with.rgba.size() || windows.empty()) return check;
  uint64_t inside_pixels = 0, changed_inside = 0;
  for (uint32_t y = 0; y < with.height; ++y) {
    for (uint32_t x = 0; x < with.width; ++x) {
      const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
      const bool changed = with.differs_at(without, x, y);
      if (inside(windows[0], px, py, -kEdgeMargin)) {
        ++inside_pixels;
        changed_inside += changed ? 1 : 0;
      }
      const bool near_a_window = std::any_of(windows.begin(), windows.end(),
                                             [&](const OverlayRect& w) { return inside(w, px, py, kEdgeMargin); });
      if (!near_a_window) {
        ++check.far_pixels;
        check.changed_far += changed ? 1 : 0;
      }
    }
  }
  check.changed_inside = inside_pixels > 0 ? static_cast<double>(changed_inside) / static_cast<double>(inside_pixels) : 0.0;
  return check;
}

class OverlayTest : public GpuTest {
 protected:
  std::unique_ptr<render::FrameLoop> make_loop() {
    render::FrameLoopOptions options;  // the built-in scene, one frame in flight
    options.width = kWidth;
    options.height = kHeight;
    auto loop = render::FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }

  std::unique_ptr<Overlay> make_overlay(bool clear_target = false) {
    OverlayOptions options;
    options.color_format = VK_FORMAT_R8G8B8A8_UNORM;  // the offscreen colour image
    options.frames_in_flight = 1;
    options.display_size = {kWidth, kHeight};
    options.debug_clear_target = clear_target;
    auto overlay = Overlay::create(device(), options);
    EXPECT_TRUE(overlay.ok()) << overlay.error().message;
    return overlay.ok() ? std::move(overlay).value() : nullptr;
  }

  static Frame render(render::FrameLoop& loop) {
    const Status status = loop.render_offscreen();
    EXPECT_TRUE(status.ok()) << status.error().message;
    return {loop.width(), loop.height(), test_support::captured_pixels(loop)};
  }

  static bool executed(render::FrameLoop& loop, const std::string& pass) {
    const std::vector<fg::CompiledPass>& passes = loop.graph().compiled().passes;
    return std::any_of(passes.begin(), passes.end(), [&](const fg::CompiledPass& p) { return p.name == pass; });
  }

  OverlayModel model_of(render::FrameLoop& loop) {
    const double frame_ms[] = {16.0, 17.0, 15.0};
    return make_overlay_model({.timings = loop.graph().last_timings(),
                               .transients = loop.graph().pool(),
                               .frame_ms = frame_ms,
                               .validation_errors = device().validation_error_count()});
  }

  // Frame 0 of the built-in scene without an overlay, then frame 0 again in
  // a second loop that ends with `draw` as its overlay pass.
  struct Pair {
    Frame without, with;
  };
  Pair render_pair(Overlay& overlay, render::OverlayRecorder draw, DemoControls controls = {}) {
    auto plain = make_loop();
    auto drawn = make_loop();
    if (!plain || !drawn) return {};
    Pair pair;
    pair.without = render(*plain);
    EXPECT_FALSE(executed(*plain, "overlay")) << "no overlay callback, no overlay pass";
    overlay.build(model_of(*plain), controls);
    drawn->set_overlay(std::move(draw));
    pair.with = render(*drawn);
    EXPECT_TRUE(executed(*drawn, "overlay"));
    drawn->set_overlay({});  // before the overlay goes
    return pair;
  }
};

TEST_F(OverlayTest, DrawsOverTheFrameInItsWindowsAndNowhereElse) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  const Pair pair = render_pair(*overlay, overlay->recorder());
  ASSERT_EQ(overlay->window_rects().size(), 2u);
  // To look at it: PENUMBRA_OVERLAY_PNG=overlay.png build/bin/game_tests --gtest_filter=OverlayTest.Draws*
  if (const char* path = std::getenv("PENUMBRA_OVERLAY_PNG")) {
    EXPECT_TRUE(write_png(path, pair.with.width, pair.with.height, pair.with.rgba).ok());
  }
  const OverlayCheck check = check_overlay(pair.without, pair.with, overlay->window_rects());
  std::printf("overlay: %s\n", ::testing::PrintToString(check).c_str());
  EXPECT_TRUE(check.passed()) << check;
  EXPECT_GT(check.far_pixels, uint64_t{kWidth} * kHeight / 10) << "the windows leave a region to compare";
}

TEST_F(OverlayTest, AnOverlayThatRecordsNothingFailsTheCheck) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  const Pair pair = render_pair(*overlay, [](VkCommandBuffer, const Image&) {});
  const OverlayCheck check = check_overlay(pair.without, pair.with, overlay->window_rects());
  std::printf("records nothing: %s\n", ::testing::PrintToString(check).c_str());
  EXPECT_FALSE(check.passed()) << "the check must catch an overlay pass that draws nothing";
  EXPECT_LT(check.changed_inside, kMinChangedInside);
}

TEST_F(OverlayTest, AnOverlayThatClearsTheFrameFailsTheCheck) {
  auto overlay = make_overlay(/*clear_target=*/true);
  ASSERT_TRUE(overlay);
  const Pair pair = render_pair(*overlay, overlay->recorder());
  const OverlayCheck check = check_overlay(pair.without, pair.with, overlay->window_rects());
  std::printf("clears: %s\n", ::testing::PrintToString(check).c_str());
  EXPECT_FALSE(check.passed()) << "the check must catch an overlay that does not load the frame";
  EXPECT_GT(check.changed_far, 0u);
}

TEST_F(OverlayTest, AHiddenOverlayDrawsNothing) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  DemoControls hidden;
  hidden.overlay_visible = false;
  const Pair pair = render_pair(*overlay, overlay->recorder(), hidden);
  EXPECT_TRUE(overlay->window_rects().empty());
  EXPECT_TRUE(pair.with.rgba == pair.without.rgba) << "hidden, the overlay pass must leave the frame as it was";
}

// New target sizes and forgotten targets make new framebuffers; the old
// ones go once the GPU is done with them (validation would report a
// framebuffer destroyed in use, or one left at device destruction).
TEST_F(OverlayTest, ResizesAndForgottenTargetsLeaveNoValidationErrors) {
  auto overlay = make_overlay();
  auto loop = make_loop();
  ASSERT_TRUE(overlay && loop);
  loop->set_overlay(overlay->recorder());
  DemoControls controls;
  const VkExtent2D sizes[] = {{kWidth, kHeight}, {640, 360}, {kWidth, kHeight}, {640, 360}};
  for (size_t i = 0; i < std::size(sizes); ++i) {
    loop->set_size(sizes[i].width, sizes[i].height);
    for (int frame = 0; frame < 2; ++frame) {
      overlay->build(model_of(*loop), controls);
      render(*loop);
    }
    if (i == 1) overlay->forget_targets();
  }
  // Headless, the layout follows the target: the second 640x360 frame has
  // the controls window snapped back inside it.
  const OverlayRect controls_window = overlay->window_rects()[1];
  EXPECT_LE(controls_window.x + controls_window.width, 640.0f);
  loop->set_overlay({});
}

// The mouse as GLFW's backend feeds it to ImGui (io.MousePos, io.MouseDown),
// one build per step: the overlay's own ImGui context is the current one.
struct OverlayMouse {
  Overlay& overlay;
  const OverlayModel& model;
  DemoControls& controls;

  void build_at(ImVec2 at, bool down, float wheel = 0.0f) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    io.MouseDown[0] = down;
    io.MouseWheel = wheel;
    overlay.build(model, controls);
  }
  // Moves down the controls window until the item `label` is under the mouse
  // (ImGui's hovered item, by the ID the window gives the label), scrolling
  // the window when it is not in view; nullopt if it never is.
  std::optional<ImVec2> find(const char* label) { return find_in(1, label); }
  // The same in window `index` of window_rects() (0: "frame", 1: "controls").
  std::optional<ImVec2> find_in(size_t index, const char* label) {
    const char* name = index == 0 ? "frame" : "controls";
    const OverlayRect rect = overlay.window_rects()[index];
    for (int scroll = 0; scroll < 20; ++scroll) {
      for (float y = rect.y + 2.0f; y < rect.y + rect.height; y += 3.0f) {
        const ImVec2 at(rect.x + 16.0f, y);  // over a checkbox's box, and any header
        build_at(at, false);
        ImGuiWindow* window = ImGui::FindWindowByName(name);
        if (window && GImGui->HoveredId == window->GetID(label)) return at;
      }
      build_at(ImVec2(rect.x + rect.width / 2, rect.y + rect.height / 2), false, -1.0f);  // a notch down
    }
    return std::nullopt;
  }
  void click(ImVec2 at) {
    build_at(at, true);
    build_at(at, false);
  }
  // Builds `frames` frames with the mouse off every window.
  void away(int frames = 1) {
    for (int frame = 0; frame < frames; ++frame) build_at(ImVec2(-100.0f, -100.0f), false);
  }
};

// What the mouse tests share: controls, a model that shows the settings
// panel, and the mouse over `overlay`.
struct MousedOverlay {
  explicit MousedOverlay(Overlay& overlay) : mouse{overlay, model, controls} {
    model.shadow_settings = render::ShadowSettings{};
  }
  DemoControls controls;
  OverlayModel model;
  OverlayMouse mouse;
};

// At first the overlay is compact: the statistics window's first lines and
// the controls' title bar, under 15 % of a 960x540 display. Opening a section
// grows its window.
TEST_F(OverlayTest, StartsCompactAndASectionOpenedGrowsItsWindow) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  MousedOverlay moused(*overlay);
  OverlayMouse& mouse = moused.mouse;
  mouse.away(2);
  double covered = 0.0;
  for (const OverlayRect& r : overlay->window_rects()) covered += double{r.width} * r.height;
  const double fraction = covered / (double{kWidth} * kHeight);
  std::printf("overlay covers %.1f %% of %ux%u at first\n", 100.0 * fraction, kWidth, kHeight);
  EXPECT_LT(fraction, 0.15);
  const float compact = overlay->window_rects()[0].height;
  const std::optional<ImVec2> passes = mouse.find_in(0, "passes");
  ASSERT_TRUE(passes) << "the statistics window's passes section";
  mouse.click(*passes);
  mouse.away(2);
  EXPECT_GT(overlay->window_rects()[0].height, 2.0f * compact) << "the open section has room";
}

// An error shown in the compact window takes room of its own: the window
// grows and the sections' headers stay in view below it.
TEST_F(OverlayTest, AnErrorGrowsTheCompactWindowAndKeepsTheHeadersInView) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  MousedOverlay moused(*overlay);
  moused.mouse.away(2);
  const float compact = overlay->window_rects()[0].height;
  moused.model.reload_error = "scene.glb: the file is truncated (expected 1,204 bytes of buffer 0, found 12); the "
                              "previous scene stays";
  moused.mouse.away(2);
  EXPECT_GT(overlay->window_rects()[0].height, compact);
  EXPECT_TRUE(moused.mouse.find_in(0, "points and memory")) << "the last header is still in view";
}

TEST_F(OverlayTest, BuildingWithoutInputLeavesTheControlsAlone) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  DemoControls first;
  overlay->build(OverlayModel{}, first);
  ImGui::SetWindowCollapsed("controls", false);  // its widgets are built from now on
  DemoControls controls;
  controls.debug_view = DebugView::ShadowMap;  // shows the layer slider too
  controls.shadow_map_layer = 3;
  const DemoControls before = controls;
  OverlayModel model;
  model.shadow_settings = render::ShadowSettings{};  // the settings panel's widgets too
  for (int frame = 0; frame < 3; ++frame) overlay->build(model, controls);
  ASSERT_GT(overlay->window_rects()[1].height, 100.0f) << "the controls window is open";
  EXPECT_TRUE(controls.shadow_assignments.empty());
  EXPECT_EQ(controls.technique, before.technique);
  EXPECT_EQ(controls.views, before.views);
  EXPECT_EQ(controls.resolution, before.resolution);
  EXPECT_EQ(controls.lod, before.lod);
  EXPECT_EQ(controls.debug_view, before.debug_view);
  EXPECT_EQ(controls.shadow_map_layer, before.shadow_map_layer);
  EXPECT_EQ(controls.light.center, before.light.center);
  EXPECT_EQ(controls.light.yaw_degrees, before.light.yaw_degrees);
  EXPECT_EQ(controls.light.pitch_degrees, before.light.pitch_degrees);
  EXPECT_EQ(controls.light.size, before.light.size);
  EXPECT_EQ(controls.animation_paused, before.animation_paused);
  EXPECT_EQ(controls.animation_speed, before.animation_speed);
  EXPECT_EQ(controls.overlay_visible, before.overlay_visible);
  EXPECT_FALSE(controls.screenshot_requested);
  EXPECT_EQ(controls.trace_frames_requested, 0u);
  EXPECT_FALSE(overlay->wants_mouse());
  EXPECT_FALSE(overlay->wants_keyboard());
}

// The settings panel through the mouse: its header opened, a setting's box
// ticked, and the edit goes out as the table's "name=value" assignment.
TEST_F(OverlayTest, ClickingASettingsBoxRequestsItsAssignment) {
  auto overlay = make_overlay();
  ASSERT_TRUE(overlay);
  MousedOverlay moused(*overlay);
  OverlayMouse& mouse = moused.mouse;
  DemoControls& controls = moused.controls;
  const OverlayModel& model = moused.model;
  mouse.away();  // lays the windows out
  // The controls start collapsed to their title bar: its arrow opens them.
  const std::optional<ImVec2> arrow = mouse.find("#COLLAPSE");
  ASSERT_TRUE(arrow) << "the controls window's collapse arrow";
  mouse.click(*arrow);
  mouse.away();
  EXPECT_GT(overlay->window_rects()[1].height, 100.0f) << "the controls opened";
  const auto fields = render::shadow_setting_fields();
  const auto box = std::find_if(fields.begin(), fields.end(),
                                [](const auto& f) { return f.kind == render::SettingKind::Bool; });
  ASSERT_NE(box, fields.end());
  const std::string name(box->name);
  EXPECT_FALSE(mouse.find(name.c_str())) << "the panel starts closed: no " << name << " box to hover";

  const std::optional<ImVec2> header = mouse.find("all shadow settings");
  ASSERT_TRUE(header) << "the panel's header is in the controls window";
  mouse.click(*header);
  const std::optional<ImVec2> at = mouse.find(name.c_str());
  ASSERT_TRUE(at) << "the open panel shows the " << name << " box";
  EXPECT_TRUE(controls.shadow_assignments.empty()) << "hovering edits nothing";
  mouse.click(*at);
  const bool was_on = box->get(*model.shadow_settings) != 0.0;
  ASSERT_EQ(controls.shadow_assignments.size(), 1u);
  EXPECT_EQ(controls.shadow_assignments[0], name + (was_on ? "=false" : "=true"));
  // What the demo does with it: the table takes it back (render/shadow_settings_schema.h).
  render::ShadowSettings applied = *model.shadow_settings;
  ASSERT_TRUE(render::apply_shadow_assignment(applied, controls.shadow_assignments[0]).ok());
  EXPECT_EQ(box->get(applied) != 0.0, !was_on);
}

TEST(OverlayModel, ComesFromTheTimingsThePoolAndVirsCounts) {
  fg::FrameTimings timings;
  timings.passes = {{"depth_prepass", 0.1, 2.0, fg::GpuClock::GpuTimestamp, 0.0},
                    {"vir_splat", 0.2, 5.0, fg::GpuClock::CpuFallback, 0.1}};
  timings.culled = {{3, "shadow_resolve", "nothing reads 'visibility' v1"}};
  timings.skipped = {{1, "vir_points_static", "points cached"}};
  points::PointStats stats;
  stats.lod = 1;
  stats.static_set.exists = true;
  stats.static_set.capacity = 1000;
  // Slot 0 holds the splatted level (1 here); slot 1 level 2, which the overlay does not show.
  stats.static_set.appended = {1200, 5000, 0, 0};  // the splatted level overflowed: 1000 fit
  stats.static_set.culled = {40, 9, 0, 0};
  for (const auto& [name, appended, culled] :
       {std::tuple{"dynamic_Fox", 200u, 2u}, std::tuple{"dynamic_Bird", 100u, 0u}}) {
    points::NamedPointSetStats set{name, {}};
    set.stats.exists = true;
    set.stats.capacity = 1000;
    set.stats.appended = {appended, 900, 0, 0};
    set.stats.culled = {culled, 7, 0, 0};
    stats.dynamic_sets.push_back(set);
  }
  const fg::TransientPool empty_pool;
  const double frame_ms[] = {10.0, 20.0};
  const OverlayModel model = make_overlay_model({.timings = timings,
                                                 .transients = empty_pool,
                                                 .frame_ms = frame_ms,
                                                 .points = &stats,
                                                 .validation_errors = 2,
                                                 .reload_error = "scene.gltf: nodes[3]: bad"});
  EXPECT_NEAR(model.fps, 1000.0 * 2 / 30.0, 1e-9);
  EXPECT_EQ(model.frame_ms, (std::vector<float>{10.0f, 20.0f}));
  ASSERT_EQ(model.passes.size(), 2u);
  EXPECT_EQ(model.passes[1].name, "vir_splat");
  EXPECT_EQ(model.passes[1].gpu_ms, 5.0);
  EXPECT_EQ(model.passes[1].gpu_clock, fg::GpuClock::CpuFallback);
  ASSERT_EQ(model.culled.size(), 1u);
  EXPECT_EQ(model.culled[0].name, "shadow_resolve");
  EXPECT_EQ(model.culled[0].reason, "nothing reads 'visibility' v1");
  ASSERT_EQ(model.skipped.size(), 1u);
  EXPECT_EQ(model.skipped[0].name, "vir_points_static");
  EXPECT_TRUE(model.vir);
  EXPECT_EQ(model.point_lod, 1u);
  EXPECT_EQ(model.static_points, 1000u);
  EXPECT_EQ(model.dynamic_points, 300u);
  EXPECT_EQ(model.culled_points, 42u);
  EXPECT_EQ(model.transient_mb, 0.0);
  EXPECT_EQ(model.validation_errors, 2u);
  EXPECT_EQ(model.reload_error, "scene.gltf: nodes[3]: bad");

  const OverlayModel without_vir = make_overlay_model({.timings = timings, .transients = empty_pool});
  EXPECT_FALSE(without_vir.vir);
  EXPECT_EQ(without_vir.fps, 0.0);
}

TEST_F(OverlayTest, TransientMemoryIsWhatThePoolHoldsAfterAFrame) {
  auto loop = make_loop();
  ASSERT_TRUE(loop);
  render(*loop);
  // The built-in frame's transients include the colour (RGBA8) and depth
  // (D32F) images at the frame's size, so at least those two.
  const uint64_t bytes = transient_bytes(loop->graph().pool());
  EXPECT_GE(bytes, uint64_t{kWidth} * kHeight * 8);
  EXPECT_DOUBLE_EQ(model_of(*loop).transient_mb, static_cast<double>(bytes) / 1e6);
}

TEST(OverlayModel, FrameTimeHistoryKeepsTheLastFramesOldestFirst) {
  FrameTimeHistory history(3);
  for (double ms : {1.0, 2.0, 3.0, 4.0, 5.0}) history.add(ms);
  EXPECT_EQ(std::vector<double>(history.ms().begin(), history.ms().end()), (std::vector<double>{3.0, 4.0, 5.0}));
}

}  // namespace
}  // namespace penumbra::game
