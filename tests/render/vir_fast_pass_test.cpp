// VIR generation's fast pass (shaders/points/vir_generate.comp) on lavapipe,
// under validation: it samples the small, wholly visible triangles itself and
// defers the rest to the general path (vir_generate_full.comp). The points
// must be the very points the general path alone makes, and the fast pass
// must actually take most of a dense scene (else it is a no-op that the
// equality alone would not catch).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gpu/testing/gpu_test_fixture.h"
#include "frame/frame_loop.h"
#include "render/mesh_shapes.h"
#include "scene_builder.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

using scene_building::kDown;
using scene_building::primitive_of;
using scene_building::SceneBuilder;

// Every kind of triangle the passes tell apart: a finely gridded floor facing
// the light (small lattice triangles), a dense sphere (small ones on both
// sides of the lattice's slope limit, its rim steep), a wall of two big
// triangles (a grid of their own), a quad through the light's plane (clipped
// at the near plane) and one above it (no view sees it).
std::shared_ptr<const scene::Asset> mixed_scene() {
  MeshData sphere = make_sphere(96, 192);
  for (Vertex& v : sphere.vertices) v.position *= 0.5f;
  SceneBuilder b;
  b.grid(2.0f, 160)
      .primitive(primitive_of(sphere, glm::vec3(-0.6f, 0.6f, 0.3f)))
      .quad(glm::vec3(1.0f, 0.6f, -0.5f), glm::vec3(0.6f, 0.0f, 0.0f), glm::vec3(0.0f, 0.6f, 0.0f))
      .quad(glm::vec3(1.2f, 3.0f, 1.0f), glm::vec3(0.3f, 0.0f, 0.0f), glm::vec3(0.0f, 0.5f, 0.0f))
      .quad(glm::vec3(-1.5f, 3.6f, -1.5f), glm::vec3(0.0f, 0.0f, 0.3f), glm::vec3(0.3f, 0.0f, 0.0f))
      .light(glm::vec3(0.3f, 3.0f, 0.2f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
  return b.build();
}

// A heightfield with relief under the light: its triangles face the light
// (the lattice) with slopes up to about 1.6, and at these resolutions most
// are one to a few samples big, which the fast pass samples too.
std::shared_ptr<const scene::Asset> relief_scene() {
  constexpr uint32_t kCells = 128;
  constexpr float kHalf = 1.5f;
  scene::Primitive p;
  for (uint32_t j = 0; j <= kCells; ++j)
    for (uint32_t i = 0; i <= kCells; ++i) {
      const float x = -kHalf + 2.0f * kHalf * static_cast<float>(i) / kCells;
      const float z = kHalf - 2.0f * kHalf * static_cast<float>(j) / kCells;
      p.positions.emplace_back(x, 0.04f * std::sin(23.0f * x) * std::cos(17.0f * z) + 0.1f * std::sin(3.0f * z), z);
      p.normals.emplace_back(0.0f, 1.0f, 0.0f);  // the splat's footprint only; the rate uses the geometry
    }
  for (uint32_t j = 0; j < kCells; ++j)
    for (uint32_t i = 0; i < kCells; ++i) {
      const uint32_t a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 2, d = a + kCells + 1;
      for (uint32_t k : {a, b, c, a, c, d}) p.indices.push_back(k);
    }
  SceneBuilder builder;
  builder.primitive(std::move(p))
      .light(glm::vec3(0.2f, 3.0f, -0.1f), kDown, 1.0f, 0.8f)
      .camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
  return builder.build();
}

class VirFastPassTest : public GpuTest {
 protected:
  struct Frame {
    std::vector<float> maps;
    std::vector<glm::uvec4> points;
    points::PointSetStats stats;  // of the last frame
    points::PointSetStats first;  // of the first
    std::string plan;             // of the first frame (which generates the static set)
  };
  Frame render(bool fast_pass, uint32_t resolution, const points::InitialCapacities& initial = {}, int frames = 3) {
    return render(asset_, fast_pass, resolution, initial, frames);
  }
  Frame render(const std::shared_ptr<const scene::Asset>& asset, bool fast_pass, uint32_t resolution,
               const points::InitialCapacities& initial = {}, int frames = 3) {
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    options.scene_asset = asset;
    ShadowSettings s;
    s.technique = ShadowTechnique::Vir;
    s.views = 8;
    s.resolution = resolution;
    s.vir.fast_pass = fast_pass;
    s.vir.generation_passes = generation_passes_;
    s.vir.initial_capacities = initial;
    options.shadow_settings = s;
    options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return {};
    // Three frames: a first frame may overflow (reported) and the set is made again with room.
    points::PointSetStats first;
    std::string first_plan;
    for (int frame = 0; frame < frames; ++frame) {
      const Status status = loop.value()->render_offscreen();
      EXPECT_TRUE(status.ok()) << status.error().message;
      if (frame == 0) first = loop.value()->point_stats().static_set;
      if (frame == 0) first_plan = loop.value()->plan_text();
    }
    Frame f{test_support::captured_floats(*loop.value(), "shadow_maps"), test_support::static_points(loop.value()->area_shadows().vir()),
            loop.value()->point_stats().static_set, first, first_plan};
    EXPECT_EQ(f.stats.overflow(), 0u);
    // The buffer's order is the order of the appends' atomics: sort to compare sets.
    std::sort(f.points.begin(), f.points.end(), [](const glm::uvec4& a, const glm::uvec4& b) {
      return std::tie(a.x, a.y, a.z, a.w) < std::tie(b.x, b.y, b.z, b.w);
    });
    return f;
  }
  std::shared_ptr<const scene::Asset> asset_ = mixed_scene();
  bool generation_passes_ = true;  // VirSettings::generation_passes
};

// The same points, bit for bit, and so the same maps; the same counts of
// triangles by class, behind the views and degenerate. Measured: the fast
// pass takes all but 384 of the 88,070 triangles at 256^2 and 384^2 (the
// deferred: the wall, the clipped quad, the sphere's rim triangles that want
// a grid of their own, lattice triangles touching more than 4 x 4 samples).
// Broken on purpose (the fast pass's spacing 1e-4 finer), it fails.
TEST_F(VirFastPassTest, FastPassMakesTheGeneralPathsPoints) {
  for (uint32_t resolution : {256u, 384u}) {
    const Frame fast = render(true, resolution);
    const Frame general = render(false, resolution);
    ASSERT_FALSE(general.points.empty());
    const points::PointSetStats& f = fast.stats;
    const points::PointSetStats& g = general.stats;
    std::printf("R %u: %llu triangles, %llu deferred (general path alone: %llu), %zu points, %llu behind\n",
                resolution, static_cast<unsigned long long>(f.triangles), static_cast<unsigned long long>(f.deferred),
                static_cast<unsigned long long>(g.deferred), fast.points.size(),
                static_cast<unsigned long long>(f.behind));
    EXPECT_EQ(g.deferred, g.triangles) << "fast_pass off defers every triangle";
    EXPECT_LT(f.deferred, f.triangles / 10) << "the fast pass must take most of a dense scene";
    EXPECT_GE(f.deferred, 3u) << "the wall and the clipped quad take the general path";
    EXPECT_EQ(f.triangles, g.triangles);
    EXPECT_EQ(f.sub_pixel, g.sub_pixel);
    EXPECT_EQ(f.peri_pixel, g.peri_pixel);
    EXPECT_EQ(f.supra_pixel, g.supra_pixel);
    EXPECT_EQ(f.behind, g.behind);
    EXPECT_GE(f.behind, 2u) << "the quad above the light";
    EXPECT_EQ(f.degenerate, g.degenerate);
    EXPECT_EQ(f.culled.at(0), g.culled.at(0));
    EXPECT_TRUE(fast.points == general.points) << resolution << ": " << fast.points.size() << " against "
                                               << general.points.size() << " points";
    EXPECT_TRUE(fast.maps == general.maps);
  }
}

// Splitting, tiling and culling as passes of their own (the graph's
// barriers between them) or inside the generation pass: the same points
// and maps bit for bit, and the same counts of culled points.
TEST_F(VirFastPassTest, GenerationPassesMakeThePointsOfOnePass) {
  const Frame passes = render(true, 256);
  generation_passes_ = false;
  const Frame one = render(true, 256);
  ASSERT_FALSE(passes.points.empty());
  EXPECT_NE(passes.plan.find("] vir_cull_static (declared"), std::string::npos) << passes.plan;
  EXPECT_NE(passes.plan.find("] vir_tiles_static (declared"), std::string::npos) << passes.plan;
  EXPECT_EQ(one.plan.find("vir_cull_static"), std::string::npos) << one.plan;
  EXPECT_TRUE(passes.points == one.points) << passes.points.size() << " against " << one.points.size();
  EXPECT_TRUE(passes.maps == one.maps);
  EXPECT_EQ(passes.stats.culled.at(0), one.stats.culled.at(0));
  EXPECT_GT(passes.stats.culled.at(0), 0u) << "culling must have had something to do";
}

// Lattice triangles over a sample (a heightfield's cells of one to a few
// samples, "peri-pixel"): the fast pass samples them too, with the general
// path's points. Measured: at 192^2 and 320^2 it defers 0 and 12 of 32,768
// triangles, of which 14,263 and 31,890 are over a sample; with the fast
// pass limited to triangles under a sample it deferred every one of those.
TEST_F(VirFastPassTest, FastPassSamplesLatticeTrianglesOverASample) {
  const std::shared_ptr<const scene::Asset> terrain = relief_scene();
  for (uint32_t resolution : {96u, 144u}) {
    const Frame fast = render(terrain, true, resolution);
    const Frame general = render(terrain, false, resolution);
    ASSERT_FALSE(general.points.empty());
    const points::PointSetStats& f = fast.stats;
    std::printf("R %u: %llu triangles, %llu deferred, %llu over a sample, %zu points\n", resolution,
                static_cast<unsigned long long>(f.triangles), static_cast<unsigned long long>(f.deferred),
                static_cast<unsigned long long>(f.peri_pixel + f.supra_pixel), fast.points.size());
    EXPECT_GT(f.peri_pixel, f.triangles / 3) << "most of the terrain's triangles are over a sample";
    EXPECT_LT(f.deferred, f.triangles / 20) << "and the fast pass takes them";
    EXPECT_EQ(f.peri_pixel, general.stats.peri_pixel);
    EXPECT_EQ(f.sub_pixel, general.stats.sub_pixel);
    EXPECT_EQ(f.culled.at(0), general.stats.culled.at(0));
    EXPECT_TRUE(fast.points == general.points) << resolution << ": " << fast.points.size() << " against "
                                               << general.points.size() << " points";
    EXPECT_TRUE(fast.maps == general.maps);
  }
}

// Every working buffer's growth path, forced (VirSettings::initial_capacities):
// started at a few items, the first frame asks for more than there is room
// for and says so; the set is made again with what was asked, and the third
// frame makes the very points and maps of a run that never overflowed.
// (Split parts that find their queue full are sampled whole: more points in
// the first frame, the same ones after.)
TEST_F(VirFastPassTest, EveryWorkingBufferGrowsFromAForcedSmallStart) {
  using Stats = points::PointSetStats;
  const Frame reference = render(true, 256);
  struct Case {
    const char* name;
    points::InitialCapacities initial;
    uint64_t Stats::*asked;
    uint64_t Stats::*capacity;
  };
  const Case cases[] = {
      {"candidates", {.candidates = 16}, &Stats::candidates, &Stats::candidate_capacity},
      {"records", {.records = 2}, &Stats::records, &Stats::record_capacity},
      {"tiles", {.tiles = 2}, &Stats::tiles, &Stats::tile_capacity},
      {"split parts", {.pieces = 1}, &Stats::pieces, &Stats::piece_capacity},
      {"deferred triangles", {.deferred = 4}, &Stats::deferred, &Stats::deferred_capacity},
  };
  for (const Case& c : cases) {
    const Frame grown = render(true, 256, c.initial, 8);
    std::printf("%s: first frame asked %llu of %llu; then %llu of %llu\n", c.name,
                static_cast<unsigned long long>(grown.first.*c.asked),
                static_cast<unsigned long long>(grown.first.*c.capacity),
                static_cast<unsigned long long>(grown.stats.*c.asked),
                static_cast<unsigned long long>(grown.stats.*c.capacity));
    EXPECT_GT(grown.first.*c.asked, grown.first.*c.capacity) << c.name << ": the forced start must overflow";
    EXPECT_LE(grown.stats.*c.asked, grown.stats.*c.capacity) << c.name;
    EXPECT_GT(grown.stats.generations, 1u) << c.name << ": made again after the overflow";
    EXPECT_TRUE(grown.points == reference.points) << c.name << ": " << grown.points.size() << " against "
                                                  << reference.points.size() << " points";
    EXPECT_TRUE(grown.maps == reference.maps) << c.name;
  }
}

}  // namespace
}  // namespace penumbra::render
