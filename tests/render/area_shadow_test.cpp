// Area-light shadows of the demo scene on lavapipe, under validation, measured
// against the independent ground truth (Embree, engine/groundtruth) on the
// same frame: MVR is close to the converged reference and to the reference
// traced with its own light samples; a hard shadow (the broken
// variant: a zero-size light where the scene has an area light) is not; PCSS
// lands in between; the layered form of MVR gives exactly the serial form's
// image; turning the shadow off culls the shadow passes; settings the device
// cannot hold are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gpu/testing/gpu_test_fixture.h"
#include "groundtruth/visibility.h"
#include "metrics/error_stats.h"
#include "metrics/png.h"
#include "render/asset_scene.h"
#include "frame/frame_loop.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 180;
const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

// Tolerances, RMSE of visibility over receiver pixels away from silhouettes
// (measured on lavapipe in the comments; the reference's own noise floor at
// 16 x 16 strata is 0.002).
// MVR, 32 views at 512^2: measured 0.061 against the converged reference and
// 0.062 against the one traced from MVR's own 32 samples. Light sampling is
// not what limits it here: the error sits in 1.9% of the pixels (|e| > 0.1,
// half leaks, half over-shadowing) on thin and curved occluders where a 512^2
// map over a 40 m ground has 8 cm texels; at 2048^2 it is 0.049.
constexpr double kMvrRmse = 0.075;
// The others as ratios of MVR's RMSE in the same run, against the same reference:
// A hard shadow from one sample misses every penumbra (measured 1.80x): the
// check must catch it.
constexpr double kHardShadowRatio = 1.5;
// PCSS (16 + 16 samples): measured 1.23x.
constexpr double kPcssRatio = 1.35;
// VIR, every mesh as points (density 1.5, slope bias 0.5): measured 1.15x;
// splatted maps cover a little more than rasterized ones at silhouettes
// (over-shadowing). docs/BENCHMARKS.md, "Soft shadows (issue #4)".
constexpr double kVirPointsRatio = 1.20;
// The VIR hybrid as the bench runs it: measured 0.98x. The docs claim at most
// 1.05x MVR's on both ladders (docs/BENCHMARKS.md, "Raster or points"); the
// bench's ratio check asserts it on the quick scene, this on the demo's.
constexpr double kVirHybridRatio = 1.05;

ShadowSettings settings_for(ShadowTechnique technique, uint32_t views = 32, uint32_t resolution = 512) {
  ShadowSettings s;
  s.technique = technique;
  s.views = views;
  s.resolution = resolution;
  return s;
}

class AreaShadowTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(const ShadowSettings& settings) {
    FrameLoopOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.scene_path = kScene;
    options.shadow_settings = settings;
    options.captures.push_back("visibility");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }

  // Renders one frame and pauses the animation, so the ground truth sees the
  // pose the GPU drew.
  static metrics::VisibilityImage render_visibility(FrameLoop& loop) {
    Status status = loop.render_offscreen();
    EXPECT_TRUE(status.ok()) << status.error().message;
    metrics::VisibilityImage image;
    image.width = kWidth;
    image.height = kHeight;
    image.visibility = test_support::captured_floats(loop, "visibility");
    image.receiver_mask.assign(image.visibility.size(), 1);
    EXPECT_EQ(image.visibility.size(), size_t{kWidth} * kHeight);
    return image;
  }

  struct Reference {
    groundtruth::EmbreeScene scene;
    groundtruth::Camera camera;
    groundtruth::RectLight light;
    std::vector<glm::vec3> samples;  // the frame's light samples, camera-relative
  };

  static void make_reference(FrameLoop& loop, Reference& ref) {
    const RayTracingFrame frame = ray_tracing_frame(loop.registry(), loop.scene().asset, loop.packet());
    ref.scene.add_mesh(frame.positions, frame.indices);
    ref.scene.commit();
    ref.camera = {frame.view_proj, glm::vec3(0.0f), kWidth, kHeight};
    ref.light = {frame.light_center, frame.light_axis_u, frame.light_axis_v, frame.light_half_width,
                 frame.light_half_height};
    ref.samples = frame.light_samples;
  }

  static double rmse_against(const metrics::VisibilityImage& test, const metrics::VisibilityImage& reference) {
    return metrics::compare_visibility(kWidth, kHeight, test.visibility, reference.visibility,
                                       reference.receiver_mask)
        .receivers.rmse;
  }
};

