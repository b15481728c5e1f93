// The raster outlines' levels (render/mesh_outline.h: mesh_outlines) and the
// rule that picks one per view set (points::choose_outline): a curved mesh
// whose relief is finer than the maps resolve rasterizes as far fewer
// triangles, within a quarter of a texel of the mesh. On lavapipe under
// validation, the maps drawn that way against MVR's of the mesh itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "gpu/testing/gpu_test_fixture.h"
#include "points/hybrid/raster_or_points.h"
#include "frame/frame_loop.h"
#include "render/mesh_outline.h"
#include "scene_builder.h"
#include "support/broken_variants.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

using scene_building::kDown;
using scene_building::primitive_of;
using scene_building::SceneBuilder;

// A 4 m heightfield of n x n cells: broad hills (15 cm) under fine bumps
// (4 mm, 16 cm apart), the shape-dense ladder's terrain in small.
MeshData relief(uint32_t n) {
  MeshData mesh;
  for (uint32_t j = 0; j <= n; ++j)
    for (uint32_t i = 0; i <= n; ++i) {
      const float x = -2.0f + 4.0f * static_cast<float>(i) / static_cast<float>(n);
      const float z = -2.0f + 4.0f * static_cast<float>(j) / static_cast<float>(n);
      const float y = 0.15f * std::sin(2.0f * x) * std::cos(1.5f * z) + 0.004f * std::sin(40.0f * x) * std::sin(37.0f * z);
      mesh.vertices.push_back({{x, y, z}, {0.0f, 1.0f, 0.0f}});
    }
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      for (uint32_t k : {a, d, c, a, c, b}) mesh.indices.push_back(k);  // counter-clockwise seen from above
    }
  return mesh;
}

// Distance from p to the triangle abc (Ericson's closest point).
float distance_to_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const float denom = 1.0f / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// Each level has fewer triangles and a larger error than the one before, and
// the error it states bounds how far the mesh's vertices lie from it
// (meshoptimizer's estimate alone fell 1.37x short here; with the margin of
// 1.5 and each step's error summed it holds).
TEST(OutlineLevels, CoarserLevelsHaveFewerTrianglesAndStateTheirDistance) {
  const MeshData mesh = relief(96);
  const std::vector<MeshOutline> levels = mesh_outlines(mesh);
  ASSERT_GE(levels.size(), 4u);
  for (size_t k = 1; k < levels.size(); ++k) {
    std::printf("level %zu: %zu triangles, error %.5f m\n", k, levels[k].indices.size() / 3, levels[k].error);
    EXPECT_LE(10 * levels[k].indices.size(), 9 * levels[k - 1].indices.size());
    EXPECT_GE(levels[k].error, levels[k - 1].error);
  }
  EXPECT_LT(levels.back().indices.size(), mesh.indices.size() / 10) << "the fine bumps are below the coarse errors";
  for (size_t k : {size_t{2}, levels.size() - 1}) {
    const std::vector<uint32_t>& idx = levels[k].indices;
    float worst = 0.0f;
    for (size_t v = 0; v < mesh.vertices.size(); v += 7) {
      float nearest = 1e30f;
      for (size_t t = 0; t + 2 < idx.size(); t += 3)
        nearest = std::min(nearest, distance_to_triangle(mesh.vertices[v].position, mesh.vertices[idx[t]].position,
                                                         mesh.vertices[idx[t + 1]].position,
                                                         mesh.vertices[idx[t + 2]].position));
      worst = std::max(worst, nearest);
    }
    std::printf("level %zu: vertices at most %.5f m away (stated %.5f)\n", k, worst, levels[k].error);
    EXPECT_LE(worst, levels[k].error) << "level " << k;
  }
}

TEST(OutlineLevels, TheLevelFollowsTheTexelAtTheNearestDepthAndTheScale) {
  points::OutlineLevels levels;
  levels.count = 4;
  levels.error = {0.0f, 0.004f, 0.01f, 0.02f};
  points::HybridViews views;
  views.eye = glm::vec3(0.0f, 7.0f, 0.0f);
  views.axis = glm::vec3(0.0f, -1.0f, 0.0f);
  views.texel_per_depth = 0.01f;
  views.near = 0.5f;
  views.outline_texels = 0.25f;
  const glm::vec3 half(1.0f, 0.5f, 1.0f);
  // Nearest depth 6.5: a texel of 6.5 cm, a quarter of it 1.6 cm: level 2.
  EXPECT_EQ(points::choose_outline(levels, glm::mat4(1.0f), glm::vec3(0.0f), half, views), 2u);
  // Scaled by 2 the errors double: level 1.
  EXPECT_EQ(points::choose_outline(levels, glm::mat4(2.0f), glm::vec3(0.0f), half, views), 1u);
  // Nearer, at 1.7 m: 0.425 cm allowed, level 1 fits; at 0.5 m (the near plane) none does.
  EXPECT_EQ(points::choose_outline(levels, glm::mat4(1.0f), glm::vec3(0.0f, 4.8f, 0.0f), half, views), 1u);
  EXPECT_EQ(points::choose_outline(levels, glm::mat4(1.0f), glm::vec3(0.0f, 6.5f, 0.0f), half, views), 0u);
  // Half a texel (the default, kOutlineTexels) allows 3.25 cm: level 3.
  views.outline_texels = 0.5f;
  EXPECT_EQ(points::choose_outline(levels, glm::mat4(1.0f), glm::vec3(0.0f), half, views), 3u);
  // Views the model has not seen (zero texel): the finest.
  EXPECT_EQ(points::choose_outline(levels, glm::mat4(1.0f), glm::vec3(0.0f), half, points::HybridViews{}), 0u);
}

