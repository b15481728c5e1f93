// What makes a VIR frame cheap, on lavapipe under validation: the static
// points' splatted maps are kept while nothing they depend on moves (the maps
// are the bits a fresh splat writes, the pass is listed as skipped, and they
// are splatted again when the light or a static draw moves), and the resolve
// traces a grid of pixels and fills in the rest (the traced ones are exact,
// the rest close to tracing every pixel, and a fill that never traces is
// measurably worse at edges).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "gpu/testing/gpu_test_fixture.h"
#include "render/asset_scene.h"
#include "frame/frame_loop.h"
#include "support/broken_variants.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 180;
const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

ShadowSettings vir_settings(bool keep_static_maps) {
  ShadowSettings s;
  s.technique = ShadowTechnique::Vir;
  s.views = 8;
  s.resolution = 256;
  s.vir.cache_static_maps = keep_static_maps;
  return s;
}

class VirFrameCostTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(const ShadowSettings& settings, bool read_maps = true) {
    FrameLoopOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.scene_path = kScene;
    options.shadow_settings = settings;
    options.captures.push_back("visibility");
    if (read_maps) options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }
  static void render(FrameLoop& loop) {
    const Status status = loop.render_offscreen();
    ASSERT_TRUE(status.ok()) << status.error().message;
  }
};

size_t texels_differing(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  size_t differ = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) differ += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
  return differ;
}

bool splatted_static(const FrameLoop& loop) {
  return loop.plan_text().find("] vir_splat_static (declared") != std::string::npos;
}

// A static primitive of the scene: its node is moved to move a static draw.
int static_node(FrameLoop& loop) {
  int node = -1;
  loop.registry().view<const AssetDraws>().each([&](ecs::Entity, const AssetDraws& draws) {
    for (const AssetPrimitiveDraw& p : draws.primitives)
      if (node < 0 && p.skinned_mesh < 0 && p.skin == scene::kNone) node = p.node;
  });
  return node;
}

// Pauses the animation first: playing, it starts every frame from the rest pose.
void move_node(FrameLoop& loop, int node, glm::vec3 by) {
  loop.registry().view<anim::AnimationPlayback>().each(
      [](ecs::Entity, anim::AnimationPlayback& playback) { playback.playing = false; });
  loop.registry().view<anim::AssetInstance>().each([&](ecs::Entity, anim::AssetInstance& instance) {
    instance.poses.at(static_cast<size_t>(node)).translation += by;
    ++instance.pose_version;
  });
}

// Kept maps against maps splatted whole every frame, frame by frame, while
// the characters walk, then after the light moves and after a static draw
// moves (each loop gets the same change).
TEST_F(VirFrameCostTest, KeptStaticMapsAreAFreshSplatsBitsAndFollowTheLightAndStaticDraws) {
  auto kept = make_loop(vir_settings(true));
  auto fresh = make_loop(vir_settings(false));
  ASSERT_TRUE(kept && fresh);
  const int node = static_node(*kept);
  ASSERT_GE(node, 0) << "the scene has static draws";
  for (int frame = 0; frame < 6; ++frame) {
    if (frame == 3)
      for (FrameLoop* loop : {kept.get(), fresh.get()})
        loop->registry().get<AreaLight>(loop->scene().light).shape.center.x += 0.5f;
    if (frame == 5)
      for (FrameLoop* loop : {kept.get(), fresh.get()}) move_node(*loop, node, glm::vec3(0.4f, 0.0f, 0.0f));
    render(*kept);
    render(*fresh);
    const size_t differ = texels_differing(test_support::captured_floats(*kept, "shadow_maps"), test_support::captured_floats(*fresh, "shadow_maps"));
    std::printf("frame %d: %zu texels differ; static maps %s\n", frame, differ,
                splatted_static(*kept) ? "splatted" : "kept");
    EXPECT_EQ(differ, 0u) << "frame " << frame;
    EXPECT_EQ(texels_differing(test_support::captured_floats(*kept, "visibility"), test_support::captured_floats(*fresh, "visibility")), 0u) << "frame " << frame;
    const bool moved = frame == 0 || frame == 3 || frame == 5;
    EXPECT_EQ(splatted_static(*kept), moved) << "frame " << frame << ":\n" << kept->plan_text();
    if (!moved) {
      EXPECT_NE(kept->plan_text().find("vir_splat_static (system shadow_maps): static points and views unchanged"), std::string::npos)
          << "listed as skipped, frame " << frame;
      EXPECT_NE(kept->plan_text().find("] vir_splat (declared"), std::string::npos) << "the characters are splatted";
      EXPECT_NE(kept->plan_text().find("] vir_copy_static_maps (declared"), std::string::npos);
    }
    EXPECT_EQ(fresh->plan_text().find("vir_splat_static"), std::string::npos) << "the fresh loop splats all at once";
  }
  EXPECT_EQ(kept->point_stats().static_map_splats, 3u);
}

