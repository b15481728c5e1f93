// Same inputs, same bits: across repeated runs and across thread counts
// (each pixel's random stream depends on the seed and pixel index only).
#include <gtest/gtest.h>

#include <cstring>

#include "groundtruth/visibility.h"
#include "scenes.h"

namespace penumbra::groundtruth {
namespace {

using namespace test_scenes;

bool bit_identical(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(Determinism, RepeatedRunsAreBitIdentical) {
  const auto scene = make_scene(true);
  const Camera camera = down_camera(40, 30);
  const GroundTruth a = render_converged(*scene, camera, area_light(), {8, 11, 0});
  const GroundTruth b = render_converged(*scene, camera, area_light(), {8, 11, 0});
  EXPECT_TRUE(bit_identical(a.image.visibility, b.image.visibility));
  EXPECT_EQ(a.image.receiver_mask, b.image.receiver_mask);
  EXPECT_EQ(a.noise.half_vs_half_rmse, b.noise.half_vs_half_rmse);
}

TEST(Determinism, ThreadCountDoesNotChangeResults) {
  const auto scene = make_scene(true);
  const Camera camera = down_camera(40, 30);
  const GroundTruth one = render_converged(*scene, camera, area_light(), {8, 11, 1});
  const GroundTruth three = render_converged(*scene, camera, area_light(), {8, 11, 3});
  const GroundTruth many = render_converged(*scene, camera, area_light(), {8, 11, 64});
  EXPECT_TRUE(bit_identical(one.image.visibility, three.image.visibility));
  EXPECT_TRUE(bit_identical(one.image.visibility, many.image.visibility));
  EXPECT_EQ(one.noise.half_vs_half_rmse, three.noise.half_vs_half_rmse);
  EXPECT_EQ(one.noise.half_vs_half_rmse, many.noise.half_vs_half_rmse);
  const glm::vec3 samples[] = {{0.2f, kLightHeight, 0.0f}, {-0.3f, kLightHeight, 0.1f}};
  EXPECT_TRUE(bit_identical(render_matched(*scene, camera, samples, 1).image.visibility,
                            render_matched(*scene, camera, samples, 4).image.visibility));
}

TEST(Determinism, TheSeedChangesTheSamples) {
  // Guards the two tests above against a generator that ignores its inputs.
  const auto scene = make_scene(true);
  const Camera camera = down_camera(40, 30);
  const GroundTruth a = render_converged(*scene, camera, area_light(), {8, 1, 0});
  const GroundTruth b = render_converged(*scene, camera, area_light(), {8, 2, 0});
  EXPECT_FALSE(bit_identical(a.image.visibility, b.image.visibility));
}

}  // namespace
}  // namespace penumbra::groundtruth
