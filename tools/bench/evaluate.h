#pragma once
// Turning one GPU run into a benchmark row: frame-time statistics, and the
// visibility error against ray-traced ground truth (converged = the true
// soft shadow; matched = the same light samples the technique used, so what
// is left is the shadow-map error alone). Writes the images of README.md.
#include <set>
#include <string>

#include "bench/bench_row.h"
#include "bench/runner.h"
#include "bench/sweep.h"
#include "core/result.h"

namespace penumbra::bench {

// |error| at which the false-colour error maps saturate (pure red / blue).
inline constexpr float kErrorMapSaturation = 0.25f;

struct Evaluation {
  BenchRow row;
  // Whether the ground truth was read from the cache (both images) rather
  // than traced; both false without ground truth.
  bool converged_from_cache = false;
  bool matched_from_cache = false;
};

// The row of a configuration that did not run: its identity, NaN everywhere
// else, extra `error` = 1 (the message goes to the log and errors.txt).
BenchRow failed_row(const BenchConfig& config);

// `<scene>_<technique>_v<V>_r<R>[_s<S>]` (the _s part for PCSS): image file stem.
std::string config_stem(const BenchConfig& config);

// Checks the run against the Runner contract (runner.h), then measures it.
// `references_written` holds the scenes whose reference images this run of
// the benchmark has written already (once per scene and camera).
Result<Evaluation> evaluate_run(const BenchConfig& config, const RunResult& run, const SweepOptions& options,
                                std::set<std::string>& references_written);

// Median of a non-empty list (mean of the middle two for an even count).
double median(std::vector<double> values);

}  // namespace penumbra::bench
