// The benchmark loop end to end with a fake Runner: a ground quad and a
// floating occluder square under a rectangle light, "rendered" by the matched
// ground truth itself from the light's four corners, so the matched error is
// exactly 0 and the converged error (4 samples against the whole light) is not.
#include "bench/driver.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "bench/evaluate.h"
#include "groundtruth/embree_scene.h"
#include "sample_rows.h"

namespace penumbra::bench {
namespace {

namespace fs = std::filesystem;

class FakeRunner : public Runner {
 public:
  // Configurations with a larger shadow map fail like a device limit would.
  uint32_t max_res = 1u << 20;
  // Returns a visibility image of the wrong size (a broken runner).
  bool wrong_size = false;
  int calls = 0;

  Result<RunResult> run(const BenchConfig& config) override {
    ++calls;
    if (config.res > max_res) return Error{"res " + std::to_string(config.res) + " exceeds the device limit"};
    RunResult run;
    add_quad(run, {-2, 0, -2}, {4, 0, 0}, {0, 0, 4});            // ground
    add_quad(run, {-0.3f, 0.5f, -0.3f}, {0.6f, 0, 0}, {0, 0, 0.6f});  // occluder
    run.triangles = run.indices.size() / 3;
    run.light.center = {0, 2, 0};
    run.light.half_width = run.light.half_height = 0.5f;
    for (float u : {0.0f, 1.0f})
      for (float v : {0.0f, 1.0f}) run.light_samples.push_back(run.light.point(u, v));
    run.camera.width = config.width;
    run.camera.height = config.height;
    run.camera.position = {0, 3, 3};
    glm::mat4 projection =
        glm::perspectiveRH_ZO(glm::radians(60.0f), float(config.width) / float(config.height), 0.1f, 100.0f);
    projection[1][1] *= -1.0f;  // Vulkan: NDC y down
    run.camera.view_projection = projection * glm::lookAt(run.camera.position, glm::vec3(0), glm::vec3(0, 1, 0));
    groundtruth::EmbreeScene scene;
    scene.add_mesh(run.positions, run.indices);
    scene.commit();
    run.visibility = groundtruth::render_matched(scene, run.camera, run.light_samples).image;
    if (wrong_size) run.visibility.width += 1;
    for (uint32_t frame = 0; frame < config.timed_frames; ++frame) {
      const double shadow = 1.0 + frame, resolve = 0.5;
      run.total_ms.push_back(shadow + resolve);
    }
    run.passes = {{"shadow_maps", {}}, {"resolve", {}}};
    for (double total : run.total_ms) {
      run.passes[0].ms.push_back(total - 0.5);
      run.passes[1].ms.push_back(0.5);
    }
    run.clock = "fake";
    return run;
  }

