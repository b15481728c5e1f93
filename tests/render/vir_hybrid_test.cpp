// VIR's hybrid (points/hybrid/raster_or_points.h, shadows/hybrid_raster.h): the cost
// model's choice on synthetic meshes, the raster outlines it prices
// (render/mesh_outline.h), and on lavapipe under validation the maps of a
// scene split between raster and points against MVR's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu/testing/gpu_test_fixture.h"
#include "points/hybrid/raster_or_points.h"
#include "frame/frame_loop.h"
#include "render/mesh_outline.h"
#include "render/mesh_shapes.h"
#include "scene_builder.h"
#include "vir_coverage.h"
#include "support/broken_variants.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

using scene_building::kDown;
using scene_building::primitive_of;
using scene_building::SceneBuilder;
using vir_testing::compare_coverage;
using vir_testing::Coverage;

// A flat square of n x n cells (two triangles each, shared vertices), side
// `size`, in the XZ plane facing up: a gridded ground.
MeshData gridded_plane(float size, uint32_t n) {
  MeshData mesh;
  for (uint32_t j = 0; j <= n; ++j)
    for (uint32_t i = 0; i <= n; ++i) {
      const glm::vec3 p(size * (static_cast<float>(i) / static_cast<float>(n) - 0.5f), 0.0f,
                        size * (static_cast<float>(j) / static_cast<float>(n) - 0.5f));
      mesh.vertices.push_back({p, glm::vec3(0.0f, 1.0f, 0.0f)});
    }
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, a, d, c});
    }
  return mesh;
}

// A unit box whose six faces are n x n grids with their own vertices (split
// normals at the edges, as exporters write boxes).
MeshData gridded_box(uint32_t cells) {
  MeshData box;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      MeshData face = gridded_plane(1.0f, cells);
      for (Vertex& v : face.vertices) {
        glm::vec3 p(v.position.x, 0.5f * side, v.position.z);  // the face y = +-0.5
        glm::vec3 n(0.0f, side, 0.0f);
        if (axis == 1) { p = glm::vec3(p.y, p.z, p.x); n = glm::vec3(n.y, n.z, n.x); }
        if (axis == 2) { p = glm::vec3(p.z, p.x, p.y); n = glm::vec3(n.z, n.x, n.y); }
        v = {p, n};
      }
      const auto base = static_cast<uint32_t>(box.vertices.size());
      box.vertices.insert(box.vertices.end(), face.vertices.begin(), face.vertices.end());
      for (size_t i = 0; i < face.indices.size(); i += 3)  // the mirrored faces wound the other way
        for (size_t k : side > 0.0f ? std::array<size_t, 3>{0, 1, 2} : std::array<size_t, 3>{0, 2, 1})
          box.indices.push_back(base + face.indices[i + k]);
    }
  return box;
}

points::MeshFootprint footprint_of(const MeshData& mesh, glm::vec3 centre) {
  const MeshOutline outline = mesh_outline(mesh);
  points::MeshFootprint f;
  f.triangles = mesh.indices.size() / 3;
  f.raster_triangles = outline.indices.size() / 3;
  f.axis_areas = axis_projected_areas(mesh);
  f.model = glm::translate(glm::mat4(1.0f), centre);
  f.centre = centre;
  return f;
}

// The views of a light 10 m above the origin looking down, a 60 degree frustum.
points::HybridViews views_from_above(uint32_t count, uint32_t resolution) {
  points::HybridViews v;
  v.eye = glm::vec3(0.0f, 10.0f, 0.0f);
  v.axis = glm::vec3(0.0f, -1.0f, 0.0f);
  v.texel_per_depth = 2.0f * std::tan(glm::radians(30.0f)) / static_cast<float>(resolution);
  v.near = 0.1f;
  v.resolution = resolution;
  v.count = count;
  return v;
}