TEST_F(AreaShadowTest, MvrMatchesTheRayTracedReferenceAndAHardShadowDoesNot) {
  auto mvr = make_loop(settings_for(ShadowTechnique::Mvr));
  ASSERT_TRUE(mvr);
  const metrics::VisibilityImage mvr_image = render_visibility(*mvr);
  Reference ref;
  make_reference(*mvr, ref);
  groundtruth::Receivers receivers = groundtruth::trace_receivers(ref.scene, ref.camera);
  const size_t edges = groundtruth::exclude_silhouettes(receivers, ref.camera.position);
  std::printf("%zu silhouette pixels left out of the comparison\n", edges);
  const groundtruth::GroundTruth converged =
      groundtruth::render_converged(ref.scene, receivers, ref.light, {.strata_per_axis = 16});
  const groundtruth::GroundTruth matched = groundtruth::render_matched(ref.scene, receivers, ref.samples);
  ASSERT_EQ(mvr->packet().area.samples.size(), 32u);

  const double converged_rmse = rmse_against(mvr_image, converged.image);
  const double matched_rmse = rmse_against(mvr_image, matched.image);
  std::printf("MVR 32 x 512^2: rmse %.4f against converged (noise floor %.4f), %.4f against matched\n",
              converged_rmse, converged.noise.full_estimate_error, matched_rmse);
  const metrics::ErrorStats stats = metrics::compare_visibility(kWidth, kHeight, mvr_image.visibility,
                                                                matched.image.visibility, matched.image.receiver_mask);
  std::printf("  against matched: mae %.4f p99 %.3f max %.3f bad %.4f (leak %.4f, over %.4f) of %zu px; penumbra rmse "
              "%.4f of %zu px\n",
              stats.receivers.mae, stats.receivers.p99_abs, stats.receivers.max_abs, stats.receivers.bad_rate,
              stats.receivers.light_leak_rate, stats.receivers.over_shadow_rate, stats.receivers.pixel_count,
              stats.penumbra.rmse, stats.penumbra.pixel_count);
  if (const char* dir = std::getenv("PENUMBRA_TEST_DUMP_DIR")) {  // for a look at a failure
    const std::string d = dir;
    (void)metrics::write_visibility_png(d + "/mvr.png", mvr_image);
    (void)metrics::write_visibility_png(d + "/converged.png", converged.image);
    (void)metrics::write_visibility_png(d + "/matched.png", matched.image);
    (void)metrics::write_error_map_png(d + "/mvr_error.png", mvr_image, matched.image, 0.5f);
  }
  EXPECT_LT(converged_rmse, kMvrRmse);
  EXPECT_LT(matched_rmse, kMvrRmse);

  // The broken variant: a hard shadow where the scene has an area light.
  ShadowSettings hard = settings_for(ShadowTechnique::Mvr, 1);
  auto point = make_loop(hard);
  ASSERT_TRUE(point);
  // One view, from a light sample of the same rectangle: a hard shadow.
  const metrics::VisibilityImage hard_image = render_visibility(*point);
  const double hard_rmse = rmse_against(hard_image, converged.image);
  std::printf("hard shadow: rmse %.4f against converged\n", hard_rmse);
  EXPECT_GT(hard_rmse, kHardShadowRatio * converged_rmse) << "the accuracy check must catch a hard shadow";

  auto pcss = make_loop(settings_for(ShadowTechnique::Pcss));
  ASSERT_TRUE(pcss);
  const double pcss_rmse = rmse_against(render_visibility(*pcss), converged.image);
  std::printf("PCSS 16+16: rmse %.4f against converged (%.3fx MVR's)\n", pcss_rmse, pcss_rmse / converged_rmse);
  EXPECT_LT(pcss_rmse, kPcssRatio * converged_rmse);

  // VIR from the same 32 samples, every mesh as points (the static ones kept
  // between frames, as the demo plays), and the hybrid as the bench runs it
  // (points made every frame: the cost model then rasterizes the static meshes).
  auto vir = make_loop(settings_for(ShadowTechnique::Vir));
  ASSERT_TRUE(vir);
  const double vir_rmse = rmse_against(render_visibility(*vir), converged.image);
  std::printf("VIR 32 x 512^2, all points: rmse %.4f against converged (%.3fx MVR's)\n", vir_rmse,
              vir_rmse / converged_rmse);
  EXPECT_LT(vir_rmse, kVirPointsRatio * converged_rmse);
  ShadowSettings hybrid_settings = settings_for(ShadowTechnique::Vir);
  hybrid_settings.vir.hybrid = true;
  hybrid_settings.vir.cache_points = false;
  auto hybrid = make_loop(hybrid_settings);
  ASSERT_TRUE(hybrid);
  const double hybrid_rmse = rmse_against(render_visibility(*hybrid), converged.image);
  std::printf("VIR hybrid 32 x 512^2: rmse %.4f against converged (%.3fx MVR's)\n", hybrid_rmse,
              hybrid_rmse / converged_rmse);
  EXPECT_NE(hybrid->plan_text().find("] vir_raster_meshes (declared"), std::string::npos) << "the model rasterizes";
  EXPECT_LT(hybrid_rmse, kVirHybridRatio * converged_rmse);
}

