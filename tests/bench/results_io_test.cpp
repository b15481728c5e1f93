#include "bench/results_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sample_rows.h"

namespace penumbra::bench {
namespace {

using test::make_row;

constexpr const char* kFixedHeader =
    "scene,triangles,technique,views,res,frames,total_ms_median,total_ms_min,total_ms_max,rmse,mae,p99,max_err,"
    "bad_px_rate";

std::vector<BenchRow> two_rows() {
  BenchRow mvr = make_row("mvr", 32, 1024, 4.5, 0.0125);
  mvr.pass_ms_median = {{"shadow_maps", 3.25}, {"resolve", 0.5}};
  mvr.extra = {{"noise_floor", 0.002}};
  BenchRow pcss = make_row("pcss", 1, 2048, 1.0, kNotMeasured);
  pcss.scene = "hall, \"big\"";  // needs quoting
  pcss.pass_ms_median = {{"shadow_maps", 0.75}, {"pcss_filter", 0.25}};
  pcss.extra = {{"pcss_samples", 32}};
  return {mvr, pcss};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

TEST(ResultsCsv, HeaderIsExact) {
  EXPECT_EQ(lines_of(results_csv({})).at(0), kFixedHeader);
  EXPECT_EQ(lines_of(results_csv(two_rows())).at(0),
            std::string(kFixedHeader) +
                ",shadow_maps_ms_median,resolve_ms_median,pcss_filter_ms_median,noise_floor,pcss_samples");
}

TEST(ResultsCsv, RowsFillMissingPassesWithEmptyCellsAndQuote) {
  const std::vector<std::string> lines = lines_of(results_csv(two_rows()));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], "pillars,1000,mvr,32,1024,60,4.5,4.05,5.4,0.0125,0.00625,0.0375,0.0625,0.01,3.25,0.5,,0.002,");
  EXPECT_EQ(lines[2], "\"hall, \"\"big\"\"\",1000,pcss,1,2048,60,1,0.9,1.2,nan,nan,nan,nan,0.01,0.75,,0.25,,32");
}

TEST(ResultsCsv, WritesTheFile) {
  const std::string path = test::temp_path("results.csv");
  ASSERT_TRUE(write_results_csv(path, two_rows()).ok());
  EXPECT_EQ(test::read_file(path), results_csv(two_rows()));
}

TEST(ResultsCsv, UnwritablePathIsAnErrorNamingTheFile) {
  const Status status = write_results_csv("/nonexistent-dir/results.csv", two_rows());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("/nonexistent-dir/results.csv"), std::string::npos);
}

TEST(ResultsJson, ParsesBackWithTheSameValues) {
  const std::string path = test::temp_path("results.json");
  const std::vector<BenchRow> rows = two_rows();
  ASSERT_TRUE(write_results_json(path, rows).ok());
  const nlohmann::json document = nlohmann::json::parse(test::read_file(path));
  EXPECT_EQ(document.at("schema"), "penumbra-bench-results/1");
  ASSERT_EQ(document.at("rows").size(), 2u);
  for (size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& item = document["rows"][i];
    const BenchRow& row = rows[i];
    EXPECT_EQ(item.at("scene"), row.scene);
    EXPECT_EQ(item.at("triangles").get<uint64_t>(), row.triangles);
    EXPECT_EQ(item.at("technique"), row.technique);
    EXPECT_EQ(item.at("views").get<uint32_t>(), row.views);
    EXPECT_EQ(item.at("res").get<uint32_t>(), row.res);
    EXPECT_EQ(item.at("frames").get<uint32_t>(), row.frames);
    EXPECT_EQ(item.at("total_ms_median").get<double>(), row.total_ms_median);
    EXPECT_EQ(item.at("total_ms_min").get<double>(), row.total_ms_min);
    EXPECT_EQ(item.at("total_ms_max").get<double>(), row.total_ms_max);
    EXPECT_EQ(item.at("bad_px_rate").get<double>(), row.bad_px_rate);
    for (const char* key : {"rmse", "mae", "p99", "max_err"}) {
      const double expected = key == std::string("rmse") ? row.rmse
                              : key == std::string("mae") ? row.mae
                              : key == std::string("p99") ? row.p99
                                                          : row.max_err;
      if (std::isnan(expected)) {
        EXPECT_TRUE(item.at(key).is_null()) << key;
      } else {
        EXPECT_EQ(item.at(key).get<double>(), expected) << key;
      }
    }
    ASSERT_EQ(item.at("pass_ms_median").size(), row.pass_ms_median.size());
    for (const auto& [name, value] : row.pass_ms_median) EXPECT_EQ(item["pass_ms_median"].at(name), value);
    ASSERT_EQ(item.at("extra").size(), row.extra.size());
    for (const auto& [name, value] : row.extra) EXPECT_EQ(item["extra"].at(name), value);
  }
}

TEST(ResultsJson, KeepsPassOrder) {
  const std::string text = results_json(two_rows());
  EXPECT_LT(text.find("\"shadow_maps\""), text.find("\"resolve\""));
}

}  // namespace
}  // namespace penumbra::bench
