#include "bench/driver.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "bench/evaluate.h"
#include "bench/progress_bar.h"
#include "bench/results_io.h"
#include "bench/svg_plots.h"

namespace penumbra::bench {
namespace {

std::string describe(const BenchConfig& config) {
  std::string text = scene_name(config.scene_path) + " " + config.technique + " V" + std::to_string(config.views) +
                     " R" + std::to_string(config.res);
  if (is_pcss(config.technique)) text += " S" + std::to_string(config.pcss_filter_samples);
  return text;
}

double extra(const BenchRow& row, const std::string& name) {
  for (const auto& [key, value] : row.extra)
    if (key == name) return value;
  return kNotMeasured;
}

std::string number(double value, const char* format) {
  if (std::isnan(value)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Every file is attempted even after one fails, so one bad path loses least.
bool write_outputs(const SweepOptions& options, const BenchmarkOutcome& outcome, std::ostream& log) {
  const std::filesystem::path& dir = options.out_dir;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    log << "bench: " << dir.string() << ": cannot create: " << error.message() << "\n";
    return false;
  }
  std::string error_lines;
  for (const std::string& line : outcome.errors) error_lines += line + "\n";
  const Status written[] = {
      write_results_csv((dir / "results.csv").string(), outcome.rows),
      write_results_json((dir / "results.json").string(), outcome.rows),
      write_pareto_svg((dir / "pareto.svg").string(), outcome.rows),
      write_time_vs_triangles_svg((dir / "time_vs_triangles.svg").string(), outcome.rows),
      write_text_file((dir / "errors.txt").string(), error_lines),
  };
  bool all = true;
  for (const Status& status : written)
    if (!status) {
      log << "bench: " << status.error().message << "\n";
      all = false;
    }
  return all;
}

}  // namespace

void print_summary(const std::vector<BenchRow>& rows, std::ostream& out) {
  char line[160];
  std::snprintf(line, sizeof line, "%-14s %-12s %5s %5s %10s %10s %11s\n", "scene", "technique", "V", "R", "ms(med)",
                "rmse", "noise_floor");
  out << line;
  for (const BenchRow& row : rows) {
    std::string technique = row.technique;
    if (const double samples = extra(row, "pcss_samples"); !std::isnan(samples))
      technique += "/s" + number(samples, "%.0f");
    std::snprintf(line, sizeof line, "%-14s %-12s %5u %5u %10s %10s %11s%s\n", row.scene.c_str(), technique.c_str(),
                  row.views, row.res, number(row.total_ms_median, "%.3f").c_str(), number(row.rmse, "%.5f").c_str(),
                  number(extra(row, "noise_floor"), "%.5f").c_str(), std::isnan(extra(row, "error")) ? "" : "  FAILED");
    out << line;
  }
}

BenchmarkOutcome run_benchmark(const SweepOptions& options, Runner& runner, std::ostream& log) {
  const std::vector<BenchConfig> configs = expand_sweep(options);
  BenchmarkOutcome outcome;
  std::set<std::string> references_written;
  ProgressBar progress(configs.size(), "configs");
  for (const BenchConfig& config : configs) {
    Result<RunResult> run = runner.run(config);
    Result<Evaluation> evaluation = run ? evaluate_run(config, run.value(), options, references_written)
                                        : Result<Evaluation>(run.error());
    if (evaluation) {
      outcome.rows.push_back(std::move(evaluation.value().row));
      ++outcome.ok;
      if (options.ground_truth) {
        const size_t cached = size_t{evaluation.value().converged_from_cache} + evaluation.value().matched_from_cache;
        outcome.ground_truth_from_cache += cached;
        outcome.ground_truth_traced += 2 - cached;
      }
    } else {
      outcome.rows.push_back(failed_row(config));
      ++outcome.failed;
      outcome.errors.push_back(config_stem(config) + ": " + evaluation.error().message);
      log << "bench: " << describe(config) << " failed: " << evaluation.error().message << "\n";
    }
    progress.tick(describe(config));
  }
  outcome.outputs_written = write_outputs(options, outcome, log);
  print_summary(outcome.rows, log);
  if (options.ground_truth)
    log << "bench: ground truth: " << outcome.ground_truth_traced << " traced, " << outcome.ground_truth_from_cache
        << " from cache " << options.cache_dir.string() << "\n";
  log << "bench: configs=" << configs.size() << " ok=" << outcome.ok << " failed=" << outcome.failed
      << " out=" << options.out_dir.string() << "\n";
  return outcome;
}

}  // namespace penumbra::bench
