// Imported glTF drawn through the frame graph, under validation: the demo
// scene's skinned characters are skinned on the GPU, every drawing pass reads
// the skinned vertices, a character's shadow is where its animated pose puts
// it (and a variant that does not draw skinned meshes fails that check),
// pausing removes the skin pass, every shared sample model renders, and a bad
// file is refused with the loader's message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "anim/animation_systems.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "frame/frame_loop.h"
#include "support/shadow_probe.h"
#include "render/sky.h"
#include "support/broken_variants.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 180;
// A character's shadow is a few pixels wide at 320x180; the shadow checks
// render at twice that and average a 3x3 window inside it.
constexpr uint32_t kShadowWidth = 640, kShadowHeight = 360;
// As in first_frame_test: shadowed ground gets ambient only (ratio about
// 0.2); a missing shadow gives about 1.
constexpr float kMaxShadowedToLitRatio = 0.6f;

const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

class AssetSceneTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(const std::string& path, uint32_t width = kWidth, uint32_t height = kHeight) {
    FrameLoopOptions options;
    options.width = width;
    options.height = height;
    options.scene_path = path;
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }

  static void render(FrameLoop& loop, int frames) {
    for (int i = 0; i < frames; ++i) {
      Status status = loop.render_offscreen();
      ASSERT_TRUE(status.ok()) << status.error().message;
    }
  }

  static bool plan_has_skin_pass(const FrameLoop& loop) {
    return loop.plan_text().find("] skin_") != std::string::npos;
  }

  // The first skinned draw in the frame packet (the walker comes first in the file).
  static std::optional<size_t> first_skinned_draw(const FrameLoop& loop) {
    const std::vector<DrawItem>& draws = loop.packet().draws;
    for (size_t i = 0; i < draws.size(); ++i)
      if (draws[i].skinned_vertices >= 0) return i;
    return std::nullopt;
  }

  // A small light off to the side, so that the character's hard shadow falls
  // where the camera sees it rather than under its own feet.
  static void light_from_the_side(FrameLoop& loop) {
    AreaLight& light = loop.registry().get<AreaLight>(loop.scene().light);
    light.shape.center = {-6.0f, 10.0f, -3.0f};
    light.shape.width = light.shape.height = 0.0f;
    ShadowSettings settings = loop.registry().get<ShadowSettings>(loop.scene().light);
    settings.technique = ShadowTechnique::Mvr;
    settings.views = 1;
    ASSERT_TRUE(loop.set_shadow_settings(settings).ok());
  }

  // Where the first character's shadow falls in this frame.
  static std::optional<ShadowProbe> character_probe(const FrameLoop& loop) {
    const std::optional<size_t> character = first_skinned_draw(loop);
    EXPECT_TRUE(character.has_value());
    if (!character) return std::nullopt;
    auto probe = find_shadow_probe(loop.packet(), loop.width(), loop.height(), character);
    EXPECT_TRUE(probe.has_value()) << "the character's shadow must be in view";
    return probe;
  }
  static ShadowContrast shadow_at(FrameLoop& loop, const std::optional<ShadowProbe>& probe) {
    const std::vector<uint8_t> pixels = test_support::captured_pixels(loop);
    return probe ? measure_shadow_contrast(pixels, loop.width(), loop.height(), *probe, 1) : ShadowContrast{};
  }
  static ShadowContrast character_shadow(FrameLoop& loop) { return shadow_at(loop, character_probe(loop)); }
};

TEST_F(AssetSceneTest, SkinnedCharactersAreSkinnedOnTheGpuAndDrawnByEveryPass) {
  auto loop = make_loop(kScene);
  ASSERT_TRUE(loop);
  render(*loop, 1);
  ASSERT_TRUE(plan_has_skin_pass(*loop)) << loop->plan_text();
  const std::string plan = loop->plan_text();
  for (const char* pass : {"depth_prepass", "vir_points_dynamic", "shade"}) {
    const size_t at = plan.find(std::string("] ") + pass + " (declared");
    ASSERT_NE(at, std::string::npos) << pass;
    const size_t end = plan.find("\n  [", at + 1);
    EXPECT_NE(plan.substr(at, end - at).find("read  'skinned_vertices[0]' v1"), std::string::npos)
        << pass << " must read the skinned vertices the skin pass wrote:\n"
        << plan;
  }
  size_t skinned = 0;
  for (const DrawItem& draw : loop->packet().draws) skinned += draw.skinned_vertices >= 0;
  EXPECT_EQ(skinned, 2u) << "walker and bystander";
  EXPECT_GE(loop->packet().draws.size(), 9u) << "ground, fence, blade, two boxes, two pillars, two characters";
}