 private:
  static void add_quad(RunResult& run, glm::vec3 corner, glm::vec3 u, glm::vec3 v) {
    const uint32_t base = static_cast<uint32_t>(run.positions.size());
    run.positions.insert(run.positions.end(), {corner, corner + u, corner + u + v, corner + v});
    run.indices.insert(run.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
};

double extra(const BenchRow& row, const std::string& name) {
  for (const auto& [key, value] : row.extra)
    if (key == name) return value;
  return -12345.0;  // absent
}

class DriverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::path(test::temp_path("out"));
    fs::remove_all(out_);
    scene_ = test::temp_path("toy.gltf");
    std::ofstream(scene_) << "{}";
  }
  SweepOptions options(std::vector<std::string> args) {
    std::vector<std::string> all = {"penumbra-bench", "--scene", scene_, "--out", out_.string(), "--quick",
                                    "--grid", "48x27", "--gt-strata", "4"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<const char*> argv;
    for (const std::string& arg : all) argv.push_back(arg.c_str());
    Result<SweepOptions> parsed = parse_sweep_options(static_cast<int>(argv.size()), argv.data());
    EXPECT_TRUE(parsed.ok()) << parsed.error().message;
    return parsed.value();
  }
  fs::path out_;
  std::string scene_;
};

TEST_F(DriverTest, MeasuresEveryConfigurationAndWritesEverything) {
  FakeRunner runner;
  const SweepOptions sweep = options({"--techniques", "mvr,pcss", "--views", "1,8", "--res", "64"});
  std::ostringstream log;
  const BenchmarkOutcome outcome = run_benchmark(sweep, runner, log);
  EXPECT_EQ(runner.calls, 3);
  ASSERT_EQ(outcome.rows.size(), 3u);
  EXPECT_EQ(outcome.ok, 3u);
  EXPECT_EQ(outcome.failed, 0u);
  EXPECT_EQ(outcome.exit_code(), 0);
  EXPECT_NE(log.str().find("bench: configs=3 ok=3 failed=0 out=" + out_.string() + "\n"), std::string::npos)
      << log.str();

  for (const BenchRow& row : outcome.rows) {
    SCOPED_TRACE(row.technique + " V" + std::to_string(row.views));
    EXPECT_EQ(row.scene, fs::path(scene_).stem().string());
    EXPECT_EQ(row.triangles, 4u);
    EXPECT_EQ(row.res, 64u);
    EXPECT_EQ(row.frames, 2u);
    EXPECT_DOUBLE_EQ(row.total_ms_median, 2.0);  // frames of 1.5 and 2.5 ms
    EXPECT_DOUBLE_EQ(row.total_ms_min, 1.5);
    EXPECT_DOUBLE_EQ(row.total_ms_max, 2.5);
    ASSERT_EQ(row.pass_ms_median.size(), 2u);
    EXPECT_EQ(row.pass_ms_median[0].first, "shadow_maps");
    EXPECT_DOUBLE_EQ(row.pass_ms_median[0].second, 1.5);
    EXPECT_DOUBLE_EQ(row.pass_ms_median[1].second, 0.5);
    EXPECT_EQ(extra(row, "rmse_matched"), 0.0);
    EXPECT_EQ(extra(row, "max_err_matched"), 0.0);
    EXPECT_GT(row.rmse, 0.0);
    EXPECT_GT(row.max_err, 0.0);
    EXPECT_GE(row.max_err, row.p99);
    EXPECT_GE(row.rmse, row.mae);
    EXPECT_GT(extra(row, "penumbra_rmse"), 0.0);
    EXPECT_GE(extra(row, "noise_floor"), 0.0);
    EXPECT_TRUE(std::isfinite(extra(row, "noise_floor")));
    EXPECT_EQ(extra(row, "mask_mismatch_rate"), 0.0);
    EXPECT_EQ(extra(row, "gt_spp"), 16.0);
    // Four corners see past the occluder more than the whole light does: both signs occur.
    EXPECT_GE(extra(row, "leak_rate"), 0.0);
    EXPECT_GE(extra(row, "overshadow_rate"), 0.0);
  }
  EXPECT_EQ(outcome.rows[0].technique, "mvr");
  EXPECT_EQ(outcome.rows[1].views, 8u);
  EXPECT_EQ(outcome.rows[2].technique, "pcss");
  EXPECT_EQ(outcome.rows[2].views, 1u);
  EXPECT_EQ(extra(outcome.rows[2], "pcss_samples"), 16.0);
  EXPECT_EQ(extra(outcome.rows[0], "pcss_samples"), -12345.0);

  // The same light samples and camera every time: 1 converged + 1 matched traced, the rest cached.
  EXPECT_EQ(outcome.ground_truth_traced, 2u);
  EXPECT_EQ(outcome.ground_truth_from_cache, 4u);

  const std::string scene = outcome.rows[0].scene;
  for (const char* file : {"results.csv", "results.json", "pareto.svg", "time_vs_triangles.svg", "errors.txt"})
    EXPECT_TRUE(fs::exists(out_ / file)) << file;
  const std::string csv = test::read_file((out_ / "results.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  for (const char* column : {"shadow_maps_ms_median", "noise_floor", "rmse_matched", "max_err_matched",
                             "penumbra_rmse", "penumbra_bad_px_rate", "leak_rate", "overshadow_rate", "gt_spp",
                             "pcss_samples"})
    EXPECT_NE(csv.find(column), std::string::npos) << column;
  for (const std::string& file : {scene + "_mvr_v1_r64.pfm", scene + "_mvr_v1_r64_error.png",
                                 scene + "_mvr_v8_r64.pfm", scene + "_pcss_v1_r64_s16.pfm",
                                 scene + "_pcss_v1_r64_s16_error.png", scene + "_reference.pfm",
                                 scene + "_reference.png"})
    EXPECT_TRUE(fs::exists(out_ / "images" / file)) << file;
  EXPECT_FALSE(fs::is_empty(sweep.cache_dir));
}

TEST_F(DriverTest, SecondRunReadsTheGroundTruthCache) {
  const SweepOptions sweep = options({"--techniques", "mvr", "--views", "1", "--res", "64"});
  FakeRunner runner;
  std::ostringstream log;
  const BenchmarkOutcome first = run_benchmark(sweep, runner, log);
  const BenchmarkOutcome second = run_benchmark(sweep, runner, log);
  EXPECT_EQ(first.ground_truth_traced, 2u);
  EXPECT_EQ(second.ground_truth_traced, 0u);
  EXPECT_EQ(second.ground_truth_from_cache, 2u);
  ASSERT_EQ(second.rows.size(), 1u);
  // The noise floor comes back with the cached image, bit for bit.
  EXPECT_EQ(second.rows[0].rmse, first.rows[0].rmse);
  EXPECT_EQ(extra(second.rows[0], "noise_floor"), extra(first.rows[0], "noise_floor"));
  EXPECT_EQ(extra(second.rows[0], "rmse_matched"), 0.0);
}

TEST_F(DriverTest, FailedConfigurationIsARowOfNanAndTheRunGoesOn) {
  FakeRunner runner;
  runner.max_res = 128;
  const SweepOptions sweep = options({"--techniques", "mvr", "--views", "1", "--res", "256,64"});
  std::ostringstream log;
  const BenchmarkOutcome outcome = run_benchmark(sweep, runner, log);
  ASSERT_EQ(outcome.rows.size(), 2u);
  EXPECT_EQ(outcome.ok, 1u);
  EXPECT_EQ(outcome.failed, 1u);
  EXPECT_EQ(outcome.exit_code(), 1);
  const BenchRow& failed = outcome.rows[0];
  EXPECT_EQ(failed.res, 256u);
  EXPECT_TRUE(std::isnan(failed.total_ms_median));
  EXPECT_TRUE(std::isnan(failed.rmse));
  EXPECT_EQ(extra(failed, "error"), 1.0);
  EXPECT_GT(outcome.rows[1].rmse, 0.0);
  EXPECT_NE(log.str().find("exceeds the device limit"), std::string::npos);
  EXPECT_NE(log.str().find("bench: configs=2 ok=1 failed=1"), std::string::npos);
  EXPECT_NE(test::read_file((out_ / "errors.txt").string()).find("_mvr_v1_r256: res 256 exceeds"), std::string::npos);
  EXPECT_NE(test::read_file((out_ / "results.csv").string()).find(",error"), std::string::npos);
}

TEST_F(DriverTest, BrokenRunnerContractFailsTheConfiguration) {
  FakeRunner runner;
  runner.wrong_size = true;
  std::ostringstream log;
  const BenchmarkOutcome outcome = run_benchmark(options({"--techniques", "pcss"}), runner, log);
  EXPECT_EQ(outcome.failed, 1u);
  EXPECT_NE(outcome.errors.at(0).find("49x27 visibility image for a 48x27 grid"), std::string::npos)
      << outcome.errors.at(0);
}

TEST_F(DriverTest, WithoutGroundTruthOnlyTimes) {
  FakeRunner runner;
  const SweepOptions sweep = options({"--techniques", "mvr", "--views", "8", "--res", "64", "--no-ground-truth"});
  std::ostringstream log;
  const BenchmarkOutcome outcome = run_benchmark(sweep, runner, log);
  ASSERT_EQ(outcome.ok, 1u);
  EXPECT_TRUE(std::isnan(outcome.rows[0].rmse));
  EXPECT_DOUBLE_EQ(outcome.rows[0].total_ms_median, 2.0);
  ASSERT_EQ(outcome.rows[0].extra.size(), 1u) << "only the technique's own time";
  EXPECT_EQ(outcome.rows[0].extra[0].first, "shadow_ms_median");
  EXPECT_FALSE(fs::exists(sweep.cache_dir));
  const std::string stem = (out_ / "images" / (outcome.rows[0].scene + "_mvr_v8_r64")).string();
  EXPECT_TRUE(fs::exists(stem + ".pfm"));
  EXPECT_FALSE(fs::exists(stem + "_error.png"));
}

TEST(Median, OddEvenAndOrder) {
  EXPECT_DOUBLE_EQ(median({3.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

}  // namespace
}  // namespace penumbra::bench
