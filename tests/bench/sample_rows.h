#pragma once
// Hand-made benchmark rows shared by the bench report tests.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/bench_row.h"

namespace penumbra::bench::test {

inline BenchRow make_row(std::string technique, uint32_t views, uint32_t res, double ms, double rmse,
                         uint64_t triangles = 1000) {
  BenchRow row;
  row.scene = "pillars";
  row.triangles = triangles;
  row.technique = std::move(technique);
  row.views = views;
  row.res = res;
  row.frames = 60;
  row.total_ms_median = ms;
  row.total_ms_min = 0.9 * ms;
  row.total_ms_max = 1.2 * ms;
  row.rmse = rmse;
  row.mae = 0.5 * rmse;
  row.p99 = 3.0 * rmse;
  row.max_err = 5.0 * rmse;
  row.bad_px_rate = 0.01;
  return row;
}

// A fresh file path under the system temp folder, unique per test.
inline std::string temp_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("penumbra_bench_" + std::string(info->test_suite_name()));
  std::filesystem::create_directories(dir);
  return (dir / (std::string(info->name()) + "_" + name)).string();
}

inline std::string read_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

}  // namespace penumbra::bench::test