constexpr uint32_t kResolution = 256;  // texels of 1.5 cm at the relief: its fine bumps are below half

class OutlineLevelsGpuTest : public GpuTest {
 protected:
  struct Frame {
    std::vector<float> maps;
    HybridPlan plan;
    std::vector<shader::ShadowView> views;
  };
  Frame render(ShadowTechnique technique, bool hybrid, bool coarsest = false) {
    SceneBuilder b;
    b.primitive(primitive_of(relief(160), glm::vec3(0.0f)))
        .light(glm::vec3(0.2f, 3.0f, -0.1f), kDown, 1.0f, 1.0f)
        .camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    options.scene_asset = b.build();
    ShadowSettings s;
    s.technique = technique;
    s.views = 16;
    s.resolution = kResolution;
    s.raster_constant_bias = 0.0f;  // MVR's depths as drawn
    s.slope_bias = 0.0f;
    s.vir.hybrid = hybrid;
    s.vir.cache_points = false;
    options.shadow_settings = s;
    options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return {};
    if (coarsest) test_support::coarsest_outlines(*loop.value());
    for (int frame = 0; frame < 2; ++frame) {
      const Status status = loop.value()->render_offscreen();
      EXPECT_TRUE(status.ok()) << status.error().message;
    }
    return {test_support::captured_floats(*loop.value(), "shadow_maps"), loop.value()->area_shadows().hybrid_plan(),
            loop.value()->packet().area.views};
  }
};

// How far apart two maps' view depths are, in texels at that depth (each
// view's NDC depth = frame_eye.w - frame_right.w / d), over the texels both
// cover: the 99th percentile, and how many texels only one covers.
struct DepthGap {
  double p99_texels = 0.0, max_texels = 0.0;
  uint64_t both = 0, one = 0;
};
DepthGap depth_gap(const std::vector<float>& a, const std::vector<float>& b, const std::vector<shader::ShadowView>& views,
                   uint32_t resolution) {
  DepthGap gap;
  std::vector<double> texels;
  const size_t per_view = size_t{resolution} * resolution;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const bool in_a = a[i] < 1.0f && std::isfinite(a[i]), in_b = b[i] < 1.0f && std::isfinite(b[i]);
    if (in_a != in_b) ++gap.one;
    if (!in_a || !in_b) continue;
    const shader::ShadowView& v = views.at(i / per_view);
    const double da = v.frame_right.w / (v.frame_eye.w - a[i]), db = v.frame_right.w / (v.frame_eye.w - b[i]);
    texels.push_back(std::abs(da - db) / (v.eye.w * da));
  }
  gap.both = texels.size();
  if (texels.empty()) return gap;
  gap.max_texels = *std::max_element(texels.begin(), texels.end());
  const size_t p99 = texels.size() * 99 / 100;
  std::nth_element(texels.begin(), texels.begin() + static_cast<std::ptrdiff_t>(p99), texels.end());
  gap.p99_texels = texels[p99];
  return gap;
}

// The hybrid rasterizes the relief at a coarse outline level (under a third
// of its 51,200 triangles) and its maps stay with MVR's of the whole mesh:
// every texel both cover within the rule's half texel of depth, and
// coverage differing on under 0.2 % of them. Measured at 256^2: 11,917
// triangles, depth gap 0.100 texels at the 99th percentile, 0.426 at most;
// broken on purpose (every outline at its coarsest level) 0.385 and 0.860,
// and the test fails.
TEST_F(OutlineLevelsGpuTest, ACoarseOutlineKeepsTheMapsWithinItsTolerance) {
  const Frame hybrid = render(ShadowTechnique::Vir, true);
  const Frame mesh = render(ShadowTechnique::Mvr, false);
  ASSERT_EQ(hybrid.plan.raster_meshes, 1u) << "the model rasterizes the relief";
  EXPECT_LT(hybrid.plan.raster_triangles, 51200u / 3) << "at a coarse level";
  const DepthGap gap = depth_gap(hybrid.maps, mesh.maps, mesh.views, kResolution);
  std::printf("hybrid: %llu raster triangles; depth gap p99 %.3f texels (max %.3f) over %llu texels, %llu covered by "
              "one only\n",
              static_cast<unsigned long long>(hybrid.plan.raster_triangles), gap.p99_texels, gap.max_texels,
              static_cast<unsigned long long>(gap.both), static_cast<unsigned long long>(gap.one));
  ASSERT_GT(gap.both, 100000u);
  EXPECT_LT(gap.p99_texels, points::kOutlineTexels);
  EXPECT_LT(gap.max_texels, points::kOutlineTexels) << "nowhere further than the rule's half texel";
  EXPECT_LT(static_cast<double>(gap.one), 2e-3 * static_cast<double>(gap.both));

  const Frame broken = render(ShadowTechnique::Vir, true, true);
  const DepthGap broken_gap = depth_gap(broken.maps, mesh.maps, mesh.views, kResolution);
  std::printf("coarsest level: depth gap p99 %.3f texels, max %.3f\n", broken_gap.p99_texels, broken_gap.max_texels);
  EXPECT_GT(broken_gap.max_texels, points::kOutlineTexels);
}

}  // namespace
}  // namespace penumbra::render
