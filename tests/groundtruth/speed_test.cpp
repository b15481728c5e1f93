// Throughput of converged mode on the test scene at the default grid size.
// Disabled by default (tens of seconds on a small machine); run with
//   groundtruth_tests --gtest_also_run_disabled_tests --gtest_filter='*Speed*'
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "groundtruth/visibility.h"
#include "scenes.h"

namespace penumbra::groundtruth {
namespace {

using namespace test_scenes;

TEST(ConvergedSpeed, DISABLED_Grid480x270With16x16Strata) {
  const auto scene = make_scene(true);
  const GroundTruth gt = render_converged(*scene, down_camera(480, 270), area_light(), {16, 0, 0});
  std::printf("480x270, N=16: %llu shadow rays in %.2f s = %.2f Mrays/s (noise floor %.5f)\n",
              static_cast<unsigned long long>(gt.stats.shadow_rays), gt.stats.seconds,
              gt.stats.shadow_rays_per_second() / 1e6, gt.noise.full_estimate_error);
  EXPECT_GT(gt.stats.shadow_rays, 0u);
}

// A busier occluder: a 100 x 100 checkerboard of small squares over the
// visible ground (10000 triangles), so traversal, not ray setup, dominates.
TEST(ConvergedSpeed, DISABLED_Grid480x270With16x16StrataManySmallOccluders) {
  auto scene = std::make_unique<EmbreeScene>();
  const Mesh g = ground();
  scene->add_mesh(g.positions, g.indices);
  Mesh tiles;
  const float cell = 4.0f / 100.0f;
  for (uint32_t j = 0; j < 100; ++j)
    for (uint32_t i = 0; i < 100; ++i) {
      if ((i + j) % 2) continue;
      const float x0 = -2.0f + static_cast<float>(i) * cell, z0 = -2.0f + static_cast<float>(j) * cell;
      const Mesh q = horizontal_quad(x0, x0 + cell, z0, z0 + cell, kOccluderHeight);
      const auto base = static_cast<uint32_t>(tiles.positions.size());
      tiles.positions.insert(tiles.positions.end(), q.positions.begin(), q.positions.end());
      for (uint32_t index : q.indices) tiles.indices.push_back(base + index);
    }
  scene->add_mesh(tiles.positions, tiles.indices);
  scene->commit();
  const GroundTruth gt = render_converged(*scene, down_camera(480, 270), area_light(), {16, 0, 0});
  std::printf("480x270, N=16, %zu occluder triangles: %llu shadow rays in %.2f s = %.2f Mrays/s (noise floor %.5f)\n",
              tiles.indices.size() / 3, static_cast<unsigned long long>(gt.stats.shadow_rays), gt.stats.seconds,
              gt.stats.shadow_rays_per_second() / 1e6, gt.noise.full_estimate_error);
  EXPECT_GT(gt.stats.shadow_rays, 0u);
}

}  // namespace
}  // namespace penumbra::groundtruth
