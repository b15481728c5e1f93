// The demo's run statistics keep bounded memory however long the run.
#include <gtest/gtest.h>

#include "game/frame_stats.h"

namespace penumbra::game {
namespace {

// 100,000 samples of a ramp keep at most kMaxSamples, spread evenly over the
// whole run: the median stays the ramp's middle within one stride, and the
// count is every sample. Below the cap every sample is kept.
TEST(SampleSeries, ALongRunKeepsBoundedEvenlySpreadSamples) {
  SampleSeries ramp;
  for (int i = 0; i < 100000; ++i) ramp.add(static_cast<double>(i));
  EXPECT_EQ(ramp.count(), 100000u);
  EXPECT_LE(ramp.kept().size(), SampleSeries::kMaxSamples);
  EXPECT_GE(ramp.kept().size(), SampleSeries::kMaxSamples / 4);
  const double stride = ramp.kept()[1] - ramp.kept()[0];
  for (size_t i = 1; i < ramp.kept().size(); ++i) ASSERT_EQ(ramp.kept()[i] - ramp.kept()[i - 1], stride) << i;
  EXPECT_NEAR(percentile(ramp.kept(), 50.0), 50000.0, stride);
  EXPECT_NEAR(percentile(ramp.kept(), 95.0), 95000.0, stride);

  SampleSeries short_run;
  for (int i = 0; i < 100; ++i) short_run.add(static_cast<double>(i));
  EXPECT_EQ(short_run.kept().size(), 100u);
  EXPECT_EQ(percentile(short_run.kept(), 50.0), 49.0);
}

}  // namespace
}  // namespace penumbra::game
