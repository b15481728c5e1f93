#include "splat_native/native_splat.h"

#include "lights/light_view.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

namespace {

using penumbra::tools::clear_depths;
using penumbra::tools::kNativeSplatClearDepth;
using penumbra::tools::native_splat;
using penumbra::tools::NativeSplatInput;

// Single-threaded reference: the same float arithmetic in the same order, plain min, no atomics.
void reference_splat(const NativeSplatInput& input, std::vector<uint32_t>& depth) {
  const uint32_t r = input.resolution;
  const float rf = static_cast<float>(r);
  for (const glm::vec4& point : input.points) {
    const glm::vec4 p(glm::vec3(point), 1.0f);
    for (size_t v = 0; v < input.view_proj.size(); ++v) {
      const glm::vec4 clip = input.view_proj[v] * p;
      if (!(clip.w > 0.0f)) continue;
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      const float x = (ndc.x * 0.5f + 0.5f) * rf;
      const float y = (ndc.y * 0.5f + 0.5f) * rf;
      if (!(x >= 0.0f && x < rf && y >= 0.0f && y < rf && ndc.z >= 0.0f && ndc.z <= 1.0f)) continue;
      const size_t index = (v * r + static_cast<size_t>(std::floor(y))) * r + static_cast<size_t>(std::floor(x));
      depth[index] = std::min(depth[index], std::bit_cast<uint32_t>(ndc.z));
    }
  }
}

struct Scene {
  std::vector<glm::vec4> points;
  std::vector<glm::mat4> view_proj;
};

// Random points in a box around the origin seen by random perspective views from a shell around it.
Scene random_scene(uint32_t seed, size_t point_count, size_t view_count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> fov(0.6f, 1.4f);
  Scene scene;
  for (size_t i = 0; i < point_count; ++i) scene.points.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
  for (size_t v = 0; v < view_count; ++v) {
    glm::vec3 eye(unit(rng), unit(rng), unit(rng));
    if (glm::length(eye) < 0.1f) eye = glm::vec3(0.0f, 0.0f, 1.0f);
    eye = glm::normalize(eye) * 2.5f;  // inside the box's bounding sphere (r ~ 1.73) for some views' points
    const glm::vec3 target(0.3f * unit(rng), 0.3f * unit(rng), 0.3f * unit(rng));
    const glm::vec3 up = std::abs(glm::normalize(target - eye).y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    scene.view_proj.push_back(glm::perspectiveRH_ZO(fov(rng), 1.0f, 0.5f, 6.0f) * glm::lookAtRH(eye, target, up));
  }
  return scene;
}

std::vector<uint32_t> run_native(const NativeSplatInput& input, uint32_t threads) {
  std::vector<uint32_t> depth(input.view_proj.size() * input.resolution * input.resolution);
  clear_depths(depth);
  native_splat(input, depth, threads);
  return depth;
}

size_t written_texels(const std::vector<uint32_t>& depth) {
  size_t n = 0;
  for (uint32_t d : depth) n += d != kNativeSplatClearDepth ? 1 : 0;
  return n;
}

TEST(NativeSplat, ClearFillsPositiveInfinity) {
  std::vector<uint32_t> depth(100, 7u);
  clear_depths(depth);
  for (uint32_t d : depth) EXPECT_EQ(std::bit_cast<float>(d), std::numeric_limits<float>::infinity());
}

TEST(NativeSplat, MatchesSingleThreadedReference) {
  const Scene scene = random_scene(1234u, 5000, 7);
  const NativeSplatInput input{scene.points, scene.view_proj, 64};
  std::vector<uint32_t> expected(7 * 64 * 64);
  clear_depths(expected);
  reference_splat(input, expected);
  // The data must exercise the splat: many texels written, yet some points rejected in some views.
  ASSERT_GT(written_texels(expected), expected.size() / 4);
  ASSERT_LT(written_texels(expected), expected.size());
  for (uint32_t threads : {1u, 2u, 3u, 4u}) {
    EXPECT_EQ(run_native(input, threads), expected) << threads << " threads";
  }
}

TEST(NativeSplat, ThreadCountDoesNotChangeTheResult) {
  const Scene scene = random_scene(99u, 20000, 7);
  const NativeSplatInput input{scene.points, scene.view_proj, 64};
  const std::vector<uint32_t> one = run_native(input, 1);
  ASSERT_GT(written_texels(one), 0u);
  EXPECT_EQ(run_native(input, 4), one);
  EXPECT_EQ(run_native(input, 0), one);  // hardware_concurrency
}

// clip = (x, y, 0.5 z, z): w is the point's z, so a negative z puts the point behind the eye
// while its ndc stays inside the view.
glm::mat4 w_from_z() {
  glm::mat4 m(1.0f);
  m[2] = glm::vec4(0.0f, 0.0f, 0.5f, 1.0f);
  m[3] = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f);
  return m;
}

TEST(NativeSplat, RejectedPointsWriteNothing) {
  constexpr uint32_t r = 16;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<glm::mat4> identity{glm::mat4(1.0f)};
  const std::vector<glm::vec4> rejected{
      {nan, 0.0f, 0.5f, 1.0f}, {0.0f, nan, 0.5f, 1.0f}, {0.0f, 0.0f, nan, 1.0f},
      {inf, 0.0f, 0.5f, 1.0f}, {-inf, 0.0f, 0.5f, 1.0f}, {0.0f, 0.0f, inf, 1.0f},
      {1.0f, 0.0f, 0.5f, 1.0f},   // x == R exactly
      {0.0f, 1.0f, 0.5f, 1.0f},   // y == R exactly
      {0.0f, 0.0f, -0.01f, 1.0f},  // depth below 0
      {0.0f, 0.0f, 1.01f, 1.0f},   // depth above 1
  };
  for (const glm::vec4& p : rejected) {
    const std::vector<glm::vec4> one{p};
    EXPECT_EQ(written_texels(run_native({one, identity, r}, 2)), 0u)
        << "point (" << p.x << ", " << p.y << ", " << p.z << ")";
  }
  // Behind the eye (clip.w < 0) and on the eye plane (clip.w == 0).
  const std::vector<glm::mat4> perspective{w_from_z()};
  for (const glm::vec4& p : {glm::vec4(-0.1f, -0.1f, -0.5f, 1.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)}) {
    const std::vector<glm::vec4> one{p};
    EXPECT_EQ(written_texels(run_native({one, perspective, r}, 1)), 0u) << "point with clip.w = " << p.z;
  }
  // Controls: the same ndc in front of the eye, and the last texel just inside, are written.
  const std::vector<glm::vec4> front{{0.1f, 0.1f, 0.5f, 1.0f}};
  const std::vector<uint32_t> front_depth = run_native({front, perspective, r}, 1);
  ASSERT_EQ(written_texels(front_depth), 1u);
  EXPECT_EQ(front_depth[(9 * r) + 9], std::bit_cast<uint32_t>(0.5f));  // ndc (0.2, 0.2) -> texel (9, 9)
  const std::vector<glm::vec4> edge{{0.99f, 0.99f, 0.5f, 1.0f}};
  const std::vector<uint32_t> edge_depth = run_native({edge, identity, r}, 1);
  ASSERT_EQ(written_texels(edge_depth), 1u);
  EXPECT_EQ(edge_depth[(r - 1) * r + (r - 1)], std::bit_cast<uint32_t>(0.5f));
}

TEST(NativeSplat, NearestDepthWinsInEitherOrder) {
  constexpr uint32_t r = 8;
  const std::vector<glm::mat4> identity{glm::mat4(1.0f)};
  const glm::vec4 near_point(0.3f, -0.4f, 0.25f, 1.0f);
  const glm::vec4 far_point(0.3f, -0.4f, 0.75f, 1.0f);
  const size_t texel = static_cast<size_t>(std::floor((-0.4f * 0.5f + 0.5f) * 8.0f)) * r +
                       static_cast<size_t>(std::floor((0.3f * 0.5f + 0.5f) * 8.0f));
  for (const std::vector<glm::vec4>& points : {std::vector<glm::vec4>{near_point, far_point},
                                               std::vector<glm::vec4>{far_point, near_point}}) {
    for (uint32_t threads : {1u, 2u}) {  // with 2 threads each point has its own worker
      const std::vector<uint32_t> depth = run_native({points, identity, r}, threads);
      EXPECT_EQ(written_texels(depth), 1u);
      EXPECT_EQ(std::bit_cast<float>(depth[texel]), 0.25f) << "first depth " << points[0].z << ", " << threads
                                                           << " threads";
    }
  }
}

TEST(NativeSplat, WrongDepthSizeThrows) {
  const std::vector<glm::vec4> points{{0.0f, 0.0f, 0.5f, 1.0f}};
  const std::vector<glm::mat4> views(3, glm::mat4(1.0f));
  std::vector<uint32_t> depth(3 * 8 * 8 - 1);
  EXPECT_THROW(native_splat({points, views, 8}, depth, 1), std::invalid_argument);
}

// The factored path (what the GPU splat computes) on real light views: V
// samples of a square light over a box of points, fitted as the renderer fits
// them. It must agree with a plain single-threaded loop exactly, with any
// thread count, and with the 4x4 matrix splat of the same views except for
// texels a rounding apart.
struct LightScene {
  std::vector<glm::vec4> points;
  std::vector<glm::mat4> view_proj;
  std::vector<penumbra::tools::FactoredView> views;
  penumbra::lights::ViewAxes axes;
  glm::vec3 axis{0.0f, -1.0f, 0.0f};
};

LightScene light_scene(size_t point_count, size_t view_count) {
  std::mt19937 rng(5u);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  LightScene scene;
  for (size_t i = 0; i < point_count; ++i) {
    scene.points.emplace_back(2.0f * unit(rng), unit(rng), 2.0f * unit(rng), 1.0f);
  }
  const penumbra::lights::Aabb receivers{{-2.0f, -1.0f, -2.0f}, {2.0f, 1.0f, 2.0f}};
  const glm::vec3 direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.1f));
  scene.axis = direction;
  for (size_t v = 0; v < view_count; ++v) {
    const glm::vec3 eye(0.5f * unit(rng), 4.0f, 0.5f * unit(rng));
    const penumbra::lights::LightView fit = penumbra::lights::fit_light_view(eye, direction, receivers, 0.01f);
    const penumbra::lights::FactoredProjection f = penumbra::lights::factor_projection(
        eye, direction, fit.tan_half_min, fit.tan_half_max, fit.near_plane, fit.far_plane);
    scene.axes = f.axes;
    scene.view_proj.push_back(fit.view_proj);
    scene.views.push_back({glm::vec4(f.eye, f.depth_scale), f.tangent_map, f.depth_offset});
  }
  return scene;
}

