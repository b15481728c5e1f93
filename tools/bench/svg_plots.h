#pragma once
// Hand-written SVG plots of benchmark rows (no plotting library). Points with
// a NaN coordinate are skipped; zero values on a log axis sit at its floor.
#include <string>
#include <vector>

#include "bench/bench_row.h"
#include "core/result.h"

namespace penumbra::bench {

// Time against error: x = total_ms_median (log when it spans > 10x), y = rmse.
// One colour and marker per technique, each point labelled with V and res,
// each technique's Pareto front as a dashed step line, the overall front solid.
std::string pareto_svg(const std::vector<BenchRow>& rows);
// Scaling: x = triangles (log), y = total_ms_median, one line per
// technique + views series.
std::string time_vs_triangles_svg(const std::vector<BenchRow>& rows);

Status write_pareto_svg(const std::string& path, const std::vector<BenchRow>& rows);
Status write_time_vs_triangles_svg(const std::string& path, const std::vector<BenchRow>& rows);

}  // namespace penumbra::bench
