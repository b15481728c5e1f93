// penumbra-bench: the soft-shadow benchmark (README.md). Exit status 0 when
// every configuration ran, 1 when any failed (with no GPU runner, all do), 2 on bad arguments.
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>

#include "bench/driver.h"
#include "bench/fit_costs.h"
#include "bench/runner.h"
#include "bench/sweep.h"

namespace {
constexpr int kExitUsage = 2;

// Stands in when no GPU runner can be made, so the run still ends the usual
// way: every configuration a failed row, the files written, the summary line.
class UnavailableRunner : public penumbra::bench::Runner {
 public:
  explicit UnavailableRunner(std::string message) : message_(std::move(message)) {}
  penumbra::Result<penumbra::bench::RunResult> run(const penumbra::bench::BenchConfig&) override {
    return penumbra::Error{message_};
  }

 private:
  std::string message_;
};
}  // namespace

int main(int argc, char** argv) {
  using namespace penumbra::bench;
  penumbra::Result<SweepOptions> options = parse_sweep_options(argc, argv);
  if (!options) {
    std::fprintf(stderr, "%s\n", options.error().message.c_str());
    return kExitUsage;
  }
  if (!options.value().help.empty()) {
    std::cout << options.value().help;
    return 0;
  }
  if (const std::string& costs = options.value().vir_costs; !costs.empty()) {
    if (auto loaded = penumbra::points::load_hybrid_costs(costs); !loaded) {
      std::fprintf(stderr, "penumbra-bench --vir-costs: %s\n", loaded.error().message.c_str());
      return kExitUsage;
    }
  }
  penumbra::Result<std::unique_ptr<Runner>> runner =
      make_gpu_runner(options.value().device, options.value().validate);
  if (!runner || !runner.value()) {
    const std::string message = runner ? "penumbra-bench: the GPU runner returned nothing" : runner.error().message;
    std::fprintf(stderr, "%s\n", message.c_str());
    UnavailableRunner unavailable(message);
    return run_benchmark(options.value(), unavailable, std::cout).exit_code();
  }
  const BenchmarkOutcome outcome = run_benchmark(options.value(), *runner.value(), std::cout);
  if (const std::string& fit = options.value().fit_costs; !fit.empty()) {
    if (penumbra::Status written = write_fitted_costs(fit, outcome.rows, runner.value()->device_name(), std::cout);
        !written) {
      std::fprintf(stderr, "%s\n", written.error().message.c_str());
      return 1;
    }
  }
  return outcome.exit_code();
}
