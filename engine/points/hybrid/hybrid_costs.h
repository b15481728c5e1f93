#pragma once
// The hybrid's cost constants (raster_or_points.h: HybridCosts) measured on
// one device: fitted from penumbra-bench's VIR rows (`--fit-costs FILE`),
// saved as a small JSON file, and loaded by the bench and the demo
// (`--vir-costs FILE`). A device with no file keeps HybridCosts' defaults
// (lavapipe's, and conservative about generation, see its comment).
#include <span>
#include <string>
#include <vector>

#include "core/result.h"
#include "points/hybrid/raster_or_points.h"

namespace penumbra::points {

// What one bench row says about the costs: the work of each pass and its
// median time. Texels are the model's own estimate (MeshPrice::texels summed
// over the meshes, per view), so the fitted constants price what the model
// sees.
struct CostSample {
  double views = 0.0;
  double raster_triangles = 0.0, raster_texels = 0.0, raster_ms = 0.0;  // vir_raster_meshes
  double point_triangles = 0.0, points = 0.0, point_texels = 0.0;
  double points_ms = 0.0;  // both sets' generation (vir_points_static + vir_points_dynamic)
  double splat_ms = 0.0;   // vir_splat
  double density = 1.5;    // VirSettings::density of the row
};

struct CostFit {
  HybridCosts costs;                  // fitted where the rows tell, else the defaults given
  std::vector<std::string> fitted;    // the constants the rows determined
  std::vector<std::string> kept;      // the others, each with the reason
  // Root-mean-square relative error of the fitted times over the rows used
  // (raster pass, generation, splat): how well the linear model explains them.
  double raster_error = 0.0, generation_error = 0.0, splat_error = 0.0;
  size_t rows = 0;                    // rows with any VIR work
};

// Least squares per pass, the constants never negative:
//   vir_raster_meshes = V (raster_triangles · raster_triangle_view + raster_texels · raster_texel)
//   generation        = point_triangles · generate_triangle + points · generate_point
//   vir_splat         = points · V · point_view
//   points_per_texel  = median of points / point_texels, scaled to density 1.5.
CostFit fit_hybrid_costs(std::span<const CostSample> samples, const HybridCosts& defaults = {});

// The file: {"schema": "penumbra-hybrid-costs/1", "device": ..., "costs": {name: ns, ...}, ...}.
// Loading names the file and the key of anything wrong (an unknown name, a
// negative or non-numeric price); missing constants keep the defaults.
Result<HybridCosts> load_hybrid_costs(const std::string& path, const HybridCosts& defaults = {});
Status save_hybrid_costs(const std::string& path, const CostFit& fit, const std::string& device);

}  // namespace penumbra::points
