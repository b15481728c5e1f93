#include "lights/area_light.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "support/assert_capture.h"

namespace penumbra::lights {
namespace {

constexpr uint32_t kViewCounts[] = {1, 2, 3, 7, 8, 24, 32, 64, 96, 128, 256};

// A tilted 2 x 0.5 light, so the tests do not rely on an axis-aligned frame.
AreaLightShape tilted_light() {
  AreaLightShape shape;
  shape.center = {1.0f, 4.0f, -2.0f};
  shape.orientation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  shape.width = 2.0f;
  shape.height = 0.5f;
  return shape;
}

// A world sample back in the light's [0,1]^2 and its distance off the plane.
glm::dvec2 to_unit(const AreaLightShape& shape, glm::vec3 p, double* off_plane = nullptr) {
  const glm::vec3 d = p - shape.center;
  if (off_plane) *off_plane = std::abs(glm::dot(d, shape.normal()));
  return {glm::dot(d, shape.axis_u()) / shape.width + 0.5, glm::dot(d, shape.axis_v()) / shape.height + 0.5};
}

std::vector<int> stratum_histogram(const StratumGrid& grid, const std::vector<glm::dvec2>& unit) {
  std::vector<int> histogram(grid.stratum_count(), 0);
  for (const glm::dvec2& p : unit) ++histogram[grid.stratum_of(p)];
  return histogram;
}

TEST(AreaLightShape, FrameFollowsTheGltfConvention) {
  const AreaLightShape shape;  // identity orientation
  EXPECT_EQ(shape.axis_u(), glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(shape.axis_v(), glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(shape.normal(), glm::vec3(0.0f, 0.0f, -1.0f));
}

TEST(StratumGrid, RowsFollowTheAspectRatioAndCountsAreEven) {
  const StratumGrid square = stratum_grid(1.0f, 1.0f, 64);
  EXPECT_EQ(square.rows, 8u);
  for (uint32_t columns : square.columns_per_row) EXPECT_EQ(columns, 8u);
  const StratumGrid wide = stratum_grid(4.0f, 1.0f, 64);
  EXPECT_EQ(wide.rows, 4u);
  for (uint32_t views : kViewCounts) {
    const StratumGrid grid = stratum_grid(2.0f, 0.5f, views);
    EXPECT_EQ(grid.stratum_count(), views);
    const auto [lo, hi] = std::minmax_element(grid.columns_per_row.begin(), grid.columns_per_row.end());
    EXPECT_LE(*hi - *lo, 1u) << views;
  }
}

TEST(SampleLight, ExactlyVSamplesInsideTheRectangleOnePerStratum) {
  const AreaLightShape shape = tilted_light();
  for (uint32_t views : kViewCounts) {
    const LightSamplingSettings settings{views, 42, false};
    const std::vector<glm::vec3> samples = sample_light(shape, settings, 0);
    ASSERT_EQ(samples.size(), views);
    const StratumGrid grid = stratum_grid(shape.width, shape.height, views);
    std::vector<glm::dvec2> unit;
    for (const glm::vec3& p : samples) {
      double off_plane = 0.0;
      unit.push_back(to_unit(shape, p, &off_plane));
      EXPECT_LT(off_plane, 1e-5);
      EXPECT_GE(unit.back().x, -1e-5);
      EXPECT_LE(unit.back().x, 1.0 + 1e-5);
      EXPECT_GE(unit.back().y, -1e-5);
      EXPECT_LE(unit.back().y, 1.0 + 1e-5);
    }
    for (int count : stratum_histogram(grid, unit)) EXPECT_EQ(count, 1) << views << " views";
    // The exact (double) samples, free of float rounding at stratum borders.
    for (int count : stratum_histogram(grid, stratified_unit_samples(grid, settings, 0))) EXPECT_EQ(count, 1);
  }
}

TEST(SampleLight, MeanIsCloseToTheCentre) {
  const AreaLightShape shape = tilted_light();
  for (uint32_t views : {32u, 64u, 256u}) {
    const std::vector<glm::vec3> samples = sample_light(shape, {views, 7, false}, 0);
    glm::dvec3 mean{0.0};
    for (const glm::vec3& p : samples) mean += glm::dvec3(p);
    mean /= static_cast<double>(samples.size());
    const glm::dvec2 unit = to_unit(shape, glm::vec3(mean));
    // Stratification bounds the error by about one stratum / sqrt(V).
    EXPECT_NEAR(unit.x, 0.5, 0.05) << views;
    EXPECT_NEAR(unit.y, 0.5, 0.05) << views;
  }
}

TEST(SampleLight, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const AreaLightShape shape = tilted_light();
  EXPECT_EQ(sample_light(shape, {24, 5, false}, 0), sample_light(shape, {24, 5, false}, 0));
  EXPECT_NE(sample_light(shape, {24, 5, false}, 0), sample_light(shape, {24, 6, false}, 0));
}

TEST(SampleLight, FrameIndexMattersOnlyWhenRotating) {
  const AreaLightShape shape = tilted_light();
  EXPECT_EQ(sample_light(shape, {24, 5, false}, 0), sample_light(shape, {24, 5, false}, 9));
  const LightSamplingSettings rotating{24, 5, true};
  const StratumGrid grid = stratum_grid(shape.width, shape.height, 24);
  for (uint64_t frame = 0; frame < 4; ++frame) {
    const std::vector<glm::vec3> a = sample_light(shape, rotating, frame);
    const std::vector<glm::vec3> b = sample_light(shape, rotating, frame + 1);
    ASSERT_EQ(a.size(), 24u);
    size_t moved = 0;
    for (size_t i = 0; i < a.size(); ++i) moved += glm::distance(a[i], b[i]) > 1e-4f ? 1 : 0;
    EXPECT_EQ(moved, a.size()) << "frame " << frame;
    for (int count : stratum_histogram(grid, stratified_unit_samples(grid, rotating, frame))) EXPECT_EQ(count, 1);
  }
  EXPECT_EQ(sample_light(shape, rotating, 3), sample_light(shape, rotating, 3));
}

TEST(SampleLight, ZeroSizeLightGivesOneSampleAtTheCentre) {
  AreaLightShape point = tilted_light();
  point.width = point.height = 0.0f;
  for (uint32_t views : {1u, 32u, 256u}) {
    const std::vector<glm::vec3> samples = sample_light(point, {views, 3, true}, 5);
    ASSERT_EQ(samples.size(), 1u);
    EXPECT_EQ(samples[0], point.center);
  }
}

TEST(SampleLight, LineLightStaysOnItsSegment) {
  AreaLightShape line = tilted_light();
  line.height = 0.0f;
  const std::vector<glm::vec3> samples = sample_light(line, {8, 1, false}, 0);
  ASSERT_EQ(samples.size(), 8u);
  for (const glm::vec3& p : samples) {
    EXPECT_NEAR(glm::dot(p - line.center, line.axis_v()), 0.0f, 1e-5f);
    EXPECT_LE(std::abs(glm::dot(p - line.center, line.axis_u())), 0.5f * line.width + 1e-5f);
  }
}

class SampleLightMisuse : public test_support::AssertCaptureTest {};

TEST_F(SampleLightMisuse, ZeroViewsIsAProgrammerError) {
  const AreaLightShape shape = tilted_light();
  EXPECT_NE(assert_message([&] { (void)sample_light(shape, {0, 1, false}, 0); }).find("at least one view"),
            std::string::npos);
}

}  // namespace
}  // namespace penumbra::lights