TEST(MeshOutline, AGriddedPlaneBecomesTwoTrianglesAndABoxAFewDozen) {
  const MeshOutline plane = mesh_outline(gridded_plane(20.0f, 200));
  EXPECT_EQ(plane.indices.size(), 6u);
  EXPECT_LE(plane.error, 1e-6f);
  // The box's 6,912 triangles: meshoptimizer 0.18 stops at 64 (its split
  // normals make each edge a seam, which collapses only along itself and
  // not into the corners), not the 12 a box needs; bound: 1 %.
  const MeshData gridded = gridded_box(24);
  const MeshOutline box = mesh_outline(gridded);
  EXPECT_LE(box.indices.size(), gridded.indices.size() / 100);
  EXPECT_LE(box.error, 1e-6f);
  // The projected areas: the plane's 400 m^2 are all seen from above.
  const glm::vec3 areas = axis_projected_areas(gridded_plane(20.0f, 200));
  EXPECT_NEAR(areas.y, 400.0f, 0.01f);
  EXPECT_NEAR(areas.x + areas.z, 0.0f, 1e-4f);
}

// A curved mesh keeps most of its triangles (nothing is flat enough to merge
// within 1e-5 of its extent), and whatever it drops stays within that.
TEST(MeshOutline, ASphereStaysNearlyAsItIs) {
  const MeshData sphere = make_sphere(160, 320);
  const MeshOutline outline = mesh_outline(sphere);
  EXPECT_GE(outline.indices.size(), sphere.indices.size() / 2);
  EXPECT_LE(outline.error, 2e-5f * 2.0f);
}

// The two cases, at 128 views: one big quad is cheaper rasterized;
// a dense sphere of 100 k sub-texel triangles is cheaper as points. The gridded ground is
// priced by its outline (2 triangles) and rasterizes too.
TEST(RasterOrPoints, ABigQuadRastersAndADenseSphereBecomesPoints) {
  const points::HybridCosts costs;
  const points::HybridViews views = views_from_above(128, 1024);
  const points::MeshPrice quad = points::price_mesh(footprint_of(make_plane(10.0f), glm::vec3(0.0f)), views, costs);
  EXPECT_TRUE(quad.raster()) << quad.raster_ns << " ns raster against " << quad.points_ns << " ns points";
  const MeshData sphere = make_sphere(224, 224);  // 100,352 triangles
  ASSERT_GT(sphere.indices.size() / 3, 100000u);
  MeshData small = sphere;
  for (Vertex& v : small.vertices) v.position *= 0.5f;
  const points::MeshPrice dense = points::price_mesh(footprint_of(small, glm::vec3(0.0f, 0.5f, 0.0f)), views, costs);
  EXPECT_FALSE(dense.raster()) << dense.raster_ns << " ns raster against " << dense.points_ns << " ns points";
  // The sphere covers 2 pi r^2 (both halves) over texels of 10.7 mm at 9.5 m.
  const double texel = 9.5 * views.texel_per_depth;
  EXPECT_NEAR(dense.texels, 2.0 * 3.14159 * 0.25 / (texel * texel), 0.2 * dense.texels);

  const points::MeshFootprint ground = footprint_of(gridded_plane(20.0f, 200), glm::vec3(0.0f));
  EXPECT_EQ(ground.raster_triangles, 2u);
  EXPECT_TRUE(points::price_mesh(ground, views_from_above(128, 1024), costs).raster());
  // Points pay once per triangle and then per view: with one view even the
  // dense sphere is cheaper rasterized.
  EXPECT_TRUE(points::price_mesh(footprint_of(small, glm::vec3(0.0f, 0.5f, 0.0f)), views_from_above(1, 1024), costs)
                  .raster());
}

// A scaled or rotated draw is priced in the world: the area the light sees
// follows the model matrix.
TEST(RasterOrPoints, TheModelMatrixScalesAndTurnsTheSeenArea) {
  const points::HybridViews views = views_from_above(8, 512);
  points::MeshFootprint f = footprint_of(make_plane(1.0f), glm::vec3(0.0f));
  const double flat = points::price_mesh(f, views, points::HybridCosts{}).texels;
  f.model = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 3.0f));
  EXPECT_NEAR(points::price_mesh(f, views, points::HybridCosts{}).texels, 6.0 * flat, 1e-6 * flat);
  f.model = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f));  // edge-on
  EXPECT_LT(points::price_mesh(f, views, points::HybridCosts{}).texels, 1e-3 * flat);
}

