#pragma once
// The Pareto front of time against error: the configurations no other one
// beats on both (what is worth running at a given time budget).
#include <cstddef>
#include <string_view>
#include <vector>

#include "bench/bench_row.h"

namespace penumbra::bench {

// Indices of the rows no other row dominates (total_ms_median <= and rmse <=,
// one of them strictly <), sorted by time then rmse. Rows with a NaN time or
// rmse take no part. Equal rows are all kept.
std::vector<size_t> pareto_front(const std::vector<BenchRow>& rows);
// The same among the rows of one technique only (indices into `rows`).
std::vector<size_t> pareto_front(const std::vector<BenchRow>& rows, std::string_view technique);

}  // namespace penumbra::bench
