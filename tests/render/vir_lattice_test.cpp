// VIR's light-plane lattice (shaders/points/vir_lattice.glsl) on lavapipe,
// under validation: a floor of small triangles, sized just below, at and just
// above the old per-triangle grids' sub-pixel threshold, with texels swept
// +-10 %: the maps stay watertight against MVR's, the points stay in
// proportion to the covered texels (no cliff), and with conservative sampling
// off the owners alone partition the floor (each lattice sample once).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <cstring>
#include <set>
#include <tuple>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "gpu/testing/gpu_test_fixture.h"
#include "lights/light_view.h"
#include "frame/frame_loop.h"
#include "scene_builder.h"
#include "vir_coverage.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

using scene_building::kDown;
using scene_building::SceneBuilder;
using vir_testing::compare_coverage;
using vir_testing::Coverage;

constexpr uint32_t kViews = 8;
constexpr float kHalf = 2.0f;  // the floor is 4 m square

std::shared_ptr<const scene::Asset> floor_of(uint32_t cells) {
  SceneBuilder b;
  b.grid(kHalf, cells).light(glm::vec3(0.3f, 3.0f, 0.2f), kDown, 1.0f, 1.0f).camera(glm::vec3(0.0f, 4.0f, 5.0f), glm::vec3(0.0f));
  return b.build();
}

class VirLatticeTest : public GpuTest {
 protected:
  struct Frame {
    std::vector<float> maps;
    std::vector<glm::uvec4> points;
  };
  Frame render(std::shared_ptr<const scene::Asset> asset, uint32_t resolution, ShadowTechnique technique,
               bool lattice = true, bool conservative = true) {
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    options.scene_asset = std::move(asset);
    ShadowSettings s;
    s.technique = technique;
    s.views = kViews;
    s.resolution = resolution;
    s.vir.lattice = lattice;
    s.vir.conservative = conservative;
    options.shadow_settings = s;
    options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return {};
    // Twice: a first frame may overflow the candidates (reported), and the
    // set is made again with room, as in the demo and the bench.
    for (int frame = 0; frame < 2; ++frame) {
      const Status status = loop.value()->render_offscreen();
      EXPECT_TRUE(status.ok()) << status.error().message;
    }
    Frame f{test_support::captured_floats(*loop.value(), "shadow_maps"), {}};
    if (technique == ShadowTechnique::Vir) {
      EXPECT_EQ(loop.value()->point_stats().static_set.overflow(), 0u);
      f.points = test_support::static_points(loop.value()->area_shadows().vir());
    }
    return f;
  }
  static float spacing_of(const glm::uvec4& point) { return glm::unpackHalf2x16(point.w & 0xFFFFu).x; }
};

// Points per covered texel (points x views / MVR's covered texels): the
// ideal lattice at density 1.5 gives 2.25, the ladder of 2^(1/16) steps up to
// 9 % more, points outside some views a little. Measured on lavapipe:
// 2.42-2.52 with 0 holes in every case; bound 2.7. The triangles' own grids
// (lattice off) gave 2.5-10.6 on the same floors, jumping by 4x where the
// triangles pass one sample, with up to 15,315 holes (printed, not asserted).
TEST_F(VirLatticeTest, PointsFollowCoverageAcrossTheOldThresholdWithoutHoles) {
  // The lattice spacing the views ask for (the same for any tessellation of
  // the floor: the views are fitted to it).
  const Frame probe = render(floor_of(16), 256, ShadowTechnique::Vir);
  ASSERT_FALSE(probe.points.empty());
  const float h = spacing_of(probe.points.front());
  ASSERT_GT(h, 0.0f);
  std::map<uint32_t, std::vector<size_t>> points_at;  // resolution -> the lattice's points per tessellation
  for (float samples_per_triangle : {0.7f, 1.065f, 1.4f}) {
    // A cell is two triangles: cell side = sqrt(2 * samples) * h.
    const auto cells = static_cast<uint32_t>(std::lround(2.0f * kHalf / (std::sqrt(2.0f * samples_per_triangle) * h)));
    const auto asset = floor_of(cells);
    for (uint32_t resolution : {232u, 256u, 282u}) {
      const Frame mvr = render(asset, resolution, ShadowTechnique::Mvr);
      const Frame lattice = render(asset, resolution, ShadowTechnique::Vir);
      const Frame grids = render(asset, resolution, ShadowTechnique::Vir, false);
      const Coverage c = compare_coverage(mvr.maps, lattice.maps, 1e-3f);
      const Coverage old = compare_coverage(mvr.maps, grids.maps, 1e-3f);
      ASSERT_GT(c.covered, 50000u);
      const double per_texel = static_cast<double>(lattice.points.size()) * kViews / static_cast<double>(c.covered);
      const double old_per_texel = static_cast<double>(grids.points.size()) * kViews / static_cast<double>(c.covered);
      std::printf("%.3f samples/triangle at 256^2 (%u cells), R %u: lattice %zu points (%.2f per covered texel, %llu "
                  "holes), own grids %zu (%.2f, %llu holes)\n",
                  samples_per_triangle, cells, resolution, lattice.points.size(), per_texel,
                  static_cast<unsigned long long>(c.holes), grids.points.size(), old_per_texel,
                  static_cast<unsigned long long>(old.holes));
      EXPECT_EQ(c.holes, 0u) << samples_per_triangle << " samples, R " << resolution;
      EXPECT_LE(per_texel, 2.7) << samples_per_triangle << " samples, R " << resolution;
      points_at[resolution].push_back(lattice.points.size());
      EXPECT_LE(static_cast<double>(c.far_off), 0.02 * static_cast<double>(c.both));
    }
  }
  // No cliff: the same floor, tessellated below, at and above one sample a
  // triangle, takes the same points within 1 % (measured: 0.1 %).
  for (const auto& [resolution, counts] : points_at) {
    const auto [least, most] = std::minmax_element(counts.begin(), counts.end());
    EXPECT_LE(static_cast<double>(*most), 1.01 * static_cast<double>(*least)) << "R " << resolution;
  }
}