penumbra::tools::FactoredSplatInput factored_input(const LightScene& scene, uint32_t resolution) {
  return {scene.points, scene.axes.right, scene.axes.up, scene.axis, scene.views, resolution};
}

void reference_factored_splat(const penumbra::tools::FactoredSplatInput& input, std::vector<uint32_t>& depth) {
  const uint32_t r = input.resolution;
  const float rf = static_cast<float>(r);
  for (const glm::vec4& point : input.points) {
    const glm::vec3 p(point);
    const glm::vec3 q(glm::dot(p, input.right), glm::dot(p, input.up), glm::dot(p, input.axis));
    for (size_t v = 0; v < input.views.size(); ++v) {
      const glm::vec3 e = q - glm::vec3(input.views[v].eye);
      if (!(e.z > 0.0f)) continue;
      const float inverse_depth = 1.0f / e.z;
      const glm::vec4& map = input.views[v].tangent_map;
      const float x = (e.x * inverse_depth * map.x + map.y) * rf;
      const float y = (e.y * inverse_depth * map.z + map.w) * rf;
      const float z = input.views[v].eye.w - input.views[v].depth_offset * inverse_depth;
      if (!(x >= 0.0f && x < rf && y >= 0.0f && y < rf && z >= 0.0f && z <= 1.0f)) continue;
      const size_t index = (v * r + static_cast<size_t>(std::floor(y))) * r + static_cast<size_t>(std::floor(x));
      depth[index] = std::min(depth[index], std::bit_cast<uint32_t>(z));
    }
  }
}

