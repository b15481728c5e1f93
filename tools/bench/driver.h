#pragma once
// The benchmark loop: every configuration of the sweep through a Runner,
// measured, written out (README.md lists the files) and summarised. The
// executable only parses the command line and makes the GPU runner, so tests
// drive this with a fake runner.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_row.h"
#include "bench/runner.h"
#include "bench/sweep.h"

namespace penumbra::bench {

struct BenchmarkOutcome {
  std::vector<BenchRow> rows;       // one per configuration, in sweep order
  size_t ok = 0;                    // configurations that ran and were measured
  size_t failed = 0;                // runner or evaluation errors (rows of NaN, extra error = 1)
  std::vector<std::string> errors;  // "<config stem>: <message>", one per failure
  // Ground-truth images (converged + matched) read from the cache / traced.
  size_t ground_truth_from_cache = 0;
  size_t ground_truth_traced = 0;
  // false when results.csv, results.json or a plot could not be written.
  bool outputs_written = true;
  int exit_code() const { return failed == 0 && outputs_written ? 0 : 1; }
};

// Runs the sweep; progress on stderr, log lines, the summary table and the
// final `bench: configs=N ok=K failed=F out=DIR` line on `log`.
BenchmarkOutcome run_benchmark(const SweepOptions& options, Runner& runner, std::ostream& log);

// The short table: scene, technique, V, R, total ms median, rmse, noise floor.
void print_summary(const std::vector<BenchRow>& rows, std::ostream& out);

}  // namespace penumbra::bench
