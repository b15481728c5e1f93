#pragma once
// penumbra-bench --fit-costs: the hybrid's cost constants (points/hybrid/hybrid_costs.h)
// fitted from a run's VIR rows and written to a file the bench and the demo
// load with --vir-costs.
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_row.h"
#include "core/result.h"
#include "points/hybrid/hybrid_costs.h"

namespace penumbra::bench {

// The row's work and pass times; false for rows that are not VIR's or failed.
bool cost_sample_of(const BenchRow& row, points::CostSample& sample);

// Fits, writes `path` and prints the constants with what was kept on `log`.
Status write_fitted_costs(const std::string& path, const std::vector<BenchRow>& rows, const std::string& device,
                          std::ostream& log);

}  // namespace penumbra::bench