TEST_F(AreaShadowTest, MultiviewMvrGivesTheSerialImageExactly) {
  const uint32_t views = std::min(4u, device().limits.maxMultiviewViewCount);
  auto serial = make_loop(settings_for(ShadowTechnique::Mvr, views, 256));
  auto multiview = make_loop(settings_for(ShadowTechnique::MvrMultiview, views, 256));
  ASSERT_TRUE(serial && multiview);
  EXPECT_EQ(render_visibility(*serial).visibility, render_visibility(*multiview).visibility);
  EXPECT_NE(multiview->plan_text().find("] mvr_multiview (declared"), std::string::npos);
  const Status refused = multiview->set_shadow_settings(
      settings_for(ShadowTechnique::MvrMultiview, device().limits.maxMultiviewViewCount + 1, 256));
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("multiview"), std::string::npos) << refused.error().message;
}

TEST_F(AreaShadowTest, LayeredMvrGivesTheSerialImageExactly) {
  auto serial = make_loop(settings_for(ShadowTechnique::Mvr, 8, 256));
  auto layered = make_loop(settings_for(ShadowTechnique::MvrLayered, 8, 256));
  ASSERT_TRUE(serial && layered);
  const metrics::VisibilityImage a = render_visibility(*serial);
  const metrics::VisibilityImage b = render_visibility(*layered);
  EXPECT_EQ(a.visibility, b.visibility);
  EXPECT_NE(serial->plan_text().find("] mvr_shadow_maps (declared"), std::string::npos);
  EXPECT_NE(layered->plan_text().find("] mvr_layered (declared"), std::string::npos);
}

// Off: the shadow passes are still declared, and the graph culls them (nothing
// reads the visibility image), so the plan shows what was skipped and nothing
// runs or is allocated for them.
TEST_F(AreaShadowTest, ShadowsOffCullTheShadowPasses) {
  auto loop = make_loop(settings_for(ShadowTechnique::Mvr, 4, 256));
  ASSERT_TRUE(loop);
  render_visibility(*loop);
  EXPECT_NE(loop->plan_text().find("] shadow_resolve (declared"), std::string::npos);
  loop->set_shadows(false);
  ASSERT_TRUE(loop->render_offscreen().ok());
  const std::string plan = loop->plan_text();
  EXPECT_EQ(plan.find("] shadow_resolve (declared"), std::string::npos) << plan;
  EXPECT_EQ(plan.find("] mvr_shadow_maps (declared"), std::string::npos) << plan;
  EXPECT_NE(plan.find("shadow_resolve (declared 4, system shadow_resolve): nothing reads 'visibility' v1"), std::string::npos) << plan;
  EXPECT_NE(plan.find("mvr_shadow_maps (declared 3, system shadow_maps): 'shadow_maps' v1 is read only by culled passes"),
            std::string::npos)
      << plan;
  loop->set_shadows(true);
  render_visibility(*loop);
  EXPECT_NE(loop->plan_text().find("] mvr_shadow_maps (declared"), std::string::npos) << "back to MVR";
}