TEST(NativeSplat, FactoredMatchesItsReferenceAtAnyThreadCount) {
  const LightScene scene = light_scene(20000, 6);
  const auto input = factored_input(scene, 64);
  std::vector<uint32_t> expected(6 * 64 * 64);
  clear_depths(expected);
  reference_factored_splat(input, expected);
  ASSERT_GT(written_texels(expected), expected.size() / 4);
  for (uint32_t threads : {1u, 2u, 3u}) {
    std::vector<uint32_t> depth(expected.size());
    clear_depths(depth);
    native_splat(input, depth, threads);
    EXPECT_EQ(depth, expected) << threads << " threads";
  }
}

TEST(NativeSplat, FactoredAgreesWithTheMatrixSplat) {
  const LightScene scene = light_scene(20000, 6);
  constexpr uint32_t r = 128;
  std::vector<uint32_t> factored(6 * r * r), matrix(6 * r * r);
  clear_depths(factored);
  clear_depths(matrix);
  native_splat(factored_input(scene, r), factored, 2);
  native_splat(NativeSplatInput{scene.points, scene.view_proj, r}, matrix, 2);
  ASSERT_GT(written_texels(matrix), matrix.size() / 10);
  // Depths differ in their last bits (another rounding order); coverage
  // differs only where a point lies within a rounding of a texel edge, and
  // then its neighbour's depth is as near.
  size_t coverage_differs = 0;
  float largest_difference = 0.0f;
  for (size_t i = 0; i < matrix.size(); ++i) {
    const bool in_factored = factored[i] != kNativeSplatClearDepth;
    const bool in_matrix = matrix[i] != kNativeSplatClearDepth;
    if (in_factored != in_matrix) {
      ++coverage_differs;
    } else if (in_factored) {
      largest_difference = std::max(largest_difference,
                                    std::abs(std::bit_cast<float>(factored[i]) - std::bit_cast<float>(matrix[i])));
    }
  }
  EXPECT_LT(coverage_differs, matrix.size() / 1000) << coverage_differs << " of " << matrix.size() << " texels";
  EXPECT_LT(largest_difference, 1e-3f);
}