// The hybrid's raster meshes drawn by atomic min (VirSettings::raster_depth_maps
// off) over kept static maps: the characters walk, so each frame must draw
// them into a copy of the kept maps. The reference draws them into depth maps
// of their own (which never touch the kept maps), read back merged: the two
// forms give the same bits (VirHybridTest.DepthMapsAndAtomicMinGiveTheSameShadows).
// Drawn into the kept maps themselves (test_support::raster_meshes_into_kept_maps,
// broken on purpose) the characters leave trails.
TEST_F(VirFrameCostTest, RasterMeshesOverKeptStaticMapsLeaveNoTrails) {
  auto raster_characters = [](bool atomic) {
    ShadowSettings s = vir_settings(true);
    s.vir.hybrid = true;
    s.vir.raster_depth_maps = !atomic;
    s.vir.raster_depth_coverage = 0.0f;  // the depth maps wherever they are on
    s.vir.costs.raster_triangle_view = s.vir.costs.raster_texel = 0.0;  // the characters rasterized
    return s;
  };
  for (bool broken : {false, true}) {
    auto kept = make_loop(raster_characters(true));
    auto fresh = make_loop(raster_characters(false));  // the reference: depth maps of their own
    ASSERT_TRUE(kept && fresh);
    if (broken) test_support::raster_meshes_into_kept_maps(*kept);
    size_t differ = 0;
    for (int frame = 0; frame < 4; ++frame) {
      render(*kept);
      render(*fresh);
      differ += texels_differing(test_support::captured_floats(*kept, "shadow_maps"), test_support::captured_floats(*fresh, "shadow_maps"));
    }
    std::printf("%s: %zu texels differ over 4 frames\n", broken ? "drawn into the kept maps" : "drawn into a copy",
                differ);
    EXPECT_GT(kept->area_shadows().hybrid_plan().raster_meshes, 0u) << "the characters are rasterized";
    EXPECT_NE(kept->plan_text().find("] vir_raster_meshes (declared"), std::string::npos) << kept->plan_text();
    if (broken) {
      EXPECT_GT(differ, 0u) << "the trails of the broken variant are caught";
    } else {
      EXPECT_EQ(differ, 0u);
      EXPECT_NE(kept->plan_text().find("] vir_copy_static_maps (declared"), std::string::npos) << kept->plan_text();
    }
  }
}

struct FillError {
  size_t traced_differ = 0;  // grid pixels whose value is not the traced one, bit for bit
  size_t off = 0;            // other pixels more than 0.2 from the traced value
  double mean = 0.0;         // mean |difference| over all pixels
};

FillError compare_fill(const std::vector<float>& filled, const std::vector<float>& traced, uint32_t stride) {
  FillError e;
  double sum = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      const size_t i = size_t{y} * kWidth + x;
      const double d = std::abs(double{filled[i]} - traced[i]);
      sum += d;
      if (x % stride == 0 && y % stride == 0)
        e.traced_differ += std::memcmp(&filled[i], &traced[i], sizeof(float)) != 0;
      else
        e.off += d > 0.2;
    }
  e.mean = sum / (double{kWidth} * kHeight);
  return e;
}

