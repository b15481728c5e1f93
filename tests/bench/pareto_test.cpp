#include "bench/pareto.h"

#include <gtest/gtest.h>

#include "sample_rows.h"

namespace penumbra::bench {
namespace {

using test::make_row;

TEST(ParetoFront, KeepsOnlyNonDominatedRowsSortedByTime) {
  const std::vector<BenchRow> rows = {
      make_row("mvr", 8, 1024, 2.0, 0.05),    // 0: front
      make_row("mvr", 16, 1024, 4.0, 0.03),   // 1: front
      make_row("mvr", 16, 512, 5.0, 0.04),    // 2: beaten by 1
      make_row("pcss", 1, 2048, 1.0, 0.08),   // 3: front (fastest)
      make_row("mvr", 64, 2048, 12.0, 0.01),  // 4: front (best)
      make_row("pcss", 1, 1024, 1.0, 0.09),   // 5: beaten by 3 (same time, worse error)
      make_row("mvr", 32, 1024, 6.0, kNotMeasured),  // 6: no ground truth, not considered
  };
  EXPECT_EQ(pareto_front(rows), (std::vector<size_t>{3, 0, 1, 4}));
  EXPECT_EQ(pareto_front(rows, "mvr"), (std::vector<size_t>{0, 1, 4}));
  EXPECT_EQ(pareto_front(rows, "pcss"), (std::vector<size_t>{3}));
  EXPECT_TRUE(pareto_front(rows, "nonexistent").empty());
}

TEST(ParetoFront, EqualRowsAreBothKept) {
  const std::vector<BenchRow> rows = {make_row("a", 1, 1, 1.0, 1.0), make_row("b", 1, 1, 1.0, 1.0)};
  EXPECT_EQ(pareto_front(rows), (std::vector<size_t>{0, 1}));
}

TEST(ParetoFront, EmptyAndAllNan) {
  EXPECT_TRUE(pareto_front({}).empty());
  EXPECT_TRUE(pareto_front({make_row("a", 1, 1, kNotMeasured, 1.0), make_row("a", 1, 1, 1.0, kNotMeasured)}).empty());
}

}  // namespace
}  // namespace penumbra::bench