// near_centre_density keeps a point in a view's texel only within
// sqrt(1/2) / density texels of its centre (vir_splat.comp's one-texel path):
// a subset of the points per texel, so fewer texels and none nearer; a tiny
// density (a radius of 70 texels) keeps every one.
TEST(NativeSplat, NearCentreDensityKeepsThePointsNearTexelCentres) {
  const LightScene scene = light_scene(2000, 6);  // under a point a texel: the filter shows
  constexpr uint32_t r = 64;
  std::vector<uint32_t> all(6 * r * r), near(all.size()), loose(all.size());
  clear_depths(all);
  clear_depths(near);
  clear_depths(loose);
  auto input = factored_input(scene, r);
  native_splat(input, all, 2);
  input.near_centre_density = 1.5f;
  native_splat(input, near, 2);
  input.near_centre_density = 0.01f;
  native_splat(input, loose, 2);
  EXPECT_EQ(loose, all);
  const size_t written_all = written_texels(all), written_near = written_texels(near);
  std::printf("%zu texels of all points, %zu of those near a centre\n", written_all, written_near);
  EXPECT_LT(written_near, written_all * 9 / 10);
  EXPECT_GT(written_near, written_all / 4);
  for (size_t i = 0; i < all.size(); ++i) {
    if (near[i] != kNativeSplatClearDepth) {
      ASSERT_GE(near[i], all[i]) << "texel " << i;
    }
  }
}

TEST(NativeSplat, FactoredWrongDepthSizeThrows) {
  const LightScene scene = light_scene(10, 2);
  std::vector<uint32_t> depth(2 * 8 * 8 + 1);
  EXPECT_THROW(native_splat(factored_input(scene, 8), depth, 1), std::invalid_argument);
}

}  // namespace
