#include "bench/fit_costs.h"

#include <cmath>

namespace penumbra::bench {
namespace {

// 0 for a value the row lacks (a pass that did not run, a column of another technique).
double value_of(const NamedValues& values, const std::string& name) {
  for (const auto& [key, value] : values)
    if (key == name) return std::isfinite(value) ? value : 0.0;
  return 0.0;
}

}  // namespace

bool cost_sample_of(const BenchRow& row, points::CostSample& sample) {
  if (!row.technique.starts_with("vir") || !std::isfinite(row.total_ms_median)) return false;
  const NamedValues& pass = row.pass_ms_median;
  const NamedValues& extra = row.extra;
  sample = {};
  sample.views = row.views;
  sample.raster_triangles = value_of(extra, "raster_triangles");
  sample.raster_texels = value_of(extra, "raster_texels");
  sample.raster_ms = value_of(pass, "vir_raster_meshes");
  sample.point_triangles = value_of(extra, "point_triangles");
  sample.points = value_of(extra, "points");
  sample.point_texels = value_of(extra, "point_texels");
  sample.points_ms = 0.0;  // every set's generation: vir_points_static and each character's vir_points_dynamic_<name>
  for (const auto& [name, ms] : pass)
    if (name.starts_with("vir_points_")) sample.points_ms += ms;
  sample.splat_ms = value_of(pass, "vir_splat");
  if (const double density = value_of(extra, "density"); density > 0.0) sample.density = density;
  return true;
}

Status write_fitted_costs(const std::string& path, const std::vector<BenchRow>& rows, const std::string& device,
                          std::ostream& log) {
  std::vector<points::CostSample> samples;
  for (const BenchRow& row : rows)
    if (points::CostSample s; cost_sample_of(row, s)) samples.push_back(s);
  const points::CostFit fit = points::fit_hybrid_costs(samples);
  if (fit.rows == 0) return Error{"penumbra-bench --fit-costs " + path + ": no VIR row ran (add --techniques vir)"};
  if (Status saved = points::save_hybrid_costs(path, fit, device); !saved) return saved;
  const points::HybridCosts& c = fit.costs;
  log << "bench: hybrid costs from " << fit.rows << " VIR rows (ns): raster_triangle_view " << c.raster_triangle_view
      << ", raster_texel " << c.raster_texel << ", point_view " << c.point_view << ", generate_triangle "
      << c.generate_triangle << ", generate_point " << c.generate_point << ", points_per_texel "
      << c.points_per_texel << "; relative rms error raster " << fit.raster_error << ", generation "
      << fit.generation_error << ", splat " << fit.splat_error << " -> " << path << "\n";
  for (const std::string& kept : fit.kept) log << "bench: hybrid costs: " << kept << "\n";
  return Ok{};
}

}  // namespace penumbra::bench
