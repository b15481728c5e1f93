#include "bench/pareto.h"

#include <algorithm>
#include <cmath>

namespace penumbra::bench {
namespace {

bool measured(const BenchRow& row) { return std::isfinite(row.total_ms_median) && std::isfinite(row.rmse); }

bool dominates(const BenchRow& a, const BenchRow& b) {
  return a.total_ms_median <= b.total_ms_median && a.rmse <= b.rmse &&
         (a.total_ms_median < b.total_ms_median || a.rmse < b.rmse);
}

std::vector<size_t> front_of(const std::vector<BenchRow>& rows, const std::vector<size_t>& candidates) {
  std::vector<size_t> front;
  for (size_t i : candidates) {
    const bool beaten =
        std::any_of(candidates.begin(), candidates.end(), [&](size_t j) { return dominates(rows[j], rows[i]); });
    if (!beaten) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) {
    if (rows[a].total_ms_median != rows[b].total_ms_median) return rows[a].total_ms_median < rows[b].total_ms_median;
    if (rows[a].rmse != rows[b].rmse) return rows[a].rmse < rows[b].rmse;
    return a < b;
  });
  return front;
}

}  // namespace

std::vector<size_t> pareto_front(const std::vector<BenchRow>& rows) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (measured(rows[i])) candidates.push_back(i);
  }
  return front_of(rows, candidates);
}

std::vector<size_t> pareto_front(const std::vector<BenchRow>& rows, std::string_view technique) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (measured(rows[i]) && rows[i].technique == technique) candidates.push_back(i);
  }
  return front_of(rows, candidates);
}

}  // namespace penumbra::bench
