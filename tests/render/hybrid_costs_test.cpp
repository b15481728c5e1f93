// The hybrid's cost constants fitted from bench rows, and their file
// (points/hybrid/hybrid_costs.h). No GPU: the rows are made from known constants.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "points/hybrid/hybrid_costs.h"

namespace penumbra::points {
namespace {

// A row's pass times as the linear model says they are, for constants c.
CostSample row(const HybridCosts& c, double views, double raster_triangles, double raster_texels,
               double point_triangles, double point_texels) {
  CostSample s;
  s.views = views;
  s.raster_triangles = raster_triangles;
  s.raster_texels = raster_texels;
  s.raster_ms = views * (raster_triangles * c.raster_triangle_view + raster_texels * c.raster_texel) * 1e-6;
  s.point_triangles = point_triangles;
  s.points = point_texels * c.points_per_texel;
  s.point_texels = point_texels;
  s.points_ms = (point_triangles * c.generate_triangle + s.points * c.generate_point) * 1e-6;
  s.splat_ms = s.points * views * c.point_view * 1e-6;
  return s;
}

HybridCosts device_costs() {
  HybridCosts c;
  c.raster_triangle_view = 110.0;
  c.raster_texel = 7.5;
  c.point_view = 9.0;
  c.generate_triangle = 400.0;
  c.generate_point = 60.0;
  c.points_per_texel = 3.1;
  return c;
}

TEST(HybridCostsTest, TheFitRecoversTheConstantsOfItsRows) {
  const HybridCosts truth = device_costs();
  const std::vector<CostSample> rows = {row(truth, 32, 650, 2e5, 7e3, 5e3), row(truth, 128, 170, 9e5, 5e4, 4e4),
                                        row(truth, 32, 3e4, 4e5, 1e5, 2e4), row(truth, 128, 1300, 3e6, 2e5, 6e4)};
  const CostFit fit = fit_hybrid_costs(rows);
  EXPECT_EQ(fit.rows, rows.size());
  EXPECT_NEAR(fit.costs.raster_triangle_view, truth.raster_triangle_view, 1e-6 * truth.raster_triangle_view);
  EXPECT_NEAR(fit.costs.raster_texel, truth.raster_texel, 1e-6 * truth.raster_texel);
  EXPECT_NEAR(fit.costs.point_view, truth.point_view, 1e-6 * truth.point_view);
  EXPECT_NEAR(fit.costs.generate_triangle, truth.generate_triangle, 1e-6 * truth.generate_triangle);
  EXPECT_NEAR(fit.costs.generate_point, truth.generate_point, 1e-6 * truth.generate_point);
  EXPECT_NEAR(fit.costs.points_per_texel, truth.points_per_texel, 1e-9);
  EXPECT_LT(fit.raster_error, 1e-9);
  EXPECT_EQ(fit.fitted.size(), 6u);
  EXPECT_TRUE(fit.kept.empty());
}

TEST(HybridCostsTest, WhatNoRowMeasuredKeepsItsDefault) {
  HybridCosts truth = device_costs();
  // Every mesh points (hybrid off): nothing says what rasterizing costs.
  const std::vector<CostSample> rows = {row(truth, 32, 0, 0, 7e3, 5e3), row(truth, 128, 0, 0, 5e4, 4e4)};
  const HybridCosts defaults;
  const CostFit fit = fit_hybrid_costs(rows, defaults);
  EXPECT_EQ(fit.costs.raster_triangle_view, defaults.raster_triangle_view);
  EXPECT_EQ(fit.costs.raster_texel, defaults.raster_texel);
  EXPECT_NEAR(fit.costs.point_view, truth.point_view, 1e-6 * truth.point_view);
  ASSERT_FALSE(fit.kept.empty());
  EXPECT_NE(fit.kept.front().find("raster_triangle_view"), std::string::npos) << fit.kept.front();
  // Timing noise that would make a constant negative clamps it at 0 instead.
  std::vector<CostSample> noisy = {row(truth, 32, 650, 2e5, 7e3, 5e3), row(truth, 32, 1300, 2e5, 7e3, 5e3),
                                   row(truth, 32, 2600, 2e5, 7e3, 5e3)};
  noisy[2].raster_ms *= 0.5;  // twice the triangles, and faster than the row with half of them
  const CostFit clamped = fit_hybrid_costs(noisy, defaults);
  EXPECT_GE(clamped.costs.raster_triangle_view, 0.0);
  EXPECT_GE(clamped.costs.raster_texel, 0.0);
}

class HybridCostsFileTest : public ::testing::Test {
 protected:
  // One file per process: CTest runs this binary twice at once (plain and
  // under synchronization validation), and a shared name raced.
  std::string path_ = ::testing::TempDir() + "hybrid_costs_test_" + std::to_string(::getpid()) + ".json";
  void write(const std::string& text) { std::ofstream(path_) << text; }
  void TearDown() override { std::remove(path_.c_str()); }
};

TEST_F(HybridCostsFileTest, SavedConstantsLoadBack) {
  CostFit fit;
  fit.costs = device_costs();
  ASSERT_TRUE(save_hybrid_costs(path_, fit, "a device"));
  const Result<HybridCosts> loaded = load_hybrid_costs(path_);
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded.value().raster_texel, fit.costs.raster_texel);
  EXPECT_EQ(loaded.value().generate_triangle, fit.costs.generate_triangle);
  EXPECT_EQ(loaded.value().points_per_texel, fit.costs.points_per_texel);
  // A file may name only some constants; the rest keep the defaults given.
  write(R"({"schema": "penumbra-hybrid-costs/1", "costs": {"point_view": 11.5}})");
  const Result<HybridCosts> partial = load_hybrid_costs(path_);
  ASSERT_TRUE(partial) << partial.error().message;
  EXPECT_EQ(partial.value().point_view, 11.5);
  EXPECT_EQ(partial.value().raster_texel, HybridCosts{}.raster_texel);
}

TEST_F(HybridCostsFileTest, BadFilesAreRefusedNamingTheFileAndTheKey) {
  const struct {
    const char* text;
    const char* names;
  } cases[] = {{"{not json", "not JSON"},
               {R"({"costs": {}})", "schema"},
               {R"({"schema": "penumbra-hybrid-costs/1"})", "costs"},
               {R"({"schema": "penumbra-hybrid-costs/1", "costs": {"raster_pixel": 3}})", "costs.raster_pixel"},
               {R"({"schema": "penumbra-hybrid-costs/1", "costs": {"point_view": -2}})", "costs.point_view"},
               {R"({"schema": "penumbra-hybrid-costs/1", "costs": {"point_view": "fast"}})", "costs.point_view"}};
  for (const auto& c : cases) {
    write(c.text);
    const Result<HybridCosts> loaded = load_hybrid_costs(path_);
    ASSERT_FALSE(loaded) << c.text;
    EXPECT_NE(loaded.error().message.find(path_), std::string::npos) << loaded.error().message;
    EXPECT_NE(loaded.error().message.find(c.names), std::string::npos) << loaded.error().message;
  }
  const Result<HybridCosts> missing = load_hybrid_costs(path_ + ".absent");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace penumbra::points
