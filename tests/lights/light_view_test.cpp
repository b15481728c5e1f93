#include "lights/light_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "lights/area_light.h"

namespace penumbra::lights {
namespace {

constexpr float kTolerance = 1e-4f;

const Aabb kReceivers{{-2.0f, 0.0f, -3.0f}, {2.0f, 1.0f, 1.0f}};

std::array<glm::vec3, 8> corners_of(const Aabb& box) {
  std::array<glm::vec3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[i] = {(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z};
  }
  return corners;
}

glm::vec3 project(const glm::mat4& view_proj, glm::vec3 p) {
  const glm::vec4 clip = view_proj * glm::vec4(p, 1.0f);
  return glm::vec3(clip) / clip.w;
}

// Every corner inside clip space, and each of the four side planes touched by
// at least one corner (the fit is tight).
void expect_tight_fit(const LightView& view, const Aabb& box) {
  ASSERT_TRUE(view.covers_receivers);
  glm::vec2 lo{1e9f}, hi{-1e9f};
  for (const glm::vec3& corner : corners_of(box)) {
    const glm::vec3 ndc = project(view.view_proj, corner);
    EXPECT_GE(ndc.x, -1.0f - kTolerance);
    EXPECT_LE(ndc.x, 1.0f + kTolerance);
    EXPECT_GE(ndc.y, -1.0f - kTolerance);
    EXPECT_LE(ndc.y, 1.0f + kTolerance);
    EXPECT_GE(ndc.z, 0.0f - kTolerance);
    EXPECT_LE(ndc.z, 1.0f + kTolerance);
    lo = glm::min(lo, glm::vec2(ndc));
    hi = glm::max(hi, glm::vec2(ndc));
  }
  EXPECT_NEAR(lo.x, -1.0f, 1e-3f);
  EXPECT_NEAR(hi.x, 1.0f, 1e-3f);
  EXPECT_NEAR(lo.y, -1.0f, 1e-3f);
  EXPECT_NEAR(hi.y, 1.0f, 1e-3f);
}

TEST(FitLightView, SampleStraightAboveTheBounds) {
  const LightView view = fit_light_view({0.0f, 6.0f, -1.0f}, {0.0f, -1.0f, 0.0f}, kReceivers, 0.05f);
  expect_tight_fit(view, kReceivers);
  EXPECT_NEAR(view.near_plane, 0.9f * 5.0f, 1e-4f);
  EXPECT_NEAR(view.far_plane, 1.01f * 6.0f, 1e-4f);
  // Centred above a box symmetric in x: the frustum is symmetric in x.
  EXPECT_NEAR(view.tan_half_min.x, -view.tan_half_max.x, 1e-5f);
}

TEST(FitLightView, SampleOffToTheSideGivesAnOffAxisFrustum) {
  const glm::vec3 eye{5.0f, 6.0f, 0.0f};
  const LightView view = fit_light_view(eye, {0.0f, -1.0f, 0.0f}, kReceivers, 0.05f);
  expect_tight_fit(view, kReceivers);
  EXPECT_GT(std::abs(view.tan_half_min.x + view.tan_half_max.x), 0.1f);
  // The same through the matrix-only entry point, and from a tilted light.
  EXPECT_EQ(sample_view_projection(eye, {0.0f, -1.0f, 0.0f}, kReceivers, 0.05f), view.view_proj);
  expect_tight_fit(fit_light_view(eye, glm::normalize(glm::vec3(-0.5f, -1.0f, 0.2f)), kReceivers, 0.05f), kReceivers);
}

TEST(FitLightView, AreaLightSamplesAllFit) {
  AreaLightShape light;
  light.center = {0.0f, 5.0f, -1.0f};
  light.orientation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));  // shines down -y
  light.width = 2.0f;
  light.height = 1.0f;
  ASSERT_NEAR(glm::distance(light.normal(), glm::vec3(0.0f, -1.0f, 0.0f)), 0.0f, 1e-6f);
  for (const glm::vec3& eye : sample_light(light, {16, 1, false}, 0)) {
    expect_tight_fit(fit_light_view(eye, light.normal(), kReceivers, 0.05f), kReceivers);
  }
}

TEST(FitLightView, VulkanClipConventions) {
  const LightView view = fit_light_view({0.0f, 6.0f, -1.0f}, {0.0f, -1.0f, 0.0f}, kReceivers, 0.05f);
  // Nearer points get smaller depth; the near plane maps to 0, the far to 1.
  const glm::vec3 top = project(view.view_proj, {0.0f, 1.0f, -1.0f});
  const glm::vec3 bottom = project(view.view_proj, {0.0f, 0.0f, -1.0f});
  EXPECT_LT(top.z, bottom.z);
  EXPECT_NEAR(project(view.view_proj, {0.0f, 6.0f - view.near_plane, -1.0f}).z, 0.0f, 1e-4f);
  EXPECT_NEAR(project(view.view_proj, {0.0f, 6.0f - view.far_plane, -1.0f}).z, 1.0f, 1e-4f);
  // Looking down -y with up = +z: world +z is view up, which Vulkan's flip
  // sends to negative clip y (the top of the framebuffer).
  EXPECT_LT(project(view.view_proj, {0.0f, 0.0f, 0.5f}).y, project(view.view_proj, {0.0f, 0.0f, -2.5f}).y);
}