TEST_F(AreaShadowTest, AZeroSizeLightHasOneView) {
  auto loop = make_loop(settings_for(ShadowTechnique::Mvr, 16, 256));
  ASSERT_TRUE(loop);
  AreaLight& light = loop->registry().get<AreaLight>(loop->scene().light);
  light.shape.width = light.shape.height = 0.0f;
  render_visibility(*loop);
  EXPECT_EQ(loop->packet().area.views.size(), 1u);
}

TEST_F(AreaShadowTest, SettingsBeyondTheDeviceAreRefused) {
  auto loop = make_loop(settings_for(ShadowTechnique::Mvr, 4, 256));
  ASSERT_TRUE(loop);
  const Status refused = loop->set_shadow_settings(settings_for(ShadowTechnique::Mvr, 100000, 256));
  ASSERT_FALSE(refused.ok());
  std::printf("refused: %s\n", refused.error().message.c_str());
  EXPECT_TRUE(loop->set_shadow_settings(settings_for(ShadowTechnique::Mvr, 64, 512)).ok());
  // The resolves read the views from a uniform buffer of PENUMBRA_MAX_LIGHT_VIEWS.
  for (ShadowTechnique t : {ShadowTechnique::Mvr, ShadowTechnique::Vir}) {
    EXPECT_TRUE(loop->set_shadow_settings(settings_for(t, PENUMBRA_MAX_LIGHT_VIEWS, 64)).ok());
    const Status beyond = loop->set_shadow_settings(settings_for(t, PENUMBRA_MAX_LIGHT_VIEWS + 1, 64));
    ASSERT_FALSE(beyond.ok());
    EXPECT_EQ(beyond.error().message, "views: 257 is outside 1..256") << "the settings table refuses first";
    // Past the table, the renderer's own check names the uniform buffer.
    const Status device_check = loop->area_shadows().check_settings(settings_for(t, PENUMBRA_MAX_LIGHT_VIEWS + 1, 64));
    ASSERT_FALSE(device_check.ok());
    EXPECT_NE(device_check.error().message.find("257 light-sample views, but the resolve reads at most 256"),
              std::string::npos)
        << device_check.error().message;
  }
  // Maps past the device's memory (V x R^2, three sets for VIR): refused with the sizes, not a failed allocation.
  const uint64_t heap_mib = largest_device_local_heap(device()) >> 20;
  ASSERT_GT(heap_mib, 0u);
  uint32_t resolution = 512;  // the first power of two whose 256 VIR maps, three sets, pass the heap
  while (uint64_t{256} * resolution * resolution * 4 * 3 <= (heap_mib << 20) && resolution < 16384) resolution *= 2;
  const Status big = loop->set_shadow_settings(settings_for(ShadowTechnique::Vir, 256, resolution));
  ASSERT_FALSE(big.ok()) << resolution;
  EXPECT_NE(big.error().message.find("more than the device's largest memory heap (" + std::to_string(heap_mib) + " MiB)"),
            std::string::npos)
      << big.error().message;
  EXPECT_TRUE(loop->set_shadow_settings(settings_for(ShadowTechnique::Vir, 8, 256)).ok()) << "and it renders on";
  EXPECT_TRUE(loop->render_offscreen().ok());
}

}  // namespace
}  // namespace penumbra::render
