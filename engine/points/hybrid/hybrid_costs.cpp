#include "points/hybrid/hybrid_costs.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

#include <nlohmann/json.hpp>

namespace penumbra::points {
namespace {

constexpr const char* kSchema = "penumbra-hybrid-costs/1";

// Every constant by its name in the file.
std::vector<std::pair<const char*, double HybridCosts::*>> constants() {
  return {{"raster_triangle_view", &HybridCosts::raster_triangle_view},
          {"raster_texel", &HybridCosts::raster_texel},
          {"point_view", &HybridCosts::point_view},
          {"generate_triangle", &HybridCosts::generate_triangle},
          {"generate_point", &HybridCosts::generate_point},
          {"points_per_texel", &HybridCosts::points_per_texel}};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// y ≈ a x1 + b x2 with a, b >= 0 (the best of the two-term fit and each
// one-term fit when the two-term one goes negative or is singular).
struct LinearFit {
  double a = 0.0, b = 0.0;
  bool ok = false;
};
struct Term {
  double x1, x2, y;
};

double squared_error(std::span<const Term> terms, double a, double b) {
  double sum = 0.0;
  for (const Term& t : terms) sum += (a * t.x1 + b * t.x2 - t.y) * (a * t.x1 + b * t.x2 - t.y);
  return sum;
}

LinearFit fit_two(std::span<const Term> terms) {
  double s11 = 0.0, s12 = 0.0, s22 = 0.0, s1y = 0.0, s2y = 0.0;
  for (const Term& t : terms) {
    s11 += t.x1 * t.x1;
    s12 += t.x1 * t.x2;
    s22 += t.x2 * t.x2;
    s1y += t.x1 * t.y;
    s2y += t.x2 * t.y;
  }
  std::vector<LinearFit> candidates;
  const double det = s11 * s22 - s12 * s12;
  if (terms.size() >= 2 && det > 1e-9 * s11 * s22) {
    const LinearFit both{(s1y * s22 - s2y * s12) / det, (s2y * s11 - s1y * s12) / det, true};
    if (both.a >= 0.0 && both.b >= 0.0) candidates.push_back(both);
  }
  if (s11 > 0.0) candidates.push_back({std::max(0.0, s1y / s11), 0.0, true});
  if (s22 > 0.0) candidates.push_back({0.0, std::max(0.0, s2y / s22), true});
  LinearFit best;
  double best_error = 0.0;
  for (const LinearFit& c : candidates) {
    const double e = squared_error(terms, c.a, c.b);
    if (!best.ok || e < best_error) {
      best = c;
      best_error = e;
    }
  }
  return best;
}

double relative_rms(std::span<const Term> terms, double a, double b) {
  if (terms.empty()) return 0.0;
  double sum = 0.0;
  for (const Term& t : terms) {
    const double r = (a * t.x1 + b * t.x2 - t.y) / t.y;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(terms.size()));
}

void fit_pair(std::span<const Term> terms, const char* first, double& a, const char* second, double& b,
              double& error, CostFit& fit) {
  if (terms.empty()) {
    fit.kept.push_back(std::string(first) + ", " + second + ": no row did that work");
    return;
  }
  const LinearFit f = fit_two(terms);
  if (!f.ok) {
    fit.kept.push_back(std::string(first) + ", " + second + ": the rows do not determine them");
    return;
  }
  a = f.a;
  b = f.b;
  error = relative_rms(terms, a, b);
  fit.fitted.push_back(first);
  fit.fitted.push_back(second);
  if (terms.size() < 3)
    fit.kept.push_back(std::string(first) + ", " + second + ": fitted from " + std::to_string(terms.size()) +
                       " rows only (two unknowns: vary V, R or the scene for a sound fit)");
}

}  // namespace

CostFit fit_hybrid_costs(std::span<const CostSample> samples, const HybridCosts& defaults) {
  CostFit fit;
  fit.costs = defaults;
  std::vector<Term> raster, generation;
  std::vector<double> splat, per_texel;
  std::vector<Term> splat_terms;
  for (const CostSample& s : samples) {
    if (!(s.views > 0.0)) continue;
    const bool any = s.raster_triangles > 0.0 || s.point_triangles > 0.0;
    fit.rows += any ? 1 : 0;
    if (s.raster_triangles > 0.0 && s.raster_ms > 0.0)
      raster.push_back({s.raster_triangles, s.raster_texels, s.raster_ms * 1e6 / s.views});
    if (s.point_triangles > 0.0 && s.points_ms > 0.0) generation.push_back({s.point_triangles, s.points, s.points_ms * 1e6});
    if (s.points > 0.0 && s.splat_ms > 0.0) {
      splat.push_back(s.splat_ms * 1e6 / (s.points * s.views));
      splat_terms.push_back({s.points * s.views, 0.0, s.splat_ms * 1e6});
    }
    if (s.points > 0.0 && s.point_texels > 0.0 && s.density > 0.0)
      per_texel.push_back(s.points / s.point_texels * (1.5 / s.density) * (1.5 / s.density));
  }
  fit_pair(raster, "raster_triangle_view", fit.costs.raster_triangle_view, "raster_texel", fit.costs.raster_texel,
           fit.raster_error, fit);
  fit_pair(generation, "generate_triangle", fit.costs.generate_triangle, "generate_point", fit.costs.generate_point,
           fit.generation_error, fit);
  if (splat.empty()) {
    fit.kept.push_back("point_view: no row splatted points");
  } else {
    fit.costs.point_view = median(splat);
    fit.splat_error = relative_rms(splat_terms, fit.costs.point_view, 0.0);
    fit.fitted.push_back("point_view");
  }
  if (per_texel.empty()) {
    fit.kept.push_back("points_per_texel: no row had point meshes");
  } else {
    fit.costs.points_per_texel = median(per_texel);
    fit.fitted.push_back("points_per_texel");
  }
  return fit;
}

Result<HybridCosts> load_hybrid_costs(const std::string& path, const HybridCosts& defaults) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open the hybrid cost file"};
  nlohmann::json file;
  try {
    in >> file;
  } catch (const nlohmann::json::exception& e) {
    return Error{path + ": not JSON: " + e.what()};
  }
  if (!file.is_object() || file.value("schema", std::string()) != kSchema)
    return Error{path + ": schema: expected \"" + std::string(kSchema) + "\""};
  if (!file.contains("costs") || !file["costs"].is_object()) return Error{path + ": costs: expected an object"};
  HybridCosts costs = defaults;
  const auto names = constants();
  for (const auto& [key, value] : file["costs"].items()) {
    const auto named = std::find_if(names.begin(), names.end(), [&](const auto& c) { return key == c.first; });
    if (named == names.end()) return Error{path + ": costs." + key + ": not a hybrid cost constant"};
    // 0 is a price a fit can find (a pass too cheap to measure), negative is not.
    if (!value.is_number() || !(value.get<double>() >= 0.0) || !std::isfinite(value.get<double>()))
      return Error{path + ": costs." + key + ": expected a number of nanoseconds, 0 or more"};
    costs.*(named->second) = value.get<double>();
  }
  return costs;
}

Status save_hybrid_costs(const std::string& path, const CostFit& fit, const std::string& device) {
  nlohmann::json file;
  file["schema"] = kSchema;
  file["device"] = device;
  for (const auto& [name, member] : constants()) file["costs"][name] = fit.costs.*member;
  file["fitted"] = fit.fitted;
  file["kept"] = fit.kept;
  file["rows"] = fit.rows;
  file["relative_rms_error"] = {
      {"raster", fit.raster_error}, {"generation", fit.generation_error}, {"splat", fit.splat_error}};
  std::ofstream out(path);
  if (!out) return Error{path + ": cannot write the hybrid cost file"};
  out << file.dump(2) << "\n";
  if (!out) return Error{path + ": write failed"};
  return Ok{};
}

}  // namespace penumbra::points