TEST_F(AssetSceneTest, TheCharactersShadowIsWhereItsCurrentPosePutsIt) {
  auto loop = make_loop(kScene, kShadowWidth, kShadowHeight);
  ASSERT_TRUE(loop);
  light_from_the_side(*loop);
  for (int step = 0; step < 3; ++step) {
    render(*loop, step == 0 ? 1 : 40);
    const Bounds b = loop->packet().draws[*first_skinned_draw(*loop)].world_bounds;
    const ShadowContrast c = character_shadow(*loop);
    std::printf("frame %llu: walker at x %.2f z %.2f, shadow %.3f lit %.3f ratio %.3f\n",
                static_cast<unsigned long long>(loop->frames_rendered()), 0.5 * (b.min.x + b.max.x),
                0.5 * (b.min.z + b.max.z), c.shadowed_luminance, c.lit_luminance, c.ratio());
    EXPECT_LT(c.ratio(), kMaxShadowedToLitRatio);
  }
}

TEST_F(AssetSceneTest, NotDrawingSkinnedMeshesFailsTheShadowCheck) {
  auto loop = make_loop(kScene, kShadowWidth, kShadowHeight);
  ASSERT_TRUE(loop);
  light_from_the_side(*loop);
  // The probe from an intact frame: the broken one has no character to find it by.
  loop->registry().get<anim::AnimationPlayback>(loop->scene().asset).playing = false;  // the same pose twice
  render(*loop, 1);
  const std::optional<ShadowProbe> probe = character_probe(*loop);
  EXPECT_LT(shadow_at(*loop, probe).ratio(), kMaxShadowedToLitRatio) << "intact, the character casts its shadow";
  test_support::drop_skinned_draws(*loop);
  render(*loop, 1);
  const ShadowContrast c = shadow_at(*loop, probe);
  std::printf("broken: shadow %.3f lit %.3f ratio %.3f\n", c.shadowed_luminance, c.lit_luminance, c.ratio());
  EXPECT_GE(c.ratio(), kMaxShadowedToLitRatio) << "the check must notice a character that casts no shadow";
}

TEST_F(AssetSceneTest, PausedCharactersNeedNoSkinPass) {
  auto loop = make_loop(kScene);
  ASSERT_TRUE(loop);
  render(*loop, 2);
  EXPECT_TRUE(plan_has_skin_pass(*loop)) << "the clips are playing";
  loop->registry().get<anim::AnimationPlayback>(loop->scene().asset).playing = false;
  render(*loop, 1);  // the pose of the last playing frame reaches the GPU
  render(*loop, 1);
  EXPECT_FALSE(plan_has_skin_pass(*loop)) << loop->plan_text();
  EXPECT_NE(loop->plan_text().find("read  'skinned_vertices[0]' v0"), std::string::npos)
      << "the drawing passes still read last frame's skinned vertices";
}

// Every model under ../shared/gltf-samples renders (two frames) with no
// validation error, and the camera chosen for it sees something other than sky.
TEST_F(AssetSceneTest, EverySharedSampleRenders) {
  const std::filesystem::path root = std::filesystem::path(PENUMBRA_SHARED_DIR) / "gltf-samples";
  int rendered = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    SCOPED_TRACE(entry.path().string());
    auto loop = make_loop(entry.path().string());
    ASSERT_TRUE(loop);
    render(*loop, 2);
    const std::vector<uint8_t> pixels = test_support::captured_pixels(*loop);
    size_t covered = 0;
    for (size_t i = 0; i < pixels.size(); i += 4) {
      covered += !is_sky_rgba8(&pixels[i], 1);  // anything but the clear colour is geometry
    }
    const double fraction = static_cast<double>(covered) / static_cast<double>(kWidth * kHeight);
    std::printf("%s: %zu draws, %.1f%% of the image covered\n", entry.path().filename().c_str(),
                loop->packet().draws.size(), 100.0 * fraction);
    EXPECT_GT(fraction, 0.005) << "the framing camera must see the model";
    ++rendered;
  }
  EXPECT_GE(rendered, 10);
}

TEST_F(AssetSceneTest, ABadFileIsRefusedWithTheLoadersMessage) {
  const std::filesystem::path dir = std::filesystem::path(PENUMBRA_SHARED_DIR) / "gltf-conformance" / "must-reject";
  std::filesystem::path bad;
  std::vector<std::filesystem::path> candidates;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb") candidates.push_back(entry.path());
  std::sort(candidates.begin(), candidates.end());  // the same file on every machine
  if (!candidates.empty()) bad = candidates.front();
  ASSERT_FALSE(bad.empty());
  FrameLoopOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.scene_path = bad.string();
  auto loop = FrameLoop::create(device(), options);
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error().message.find(bad.filename().string()), std::string::npos) << loop.error().message;
}

}  // namespace
}  // namespace penumbra::render