TEST(FitLightView, TexelWorldSizeGrowsWithDepth) {
  const LightView view = fit_light_view({0.0f, 6.0f, -1.0f}, {0.0f, -1.0f, 0.0f}, kReceivers, 0.05f);
  const glm::vec2 at_floor = texel_world_size(view, 6.0f, 1024);
  // The fit is set by the top face (depth 5, half-width 2), the widest in
  // tangent: 2 * 2 / 5 across at unit depth.
  EXPECT_NEAR(at_floor.x, 6.0f * (view.tan_half_max.x - view.tan_half_min.x) / 1024.0f, 1e-7f);
  EXPECT_NEAR(at_floor.x, 6.0f * (2.0f * 2.0f / 5.0f) / 1024.0f, 1e-6f);
  EXPECT_NEAR(texel_world_size(view, 3.0f, 1024).x, 0.5f * at_floor.x, 1e-8f);
}

TEST(FitLightView, BoundsStraddlingTheLightPlaneAreClippedAtNear) {
  // The light sits inside the box's height range: the upper part is behind it.
  const Aabb box{{-1.0f, -1.0f, -1.0f}, {1.0f, 3.0f, 1.0f}};
  const LightView view = fit_light_view({0.0f, 2.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, box, 0.1f);
  ASSERT_TRUE(view.covers_receivers);
  EXPECT_FLOAT_EQ(view.near_plane, 0.1f);
  EXPECT_NEAR(view.far_plane, 3.0f * 1.01f, 1e-5f);
  // The slice through the near plane is the widest part: 1 / 0.1 in tangent.
  EXPECT_NEAR(view.tan_half_max.x, 10.0f, 1e-3f);
  EXPECT_NEAR(view.tan_half_min.x, -10.0f, 1e-3f);
  // Every corner in front of the near plane still projects inside.
  for (const glm::vec3& corner : corners_of(box)) {
    if (2.0f - corner.y < view.near_plane) continue;
    const glm::vec3 ndc = project(view.view_proj, corner);
    EXPECT_LE(std::max(std::abs(ndc.x), std::abs(ndc.y)), 1.0f + kTolerance);
  }
}

TEST(FitLightView, BoundsBehindTheLightAreReportedNotFitted) {
  const LightView view = fit_light_view({0.0f, -5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, kReceivers, 0.1f);
  EXPECT_FALSE(view.covers_receivers);
  EXPECT_FLOAT_EQ(view.near_plane, 0.1f);
  EXPECT_FLOAT_EQ(view.far_plane, 0.2f);
  EXPECT_TRUE(std::isfinite(view.view_proj[0][0]));
}

// The factored form gives view_proj's image position and depth, for views
// straight above, off to the side and along a slanted light, and for an eye
// given camera-relative (points shifted the same way).
TEST(FactorProjection, MatchesTheViewProjection) {
  const glm::vec3 camera(3.0f, 1.5f, -2.0f);
  for (const glm::vec3 direction : {glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.4f, -1.0f, 0.3f)}) {
    for (const glm::vec3 eye : {glm::vec3(0.0f, 6.0f, -1.0f), glm::vec3(3.0f, 5.0f, 2.0f)}) {
      const LightView view = fit_light_view(eye, direction, kReceivers, 0.05f);
      const FactoredProjection f = factor_projection(eye - camera, direction, view.tan_half_min, view.tan_half_max,
                                                     view.near_plane, view.far_plane);
      const glm::vec3 axis = glm::normalize(direction);
      for (const glm::vec3& p : corners_of(kReceivers)) {
        const glm::vec3 ndc = project(view.view_proj, p);
        const glm::vec3 r = p - camera;
        const glm::vec3 e = glm::vec3(glm::dot(r, f.axes.right), glm::dot(r, f.axes.up), glm::dot(r, axis)) - f.eye;
        const glm::vec2 image(e.x / e.z * f.tangent_map.x + f.tangent_map.y,
                              e.y / e.z * f.tangent_map.z + f.tangent_map.w);
        EXPECT_NEAR(image.x, ndc.x * 0.5f + 0.5f, kTolerance);
        EXPECT_NEAR(image.y, ndc.y * 0.5f + 0.5f, kTolerance);
        EXPECT_NEAR(f.depth_scale - f.depth_offset / e.z, ndc.z, kTolerance);
      }
    }
  }
}

}  // namespace
}  // namespace penumbra::lights
