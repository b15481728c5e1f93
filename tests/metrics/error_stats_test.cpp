// Error statistics on hand-made images; every expected value is worked out
// in the comments, not by calling the code under test.
#include "metrics/error_stats.h"

#include <cmath>
#include <vector>

#include "support/assert_capture.h"

namespace penumbra::metrics {
namespace {

// Three receivers with errors 0, -0.3, +0.4 and a fourth pixel, masked out,
// whose huge error must not count.
struct ThreePixels {
  std::vector<float> test{0.5f, 0.2f, 0.9f, 0.0f};
  std::vector<float> reference{0.5f, 0.5f, 0.5f, 1.0f};
  std::vector<uint8_t> mask{1, 1, 1, 0};
};

TEST(CompareVisibility, StatsOfThreeKnownErrors) {
  const ThreePixels px;
  const ErrorStats stats = compare_visibility(4, 1, px.test, px.reference, px.mask);
  const RegionStats& r = stats.receivers;
  EXPECT_EQ(r.pixel_count, 3u);
  EXPECT_NEAR(r.rmse, std::sqrt((0.0 + 0.09 + 0.16) / 3.0), 1e-6);  // 0.2887
  EXPECT_NEAR(r.mae, 0.7 / 3.0, 1e-6);
  EXPECT_NEAR(r.p99_abs, 0.4, 1e-6);  // nearest rank ceil(0.99 * 3) = 3rd smallest
  EXPECT_NEAR(r.max_abs, 0.4, 1e-6);
  EXPECT_NEAR(r.bad_rate, 2.0 / 3.0, 1e-12);          // |-0.3| and |0.4| > 0.1
  EXPECT_NEAR(r.light_leak_rate, 1.0 / 3.0, 1e-12);   // +0.4: test brighter
  EXPECT_NEAR(r.over_shadow_rate, 1.0 / 3.0, 1e-12);  // -0.3: test darker
}

TEST(CompareVisibility, BadThresholdIsConfigurable) {
  const ThreePixels px;
  const ErrorStats stats = compare_visibility(4, 1, px.test, px.reference, px.mask, ErrorOptions{0.35f, 0.02f});
  EXPECT_NEAR(stats.receivers.bad_rate, 1.0 / 3.0, 1e-12);  // only 0.4 > 0.35
  EXPECT_NEAR(stats.receivers.light_leak_rate, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(stats.receivers.over_shadow_rate, 0.0);
}

TEST(CompareVisibility, P99IsNearestRankOf200Errors) {
  // |error| = i / 1000 for i = 1..200: rank ceil(0.99 * 200) = 198 -> 0.198.
  std::vector<float> test, reference;
  for (int i = 1; i <= 200; ++i) {
    reference.push_back(0.5f);
    test.push_back(0.5f + static_cast<float>(i % 2 ? i : -i) / 1000.0f);
  }
  const std::vector<uint8_t> mask(200, 1);
  const RegionStats r = compare_visibility(20, 10, test, reference, mask).receivers;
  EXPECT_NEAR(r.p99_abs, 0.198, 1e-6);
  EXPECT_NEAR(r.max_abs, 0.200, 1e-6);
  // 100 of 200 beyond 0.1 (i = 101..200), half of them odd (leaks), half even.
  EXPECT_NEAR(r.bad_rate, 0.5, 1e-12);
  EXPECT_NEAR(r.light_leak_rate, 0.25, 1e-12);
  EXPECT_NEAR(r.over_shadow_rate, 0.25, 1e-12);
}

TEST(CompareVisibility, PenumbraIsReferenceStrictlyInsideTheBand) {
  // Reference 0 and 1 (umbra, lit) and the band edges 0.02 / 0.98 are out;
  // 0.03 and 0.6 are in. Errors: umbra leak +0.5, lit over-shadow -0.5 (both
  // only in `receivers`), penumbra errors +0.2 and -0.05.
  const std::vector<float> reference{0.0f, 1.0f, 0.02f, 0.98f, 0.03f, 0.6f};
  const std::vector<float> test{0.5f, 0.5f, 0.02f, 0.98f, 0.23f, 0.55f};
  const std::vector<uint8_t> mask(6, 1);
  const ErrorStats stats = compare_visibility(3, 2, test, reference, mask);
  EXPECT_EQ(stats.receivers.pixel_count, 6u);
  EXPECT_NEAR(stats.receivers.max_abs, 0.5, 1e-6);
  const RegionStats& p = stats.penumbra;
  EXPECT_EQ(p.pixel_count, 2u);
  EXPECT_NEAR(p.max_abs, 0.2, 1e-6);
  EXPECT_NEAR(p.mae, 0.125, 1e-6);
  EXPECT_NEAR(p.rmse, std::sqrt((0.04 + 0.0025) / 2.0), 1e-6);
  EXPECT_NEAR(p.light_leak_rate, 0.5, 1e-12);  // +0.2 > 0.1
  EXPECT_EQ(p.over_shadow_rate, 0.0);          // -0.05 is within 0.1
}

TEST(CompareVisibility, NoReceiversGivesZeroCounts) {
  const std::vector<float> values(4, 0.5f);
  const std::vector<uint8_t> mask(4, 0);
  const ErrorStats stats = compare_visibility(2, 2, values, values, mask);
  EXPECT_EQ(stats.receivers.pixel_count, 0u);
  EXPECT_EQ(stats.receivers.rmse, 0.0);
  EXPECT_EQ(stats.penumbra.pixel_count, 0u);
}

TEST(CompareVisibility, ImageOverloadUsesTheReferenceMask) {
  VisibilityImage reference{2, 1, {0.5f, 0.0f}, {1, 0}};
  VisibilityImage test{2, 1, {0.75f, 1.0f}, {1, 1}};
  const ErrorStats stats = compare_visibility(test, reference);
  EXPECT_EQ(stats.receivers.pixel_count, 1u);
  EXPECT_NEAR(stats.receivers.max_abs, 0.25, 1e-6);
}

using CompareVisibilityMisuse = test_support::AssertCaptureTest;

TEST_F(CompareVisibilityMisuse, SizeMismatchAsserts) {
  const std::vector<float> three(3, 0.0f), four(4, 0.0f);
  const std::vector<uint8_t> mask(4, 1);
  EXPECT_NE(assert_message([&] { (void)compare_visibility(2, 2, three, four, mask); }).find("2x2 image"),
            std::string::npos);
}

}  // namespace
}  // namespace penumbra::metrics
