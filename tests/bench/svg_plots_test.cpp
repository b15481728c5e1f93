#include "bench/svg_plots.h"

#include <gtest/gtest.h>

#include "bench/svg_axis.h"
#include "sample_rows.h"

namespace penumbra::bench {
namespace {

using test::make_row;

// A minimal well-formedness check: starts with <svg, every opened tag closes
// in order (self-closing tags aside), nothing is left open.
::testing::AssertionResult well_formed(const std::string& svg) {
  if (svg.rfind("<svg", 0) != 0) return ::testing::AssertionFailure() << "does not start with <svg";
  std::vector<std::string> open;
  for (size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    const size_t end = svg.find('>', at);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unterminated tag at " << at;
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag at " << at;
    if (tag.back() == '/') continue;  // self-closing
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return ::testing::AssertionFailure() << "unbalanced </" << name << ">";
      open.pop_back();
    } else {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> left open";
  return ::testing::AssertionSuccess();
}

size_t count_of(const std::string& text, const std::string& needle) {
  size_t count = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++count;
  return count;
}

std::vector<BenchRow> many_rows() {
  std::vector<BenchRow> rows;
  uint64_t triangles = 1000;
  for (uint32_t views : {8u, 16u, 32u, 64u, 128u}) {
    for (uint64_t scale : {1u, 10u, 100u}) {
      rows.push_back(make_row("mvr", views, 1024, 0.1 * views * static_cast<double>(scale), 0.4 / views,
                              triangles * scale));
    }
  }
  rows.push_back(make_row("pcss", 1, 2048, 0.7, 0.05));
  rows.push_back(make_row("pcss & co <x>", 1, 1024, 0.5, 0.07, 0));  // zero triangles on a log axis, escaping
  rows.push_back(make_row("hard", 1, 2048, 0.3, 0.2));
  rows.push_back(make_row("raytraced", 1, 0, 300.0, 0.0));
  return rows;
}

TEST(ParetoSvg, OnePoint) {
  const std::string svg = pareto_svg({make_row("mvr", 32, 1024, 4.0, 0.02)});
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(count_of(svg, "class=\"point\""), 1u);
  EXPECT_NE(svg.find("V32 R1024"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(ParetoSvg, ManyPointsWithFrontsAndLegend) {
  const std::vector<BenchRow> rows = many_rows();
  const std::string svg = pareto_svg(rows);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(count_of(svg, "class=\"point\""), rows.size());
  EXPECT_EQ(count_of(svg, "class=\"legend-marker\""), 5u);
  EXPECT_EQ(count_of(svg, "class=\"front-overall\""), 1u);
  EXPECT_GE(count_of(svg, "class=\"front\""), 1u);
  EXPECT_NE(svg.find("(log)"), std::string::npos);  // 0.3 to 1280 ms spans far more than 10x
  EXPECT_NE(svg.find("pcss &amp; co &lt;x&gt;"), std::string::npos);
}

TEST(ParetoSvg, NanPointsAreSkipped) {
  std::vector<BenchRow> rows = many_rows();
  rows[0].rmse = kNotMeasured;
  rows[1].total_ms_median = kNotMeasured;
  const std::string svg = pareto_svg(rows);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(count_of(svg, "class=\"point\""), rows.size() - 2);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  // Nothing measured at all still gives a valid, empty plot.
  const std::string empty = pareto_svg({make_row("mvr", 8, 512, 1.0, kNotMeasured)});
  EXPECT_TRUE(well_formed(empty));
  EXPECT_EQ(count_of(empty, "class=\"point\""), 0u);
  EXPECT_TRUE(well_formed(pareto_svg({})));
}

TEST(TimeVsTrianglesSvg, OnePointManyPointsAndNans) {
  const std::string one = time_vs_triangles_svg({make_row("mvr", 32, 1024, 4.0, kNotMeasured, 5000)});
  EXPECT_TRUE(well_formed(one));
  EXPECT_EQ(count_of(one, "class=\"point\""), 1u);

  std::vector<BenchRow> rows = many_rows();
  const std::string many = time_vs_triangles_svg(rows);
  EXPECT_TRUE(well_formed(many));
  EXPECT_EQ(count_of(many, "class=\"point\""), rows.size());
  EXPECT_EQ(count_of(many, "class=\"series\""), 5u);  // the five mvr view counts have three sizes each
  EXPECT_EQ(many.find("nan"), std::string::npos);

  rows[2].total_ms_median = kNotMeasured;
  const std::string with_nan = time_vs_triangles_svg(rows);
  EXPECT_TRUE(well_formed(with_nan));
  EXPECT_EQ(count_of(with_nan, "class=\"point\""), rows.size() - 1);
}

TEST(SvgFiles, WriteAndReportUnwritablePaths) {
  const std::string path = test::temp_path("pareto.svg");
  ASSERT_TRUE(write_pareto_svg(path, many_rows()).ok());
  EXPECT_TRUE(well_formed(test::read_file(path)));
  ASSERT_TRUE(write_time_vs_triangles_svg(test::temp_path("scaling.svg"), many_rows()).ok());
  const Status status = write_pareto_svg("/nonexistent-dir/p.svg", many_rows());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("/nonexistent-dir/p.svg"), std::string::npos);
}

TEST(SvgAxis, ScalesAndTicks) {
  const std::vector<double> wide{0.5, 3.0, 400.0};
  const Axis log_axis = make_axis(wide, AxisScale::kAuto);
  EXPECT_TRUE(log_axis.log);
  EXPECT_DOUBLE_EQ(log_axis.lo, 0.1);
  EXPECT_DOUBLE_EQ(log_axis.hi, 1000.0);
  EXPECT_DOUBLE_EQ(log_axis.to_unit(0.0), 0.0);  // zero sits at the floor
  EXPECT_NEAR(log_axis.to_unit(1.0), 0.25, 1e-12);
  const std::vector<double> narrow{2.0, 3.0, 4.5};
  const Axis linear = make_axis(narrow, AxisScale::kAuto);
  EXPECT_FALSE(linear.log);
  EXPECT_LE(linear.lo, 2.0);
  EXPECT_GE(linear.hi, 4.5);
  EXPECT_GE(linear.ticks().size(), 3u);
  const std::vector<double> single{7.0};
  const Axis one = make_axis(single, AxisScale::kAuto);
  EXPECT_LT(one.lo, 7.0);
  EXPECT_GT(one.hi, 7.0);
  const Axis forced_log = make_axis(single, AxisScale::kLog);
  EXPECT_LT(forced_log.lo, forced_log.hi);
  const std::vector<double> zeros{0.0, std::nan("")};
  const Axis zero_log = make_axis(zeros, AxisScale::kLog);
  EXPECT_GT(zero_log.lo, 0.0);
  EXPECT_LT(zero_log.lo, zero_log.hi);
}

}  // namespace
}  // namespace penumbra::bench
