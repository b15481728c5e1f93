#include "lights/poisson_disk.h"

#include <gtest/gtest.h>

#include <cmath>

namespace penumbra::lights {
namespace {

TEST(PoissonDisk, CountInsideTheDiskAndWellSpread) {
  for (uint32_t count : {1u, 2u, 8u, 16u, 32u, 64u, 128u}) {
    const std::vector<glm::vec2> points = poisson_disk(count, 11);
    ASSERT_EQ(points.size(), count);
    for (const glm::vec2& p : points) EXPECT_LE(glm::length(p), 1.0f + 1e-6f);
    if (count > 1) {
      EXPECT_GT(min_pairwise_distance(points), 0.5f / std::sqrt(static_cast<float>(count))) << count;
    }
  }
}

TEST(PoissonDisk, DeterministicPerSeed) {
  EXPECT_EQ(poisson_disk(32, 3), poisson_disk(32, 3));
  EXPECT_NE(poisson_disk(32, 3), poisson_disk(32, 4));
}

TEST(PoissonDisk, MinPairwiseDistance) {
  const std::vector<glm::vec2> points{{0.0f, 0.0f}, {0.5f, 0.0f}, {0.0f, 0.2f}};
  EXPECT_FLOAT_EQ(min_pairwise_distance(points), 0.2f);
  EXPECT_TRUE(std::isinf(min_pairwise_distance(std::vector<glm::vec2>{{0.0f, 0.0f}})));
}

TEST(PcssSettings, DefaultsAreSixteenAndSixteen) {
  const PcssSettings settings;
  EXPECT_EQ(settings.blocker_samples, 16u);
  EXPECT_EQ(settings.filter_samples, 16u);
}

}  // namespace
}  // namespace penumbra::lights