// With conservative sampling off only owned samples become points: every
// lattice sample of the floor exactly once (no position twice, and as many
// as the floor's area holds, within its rim), so the ownership rule neither
// doubles nor drops the samples on shared edges and vertices. The broken
// variant, the floor's triangles doubled (each sample owned twice), fails
// the uniqueness count.
TEST_F(VirLatticeTest, OwnersPartitionTheFloor) {
  const Frame probe = render(floor_of(16), 256, ShadowTechnique::Vir);
  ASSERT_FALSE(probe.points.empty());
  const float h = spacing_of(probe.points.front());
  const auto cells = static_cast<uint32_t>(std::lround(2.0f * kHalf / (std::sqrt(2.0f * 1.065f) * h)));
  // Lattice indices relative to the first point, along the light's axes.
  const lights::ViewAxes axes = lights::light_view_axes(kDown * glm::vec3(0.0f, 0.0f, -1.0f));
  auto count_unique = [&](const std::vector<glm::uvec4>& points) {
    std::set<std::tuple<long, long>> seen;
    if (points.empty()) return size_t{0};
    const glm::vec3 first = glm::uintBitsToFloat(glm::uvec3(points.front()));
    for (const glm::uvec4& p : points) {
      const glm::vec3 d = glm::uintBitsToFloat(glm::uvec3(p)) - first;
      seen.emplace(std::lround(glm::dot(d, axes.right) / h), std::lround(glm::dot(d, axes.up) / h));
    }
    return seen.size();
  };
  const Frame owned = render(floor_of(cells), 256, ShadowTechnique::Vir, true, false);
  const double expected = (2.0 * kHalf / h) * (2.0 * kHalf / h);
  const double rim = 4.0 * (2.0 * kHalf / h) + 4.0;
  std::printf("%u cells: %zu points, %zu distinct lattice samples, %.0f expected (+-%.0f)\n", cells,
              owned.points.size(), count_unique(owned.points), expected, rim);
  EXPECT_EQ(count_unique(owned.points), owned.points.size()) << "a sample owned twice";
  EXPECT_NEAR(static_cast<double>(owned.points.size()), expected, rim) << "samples dropped or doubled";

  auto doubled = std::make_shared<scene::Asset>(*floor_of(cells));
  scene::Primitive& floor = doubled->meshes.at(0).primitives.at(0);
  const std::vector<uint32_t> once = floor.indices;
  floor.indices.insert(floor.indices.end(), once.begin(), once.end());
  const Frame twice = render(doubled, 256, ShadowTechnique::Vir, true, false);
  EXPECT_LT(count_unique(twice.points), twice.points.size() * 3 / 4) << "the check sees doubled owners";
}

}  // namespace
}  // namespace penumbra::render
