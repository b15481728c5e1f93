// Ground truth against answers derived by hand from the geometry of
// scenes.h: full light, full shadow, the linear penumbra ramp of a straight
// edge, hard shadows of a single light sample.
#include <gtest/gtest.h>

#include <cmath>

#include "groundtruth/visibility.h"
#include "scenes.h"

namespace penumbra::groundtruth {
namespace {

using namespace test_scenes;

TEST(Receivers, PixelCentresFollowVulkanNdc) {
  const auto scene = make_scene(false);
  const Receivers r = trace_receivers(*scene, down_camera(64, 32));
  // 90 degrees vertically, aspect 2: the ground spans x in [-3, 3] and z in
  // [-1.5, 1.5]. Pixel (0, 0)'s centre is NDC (-1 + 1/64, -1 + 1/32): x =
  // -3 (63/64), and NDC y down with screen up = -z gives z = -1.5 (31/32).
  ASSERT_EQ(r.mask.size(), 64u * 32u);
  ASSERT_TRUE(r.mask[0]);
  EXPECT_NEAR(r.positions[0].x, -3.0f * 63.0f / 64.0f, 1e-4f);
  EXPECT_NEAR(r.positions[0].y, 0.0f, 1e-5f);
  EXPECT_NEAR(r.positions[0].z, -1.5f * 31.0f / 32.0f, 1e-4f);
  const size_t last = r.mask.size() - 1;
  EXPECT_NEAR(r.positions[last].x, 3.0f * 63.0f / 64.0f, 1e-4f);
  EXPECT_NEAR(r.positions[last].z, 1.5f * 31.0f / 32.0f, 1e-4f);
  // The ground's winding gives a -y or +y normal; it must face the camera.
  EXPECT_EQ(r.normals[0], glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(Receivers, MissedPixelsAreNotReceivers) {
  auto scene = std::make_unique<EmbreeScene>();
  const Mesh small = horizontal_quad(-0.5f, 0.5f, -0.5f, 0.5f, 0.0f);  // a third of the view
  scene->add_mesh(small.positions, small.indices);
  scene->commit();
  const GroundTruth gt = render_converged(*scene, down_camera(30, 30), area_light(), {4, 0, 0});
  EXPECT_EQ(gt.image.receiver_mask[0], 0);  // corner looks past the square
  EXPECT_EQ(gt.image.visibility[0], 0.0f);
  EXPECT_EQ(gt.image.receiver_mask[gt.image.index(15, 15)], 1);
  EXPECT_EQ(gt.image.visibility[gt.image.index(15, 15)], 1.0f);
}

TEST(Converged, NoOccluderIsFullyLitExactly) {
  const auto scene = make_scene(false);
  const GroundTruth gt = render_converged(*scene, down_camera(48, 48), area_light(), {8, 1, 0});
  for (size_t i = 0; i < gt.image.pixel_count(); ++i) {
    ASSERT_EQ(gt.image.receiver_mask[i], 1) << i;
    ASSERT_EQ(gt.image.visibility[i], 1.0f) << i;
  }
  EXPECT_EQ(gt.noise.half_vs_half_rmse, 0.0);
  EXPECT_EQ(gt.stats.shadow_rays, 48u * 48u * 64u);
}

TEST(Converged, StraightEdgeGivesTheLinearRampWithinTheNoiseFloor) {
  const auto scene = make_scene(true);
  const Receivers receivers = trace_receivers(*scene, down_camera(64, 64));
  constexpr uint32_t kStrata = 32;
  const GroundTruth gt = render_converged(*scene, receivers, area_light(), {kStrata, 7, 0});
  const double y0 = scene->ray_offset();
  // Per pixel, stratification bounds the error by one column of strata (1/N);
  // the 3 sigma term covers what the noise floor measures on top.
  const double tolerance = 3.0 * gt.noise.full_estimate_error + 1.0 / kStrata;
  size_t umbra = 0, lit = 0, ramp = 0;
  double worst = 0.0;
  for (size_t i = 0; i < receivers.mask.size(); ++i) {
    ASSERT_TRUE(receivers.mask[i]);
    const double x = receivers.positions[i].x;
    const double expected = edge_visibility(x, y0);
    const double got = gt.image.visibility[i];
    if (expected == 0.0 && x < -0.51) {  // a step away from the ramp's end: exact
      ASSERT_EQ(got, 0.0) << "x = " << x;
      ++umbra;
    } else if (expected == 1.0 && x > 0.51) {
      ASSERT_EQ(got, 1.0) << "x = " << x;
      ++lit;
    } else {
      worst = std::fmax(worst, std::abs(got - expected));
      EXPECT_NEAR(got, expected, tolerance) << "x = " << x;
      ++ramp;
    }
  }
  EXPECT_GT(umbra, 500u);
  EXPECT_GT(lit, 500u);
  EXPECT_GT(ramp, 1000u);  // about 21 of 64 columns
  EXPECT_GT(gt.noise.full_estimate_error, 0.0);
  RecordProperty("worst_ramp_error", std::to_string(worst));
}

TEST(Converged, NoiseFloorShrinksWithMoreStrata) {
  const auto scene = make_scene(true);
  const Receivers receivers = trace_receivers(*scene, down_camera(48, 48));
  const GroundTruth coarse = render_converged(*scene, receivers, area_light(), {8, 3, 0});
  const GroundTruth fine = render_converged(*scene, receivers, area_light(), {32, 3, 0});
  EXPECT_GT(coarse.noise.half_vs_half_rmse, 0.0);
  // Stratified sampling of a straight edge: error ~ N^-1.5, so 16 times more
  // samples give about 1/8 of the noise; ask for at least a halving.
  EXPECT_LT(fine.noise.half_vs_half_rmse, 0.5 * coarse.noise.half_vs_half_rmse);
  EXPECT_DOUBLE_EQ(fine.noise.full_estimate_error, fine.noise.half_vs_half_rmse / 2.0);
}

TEST(Converged, PointLightGivesTheHardShadowOfTheCentre) {
  const auto scene = make_scene(true);
  const Camera camera = down_camera(40, 40);
  RectLight point = area_light();
  point.half_width = point.half_height = 0.0f;
  const GroundTruth converged = render_converged(*scene, camera, point, {16, 5, 0});
  const glm::vec3 centre[] = {point.center};
  const GroundTruth matched = render_matched(*scene, camera, centre);
  EXPECT_EQ(converged.image.visibility, matched.image.visibility);
  EXPECT_EQ(converged.noise.half_vs_half_rmse, 0.0);
  // The centre above the edge: shadow exactly where x < 0 (x > 0 lit).
  const Receivers receivers = trace_receivers(*scene, camera);
  for (size_t i = 0; i < receivers.mask.size(); ++i) {
    const float x = receivers.positions[i].x;
    if (std::abs(x) > 0.01f) {
      EXPECT_EQ(converged.image.visibility[i], x < 0.0f ? 0.0f : 1.0f) << x;
    }
  }
}

TEST(Matched, OneSampleIsTheHardShadowWorkedOutByHand) {
  const auto scene = make_scene(true);
  const glm::vec3 sample{0.3f, kLightHeight, 0.2f};
  const glm::vec3 up{0.0f, 1.0f, 0.0f};
  // From (x, 0, z) towards the sample, the ray is at height h = H/2 halfway:
  // at x + (0.3 - x)/2, blocked when that is < 0, i.e. x < -0.3.
  EXPECT_EQ(point_visibility(*scene, {-0.4f, 0.0f, 0.0f}, up, {&sample, 1}), 0.0f);  // crosses at -0.05
  EXPECT_EQ(point_visibility(*scene, {-0.2f, 0.0f, 0.5f}, up, {&sample, 1}), 1.0f);  // crosses at +0.05

  const Receivers receivers = trace_receivers(*scene, down_camera(40, 40));
  const GroundTruth gt = render_matched(*scene, receivers, {&sample, 1});
  size_t checked = 0;
  for (size_t i = 0; i < receivers.mask.size(); ++i) {
    const float x = receivers.positions[i].x;
    if (std::abs(x + 0.3f) < 0.01f) continue;  // on the shadow boundary
    EXPECT_EQ(gt.image.visibility[i], x < -0.3f ? 0.0f : 1.0f) << "x = " << x;
    ++checked;
  }
  EXPECT_GT(checked, 1500u);
}

TEST(Matched, VisibilityIsTheFractionOfUnblockedSamples) {
  const auto scene = make_scene(true);
  const glm::vec3 up{0.0f, 1.0f, 0.0f};
  // From (-0.2, 0, 0): a sample at l crosses h at (-0.2 + l)/2: l = -0.4 and
  // 0.1 are blocked, l = 0.3 and 0.4 are not.
  const glm::vec3 samples[] = {{-0.4f, kLightHeight, 0.0f},
                               {0.1f, kLightHeight, 0.0f},
                               {0.3f, kLightHeight, 0.0f},
                               {0.4f, kLightHeight, 0.0f}};
  EXPECT_EQ(point_visibility(*scene, {-0.2f, 0.0f, 0.0f}, up, samples), 0.5f);
}

}  // namespace
}  // namespace penumbra::groundtruth

namespace penumbra::groundtruth {
namespace {

// A plane seen at a grazing angle has no silhouette; a box standing on it has
// one along its outline, and only there.
TEST(ExcludeSilhouettes, OnlyDepthDiscontinuitiesAreLeftOut) {
  EmbreeScene plane;
  const test_scenes::Mesh g = test_scenes::ground();
  plane.add_mesh(g.positions, g.indices);
  plane.commit();
  Camera grazing;
  grazing.width = 64;
  grazing.height = 36;
  grazing.position = {0.0f, 0.3f, 6.0f};
  grazing.view_projection = glm::perspectiveRH_ZO(0.8f, 16.0f / 9.0f, 0.1f, 100.0f) *
                            glm::lookAtRH(grazing.position, glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0, 1, 0));
  Receivers receivers = trace_receivers(plane, grazing);
  size_t ground_pixels = 0;
  for (uint8_t m : receivers.mask) ground_pixels += m;
  ASSERT_GT(ground_pixels, 500u);
  // Pixels next to the horizon (the sky) are excluded; nothing else.
  const size_t excluded = exclude_silhouettes(receivers, grazing.position);
  EXPECT_LE(excluded, size_t{grazing.width} * 2) << "at most the row along the horizon and the plane's far edge";

  EmbreeScene with_box;
  with_box.add_mesh(g.positions, g.indices);
  const test_scenes::Mesh lid = test_scenes::horizontal_quad(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f);
  with_box.add_mesh(lid.positions, lid.indices);
  with_box.commit();
  Camera above = grazing;
  above.position = {0.0f, 4.0f, 4.0f};
  above.view_projection = glm::perspectiveRH_ZO(0.8f, 16.0f / 9.0f, 0.1f, 100.0f) *
                          glm::lookAtRH(above.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  Receivers plain = trace_receivers(plane, above);
  EXPECT_EQ(exclude_silhouettes(plain, above.position), 0u) << "the ground fills the view: no silhouette";
  Receivers boxed = trace_receivers(with_box, above);
  const size_t outline = exclude_silhouettes(boxed, above.position);
  EXPECT_GT(outline, 20u);
  EXPECT_LT(outline, 200u) << "the lid's outline, a ring a pixel or two wide";
}

}  // namespace
}  // namespace penumbra::groundtruth