// The fill-in resolve against tracing every pixel of the same frame: grid
// pixels exact, the rest close; the broken variant (blend everywhere, trace
// nothing) is off at silhouettes and contact shadows, which the one-plane and
// spread tests send to the tracer.
TEST_F(VirFrameCostTest, FillInResolveIsCloseToTracingEveryPixel) {
  ShadowSettings every = vir_settings(true);
  every.views = 16;
  every.resolution = 512;
  every.vir.resolve_stride = 1;
  auto reference_loop = make_loop(every, false);
  ASSERT_TRUE(reference_loop);
  render(*reference_loop);
  const std::vector<float> reference = test_support::captured_floats(*reference_loop, "visibility");
  ASSERT_EQ(reference.size(), size_t{kWidth} * kHeight);
  EXPECT_NE(reference_loop->plan_text().find("] shadow_resolve (declared"), std::string::npos);
  EXPECT_EQ(reference_loop->plan_text().find("shadow_resolve_trace"), std::string::npos) << "stride 1: one pass";

  ShadowSettings filled = every;
  filled.vir.resolve_stride = 2;
  auto filled_loop = make_loop(filled, false);
  ASSERT_TRUE(filled_loop);
  render(*filled_loop);
  EXPECT_NE(filled_loop->plan_text().find("] shadow_resolve_trace (declared"), std::string::npos);
  const FillError e = compare_fill(test_support::captured_floats(*filled_loop, "visibility"), reference, 2);

  ShadowSettings blind = filled;  // the broken variant: blends across every edge
  blind.vir.resolve_blend_spread = 1.0f;
  blind.vir.resolve_same_surface = 1e9f;
  auto blind_loop = make_loop(blind, false);
  ASSERT_TRUE(blind_loop);
  render(*blind_loop);
  const FillError b = compare_fill(test_support::captured_floats(*blind_loop, "visibility"), reference, 2);
  std::printf("fill-in, stride 2: %zu grid pixels differ, %zu pixels off by > 0.2, mean |e| %.5f; blending everywhere: "
              "%zu off, mean %.5f\n",
              e.traced_differ, e.off, e.mean, b.off, b.mean);
  EXPECT_EQ(e.traced_differ, 0u);
  EXPECT_EQ(b.traced_differ, 0u);
  EXPECT_LE(e.off, size_t{kWidth} * kHeight / 1000) << "at most 0.1 % of the pixels";
  EXPECT_LT(e.mean, 0.004);
  EXPECT_GT(b.off, 4 * std::max<size_t>(e.off, 10)) << "the edge tests must matter";
}

// The automatic stride: every pixel at the tests' 320 x 180, every third at the
// bench's 480 x 270 and the demo's 960 x 540 (where the fill is compared with
// tracing every pixel the same way), one per 1/180 of the height beyond.
TEST_F(VirFrameCostTest, AutomaticStrideTracesEveryThirdPixelAt540Lines) {
  VirSettings automatic;
  EXPECT_EQ(points::resolve_stride(automatic, 180), 1u);
  EXPECT_EQ(points::resolve_stride(automatic, 269), 1u);
  EXPECT_EQ(points::resolve_stride(automatic, 270), 3u);
  EXPECT_EQ(points::resolve_stride(automatic, 540), 3u);
  EXPECT_EQ(points::resolve_stride(automatic, 1080), 6u);
  EXPECT_EQ(points::resolve_stride(automatic, 4320), 8u);
  constexpr uint32_t kDemoWidth = 960, kDemoHeight = 540;
  auto visibility = [&](uint32_t stride) {
    ShadowSettings s = vir_settings(true);
    s.views = 16;
    s.resolution = 512;
    s.vir.resolve_stride = stride;
    FrameLoopOptions options;
    options.width = kDemoWidth;
    options.height = kDemoHeight;
    options.scene_path = kScene;
    options.shadow_settings = s;
    options.captures.push_back("visibility");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return std::vector<float>{};
    EXPECT_TRUE(loop.value()->render_offscreen().ok());
    return test_support::captured_floats(*loop.value(), "visibility");
  };
  const std::vector<float> every = visibility(1), automatic_fill = visibility(0);
  ASSERT_EQ(every.size(), size_t{kDemoWidth} * kDemoHeight);
  ASSERT_EQ(automatic_fill.size(), every.size());
  size_t off = 0;
  double sum = 0.0;
  for (size_t i = 0; i < every.size(); ++i) {
    const double d = std::abs(double{automatic_fill[i]} - every[i]);
    sum += d;
    off += d > 0.2;
  }
  const double mean = sum / static_cast<double>(every.size());
  std::printf("960 x 540, stride 3 against every pixel: %zu pixels off by > 0.2, mean |e| %.5f\n", off, mean);
  EXPECT_LE(off, every.size() / 1000) << "at most 0.1 % of the pixels";
  EXPECT_LT(mean, 0.004);
}

TEST_F(VirFrameCostTest, BadResolveSettingsAreRefused) {
  auto loop = make_loop(vir_settings(true), false);
  ASSERT_TRUE(loop);
  ShadowSettings s = vir_settings(true);
  s.vir.resolve_stride = 9;
  const Status refused = loop->set_shadow_settings(s);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "vir.resolve_stride: 9 is outside 0..8");
  s.vir.resolve_stride = 2;
  s.vir.resolve_blend_spread = -1.0f;
  EXPECT_FALSE(loop->set_shadow_settings(s).ok());
}

}  // namespace
}  // namespace penumbra::render