// A gridded ground (the model rasterizes its outline) under a dense sphere
// (points), 64 views at 256^2 (with fewer, the sphere's 75 k outline
// triangles rasterize for less than its 100 k triangles' generation).
std::shared_ptr<const scene::Asset> ground_and_sphere() {
  MeshData sphere = make_sphere(224, 224);
  for (Vertex& v : sphere.vertices) v.position *= 0.5f;
  SceneBuilder b;
  b.primitive(primitive_of(gridded_plane(4.0f, 64), glm::vec3(0.0f)))
      .primitive(primitive_of(sphere, glm::vec3(0.0f, 0.6f, 0.0f)))
      .light(glm::vec3(0.3f, 3.0f, 0.2f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
  return b.build();
}

class VirHybridTest : public GpuTest {
 protected:
  struct Frame {
    std::vector<float> maps;
    HybridPlan plan;
    std::vector<float> visibility;
  };
  Frame render(ShadowTechnique technique, bool hybrid, bool outlines = false, bool broken = false,
               bool cache_points = false, bool raster_depth_maps = true, float depth_coverage = 0.0f,
               uint64_t max_vertex_binding_bytes = 0) {
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    options.scene_asset = asset_;
    ShadowSettings s;
    s.technique = technique;
    s.views = 64;
    s.resolution = 256;
    s.mvr_outlines = outlines;
    // MVR's maps without its raster bias (the slope term pushes the sphere's
    // steep rim by more than 1e-3), to compare depths as drawn.
    s.raster_constant_bias = 0.0f;
    s.slope_bias = 0.0f;
    s.vir.hybrid = hybrid;
    s.vir.cache_points = cache_points;  // off: made every frame, as the bench does
    // The finest outlines: at a coarse level the sphere rasterizes too
    // (outline_levels_test.cpp covers the levels).
    s.vir.outline_levels = false;
    s.vir.raster_depth_maps = raster_depth_maps;
    s.vir.raster_depth_coverage = depth_coverage;  // 0: the form asked for, however little the raster meshes cover
    s.vir.max_vertex_binding_bytes = max_vertex_binding_bytes;
    options.shadow_settings = s;
    options.captures.push_back("shadow_maps");
    options.captures.push_back("visibility");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return {};
    if (broken) test_support::hybrid_raster_meshes_draw_nothing(*loop.value());
    for (int frame = 0; frame < 3; ++frame) {
      const Status status = loop.value()->render_offscreen();
      EXPECT_TRUE(status.ok()) << status.error().message;
    }
    return {test_support::captured_floats(*loop.value(), "shadow_maps"), loop.value()->area_shadows().hybrid_plan(),
            test_support::captured_floats(*loop.value(), "visibility")};
  }
  std::shared_ptr<const scene::Asset> asset_ = ground_and_sphere();
};

// The ground rasterizes, the sphere becomes points, the choice is made once
// over three frames of still views, and the one map holds both: no texel that
// MVR (drawing the same outlines) covers is left empty, and the depths are as
// close to MVR's as the points-only maps' are (the sphere's points differ
// from MVR's texel-centre depth by up to a texel's slope on its steep rim:
// 7 % of covered texels by more than 1e-3 either way). Against MVR's own
// triangles the ground's outline could differ only in the rasterizer's
// sub-pixel snapping along its rim: printed, bounded at 0.1 % of texels.
// The broken variant, the raster meshes left out, must leave holes.
TEST_F(VirHybridTest, RasterMeshesAndPointsShareOneMap) {
  const Frame hybrid = render(ShadowTechnique::Vir, true);
  EXPECT_EQ(hybrid.plan.raster_meshes, 1u);
  EXPECT_EQ(hybrid.plan.point_meshes, 1u);
  EXPECT_EQ(hybrid.plan.raster_triangles, 2u);
  EXPECT_EQ(hybrid.plan.choices_made, 1u);
  const Frame points = render(ShadowTechnique::Vir, false);
  const Frame outline = render(ShadowTechnique::Mvr, false, true);
  const Frame triangles = render(ShadowTechnique::Mvr, false, false);
  ASSERT_EQ(hybrid.maps.size(), outline.maps.size());
  const Coverage c = compare_coverage(outline.maps, hybrid.maps, 1e-3f);
  const Coverage only_points = compare_coverage(triangles.maps, points.maps, 1e-3f);
  const Coverage raw = compare_coverage(triangles.maps, hybrid.maps, 1e-3f);
  std::printf("hybrid: %llu of %llu covered texels empty (against MVR's triangles: %llu), %llu of %llu further "
              "than 1e-3 apart (points only: %llu)\n",
              static_cast<unsigned long long>(c.holes), static_cast<unsigned long long>(c.covered),
              static_cast<unsigned long long>(raw.holes), static_cast<unsigned long long>(c.far_off),
              static_cast<unsigned long long>(c.both), static_cast<unsigned long long>(only_points.far_off));
  ASSERT_GT(c.covered, 200000u);
  EXPECT_EQ(c.holes, 0u);
  EXPECT_LE(static_cast<double>(c.far_off), static_cast<double>(only_points.far_off) + 1e-3 * static_cast<double>(c.both));
  EXPECT_LE(static_cast<double>(raw.holes), 1e-3 * static_cast<double>(raw.covered));

  const Frame broken = render(ShadowTechnique::Vir, true, false, true);
  EXPECT_GT(compare_coverage(outline.maps, broken.maps, 1e-3f).holes, c.covered / 4);
}

// A static mesh whose vertices fit no storage binding is rasterized into the
// maps whatever the hybrid setting: with the binding lowered to 150,000 bytes
// the ground (4,225 vertices, 101,400 bytes) stays points and the sphere
// (50,625 vertices) is drawn as MVR draws it. The maps keep every texel MVR's
// triangles cover, at MVR's depth but where the ground's points differ by a
// texel's slope (as many as in the all-points maps). Broken on purpose (the
// raster meshes drawing nothing), the sphere's texels show the ground below
// it, far from MVR's depth: the check can fail.
TEST_F(VirHybridTest, AMeshPastOneBindingIsRasterizedInsteadOfLost) {
  const uint64_t binding = 150000;
  const Frame lowered = render(ShadowTechnique::Vir, false, false, false, false, true, 0.0f, binding);
  EXPECT_EQ(lowered.plan.unbindable_meshes, 1u);
  EXPECT_EQ(lowered.plan.raster_meshes, 1u);
  EXPECT_EQ(lowered.plan.point_meshes, 1u);
  const Frame triangles = render(ShadowTechnique::Mvr, false, false);
  const Frame points = render(ShadowTechnique::Vir, false);
  const Coverage c = compare_coverage(triangles.maps, lowered.maps, 1e-3f);
  const Coverage only_points = compare_coverage(triangles.maps, points.maps, 1e-3f);
  const Coverage broken = compare_coverage(
      triangles.maps, render(ShadowTechnique::Vir, false, false, true, false, true, 0.0f, binding).maps, 1e-3f);
  std::printf("mesh past one binding: %llu of %llu covered texels empty, %llu further than 1e-3 from MVR (all points: "
              "%llu; broken: %llu)\n",
              static_cast<unsigned long long>(c.holes), static_cast<unsigned long long>(c.covered),
              static_cast<unsigned long long>(c.far_off), static_cast<unsigned long long>(only_points.far_off),
              static_cast<unsigned long long>(broken.far_off));
  ASSERT_GT(c.covered, 200000u);
  EXPECT_EQ(c.holes, 0u);
  EXPECT_LE(static_cast<double>(c.far_off), static_cast<double>(only_points.far_off) + 1e-3 * static_cast<double>(c.both));
  EXPECT_GT(broken.far_off, c.far_off + c.covered / 20);
}

// Where only raster meshes are drawn, the hybrid's maps are MVR's (without
// its raster bias) drawing the same outlines: the same rasterizer, the same
// depth (measured: bit for bit; tolerance 1e-6 NDC), the same coverage.
TEST_F(VirHybridTest, RasterMeshesGiveMvrsDepth) {
  SceneBuilder b;
  b.primitive(primitive_of(gridded_plane(4.0f, 64), glm::vec3(0.0f)))
      .box(glm::vec3(0.5f, 0.5f, 0.0f), glm::vec3(0.3f))
      .light(glm::vec3(0.3f, 3.0f, 0.2f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
  asset_ = b.build();
  const Frame hybrid = render(ShadowTechnique::Vir, true);
  EXPECT_EQ(hybrid.plan.point_meshes, 0u);
  const Frame outline = render(ShadowTechnique::Mvr, false, true);
  const Coverage c = compare_coverage(outline.maps, hybrid.maps, 1e-6f);
  std::printf("raster only: %llu of %llu covered texels empty, max depth difference %.3g\n",
              static_cast<unsigned long long>(c.holes), static_cast<unsigned long long>(c.covered), c.max_difference);
  ASSERT_GT(c.covered, 200000u);
  EXPECT_EQ(c.holes, 0u);
  EXPECT_EQ(c.far_off, 0u);
  uint64_t extra = 0;  // texels the hybrid covers that MVR does not
  for (size_t i = 0; i < hybrid.maps.size(); ++i) extra += std::isfinite(hybrid.maps[i]) && !(outline.maps[i] < 1.0f);
  EXPECT_EQ(extra, 0u);
}

// The raster meshes' two forms (VirSettings::raster_depth_maps): drawn into
// a depth map of their own that the resolve reads beside the points' maps,
// or into the points' maps by atomic min. The same rasterizer writes the
// same depths, so the maps (folded into one for the readback) and the
// shadows are the same bit for bit. The box rasterizes and casts a shadow
// beside the sphere's points; broken on purpose (the raster meshes left out
// of the maps), its shadow goes and the test must see it.
TEST_F(VirHybridTest, DepthMapsAndAtomicMinGiveTheSameShadows) {
  MeshData sphere = make_sphere(224, 224);
  for (Vertex& v : sphere.vertices) v.position *= 0.5f;
  SceneBuilder b;
  b.primitive(primitive_of(gridded_plane(4.0f, 64), glm::vec3(0.0f)))
      .primitive(primitive_of(sphere, glm::vec3(-0.6f, 0.6f, 0.0f)))
      .box(glm::vec3(0.8f, 0.5f, 0.0f), glm::vec3(0.3f))
      .light(glm::vec3(0.3f, 3.0f, 0.2f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
  asset_ = b.build();
  const Frame depth_maps = render(ShadowTechnique::Vir, true);
  const Frame atomic = render(ShadowTechnique::Vir, true, false, false, false, false);
  EXPECT_EQ(depth_maps.plan.raster_meshes, 2u);
  EXPECT_EQ(depth_maps.plan.point_meshes, 1u);
  EXPECT_TRUE(depth_maps.plan.depth_maps);
  EXPECT_FALSE(atomic.plan.depth_maps);
  // At the default coverage rule the ground is enough for the depth maps.
  const float rule = points::VirSettings{}.raster_depth_coverage;
  EXPECT_TRUE(render(ShadowTechnique::Vir, true, false, false, false, true, rule).plan.depth_maps);
  ASSERT_FALSE(depth_maps.visibility.empty());
  ASSERT_EQ(depth_maps.maps.size(), atomic.maps.size());
  ASSERT_EQ(depth_maps.visibility.size(), atomic.visibility.size());
  size_t maps_differ = 0, pixels_differ = 0, shadowed = 0;
  for (size_t i = 0; i < atomic.maps.size(); ++i)
    maps_differ += std::bit_cast<uint32_t>(atomic.maps[i]) != std::bit_cast<uint32_t>(depth_maps.maps[i]);
  for (size_t i = 0; i < atomic.visibility.size(); ++i) {
    pixels_differ += atomic.visibility[i] != depth_maps.visibility[i];
    shadowed += atomic.visibility[i] < 0.99f;
  }
  EXPECT_EQ(maps_differ, 0u);
  EXPECT_EQ(pixels_differ, 0u);
  ASSERT_GT(shadowed, atomic.visibility.size() / 50);  // the shadows are in the image

  const Frame broken = render(ShadowTechnique::Vir, true, false, true);
  size_t lost = 0;  // pixels the raster meshes shadow that the broken maps light
  for (size_t i = 0; i < atomic.visibility.size(); ++i) lost += broken.visibility[i] > atomic.visibility[i] + 0.1f;
  std::printf("raster depth maps: %zu pixels in shadow, %zu lit without the raster meshes\n", shadowed, lost);
  EXPECT_GT(lost, shadowed / 10);
}

// The resolve reads the raster depth maps only inside HybridPlan::raster_rect,
// the raster meshes' bounds projected into every view. With no ground, a
// box (raster) over a sphere (points) covers a small part of the maps, and
// the shadow it casts on the sphere must be the atomic form's bit for bit.
TEST_F(VirHybridTest, TheRasterMapsAreReadOnlyWhereARasterMeshMayBe) {
  MeshData sphere = make_sphere(224, 224);
  for (Vertex& v : sphere.vertices) v.position *= 0.5f;
  SceneBuilder b;
  b.primitive(primitive_of(sphere, glm::vec3(0.0f, 0.6f, 0.0f)))
      .box(glm::vec3(0.1f, 1.5f, 0.0f), glm::vec3(0.15f))
      .light(glm::vec3(0.3f, 3.0f, 0.2f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 3.0f, 3.0f), glm::vec3(0.0f, 0.6f, 0.0f));
  asset_ = b.build();
  const Frame depth_maps = render(ShadowTechnique::Vir, true);
  const Frame atomic = render(ShadowTechnique::Vir, true, false, false, false, false);
  ASSERT_EQ(depth_maps.plan.raster_meshes, 1u);
  ASSERT_EQ(depth_maps.plan.point_meshes, 1u);
  // The box covers about a tenth of each view by the model's estimate: a rule
  // asking for half of the map's texels draws it by atomic min.
  EXPECT_TRUE(depth_maps.plan.depth_maps);
  EXPECT_FALSE(render(ShadowTechnique::Vir, true, false, false, false, true, 0.5f).plan.depth_maps);
  const glm::vec4 rect = depth_maps.plan.raster_rect;
  const float area = std::max(rect.z - rect.x, 0.0f) * std::max(rect.w - rect.y, 0.0f);
  std::printf("raster rect (%.3f, %.3f) to (%.3f, %.3f): %.1f %% of the maps\n", rect.x, rect.y, rect.z, rect.w,
              100.0f * area);
  EXPECT_GT(area, 0.0f);
  EXPECT_LT(area, 0.5f);
  // Every texel a raster mesh covers lies inside the rectangle: where the
  // atomic form's maps are nearer than those with the raster meshes left out
  // (broken on purpose: only the sphere's points), the box is.
  const Frame broken = render(ShadowTechnique::Vir, true, false, true);
  const size_t texels = 256 * 256;
  ASSERT_EQ(atomic.maps.size(), 64 * texels);
  ASSERT_EQ(broken.maps.size(), atomic.maps.size());
  size_t box_texels = 0, outside = 0;
  for (size_t i = 0; i < atomic.maps.size(); ++i) {
    if (!(atomic.maps[i] < broken.maps[i])) continue;
    ++box_texels;
    const glm::vec2 uv((static_cast<float>(i % 256) + 0.5f) / 256.0f, (static_cast<float>(i % texels / 256) + 0.5f) / 256.0f);
    outside += uv.x < rect.x || uv.y < rect.y || uv.x > rect.z || uv.y > rect.w;
  }
  EXPECT_GT(box_texels, 64u * 100u);
  EXPECT_EQ(outside, 0u);
  size_t pixels_differ = 0, shadowed = 0;
  for (size_t i = 0; i < atomic.visibility.size(); ++i) {
    pixels_differ += atomic.visibility[i] != depth_maps.visibility[i];
    shadowed += atomic.visibility[i] < 0.99f;
  }
  EXPECT_EQ(pixels_differ, 0u);
  // Broken, the box casts no shadow: the test sees its shadow go.
  size_t lost = 0;
  for (size_t i = 0; i < atomic.visibility.size(); ++i) lost += broken.visibility[i] > atomic.visibility[i] + 0.1f;
  std::printf("box over sphere: %zu pixels in shadow, %zu lit without the box\n", shadowed, lost);
  EXPECT_GT(lost, 50u);
}

// With the static maps kept (the engine's default, the demo's), static
// meshes stay points: their maps are splatted once and copied each frame.
TEST_F(VirHybridTest, KeptStaticMapsKeepStaticMeshesPoints) {
  const Frame kept = render(ShadowTechnique::Vir, true, false, false, true);
  EXPECT_EQ(kept.plan.raster_meshes, 0u);
  EXPECT_EQ(kept.plan.point_meshes, 2u);
}

// With the hybrid off every mesh is points (the plan says so) and nothing
// is rasterized into the maps.
TEST_F(VirHybridTest, OffMeansEveryMeshIsPoints) {
  const Frame points = render(ShadowTechnique::Vir, false);
  EXPECT_EQ(points.plan.raster_meshes, 0u);
  EXPECT_EQ(points.plan.point_meshes, 2u);
  EXPECT_EQ(points.plan.raster_triangles, 0u);
}

}  // namespace
}  // namespace penumbra::render
