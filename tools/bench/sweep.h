#pragma once
// The benchmark's command line and the configurations it asks for: scenes x
// techniques x views x shadow-map resolutions x PCSS sample counts.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "bench/runner.h"
#include "core/result.h"

namespace penumbra::bench {

struct SweepOptions {
  std::vector<std::string> scenes;      // paths; `ladder` already expanded
  std::vector<std::string> techniques;  // "mvr", "pcss", ...
  std::vector<uint32_t> views;          // V, for the multi-view techniques
  std::vector<uint32_t> res;            // shadow-map resolutions
  std::vector<uint32_t> pcss_samples;   // blocker = filter sample count, for PCSS
  uint32_t frames = 5;                  // timed frames per configuration
  uint32_t warmup = 3;
  uint32_t width = 480, height = 270;   // render size = visibility grid
  uint32_t gt_strata = 64;              // converged ground truth: N x N samples per pixel
  double time_s = 0.5;
  // Bias overrides (NaN: the engine's defaults, render::ShadowSettings).
  double normal_offset_texels = std::numeric_limits<double>::quiet_NaN();
  double slope_bias = std::numeric_limits<double>::quiet_NaN();
  double depth_bias = std::numeric_limits<double>::quiet_NaN();
  std::filesystem::path out_dir = "bench-out";
  std::filesystem::path cache_dir;      // ground-truth cache; <out_dir>/gt-cache unless --cache
  std::string device;                   // empty: the runner's choice
  bool validate = false;
  bool ground_truth = true;             // false: --no-ground-truth, every error column NaN
  bool quick = false;
  std::vector<std::string> splats{"parallel"};       // VIR splat methods (--splat)
  std::vector<std::string> vir_generators{"compute"};  // VIR point generators (--vir)
  std::vector<std::string> vir_set;  // --vir-set name=value, for every VIR configuration
  bool holes = true;          // VIR: count holes against MVR's maps of the same frame
  bool native_splat = false;  // VIR: time the C++ splat of the same points
  std::string vir_costs;      // VIR: the hybrid's cost constants from this file (points/hybrid/hybrid_costs.h)
  std::string fit_costs;      // VIR: fit the hybrid's cost constants from this run's rows, written here
  // Non-empty when --help was asked for: print it and exit 0, run nothing.
  std::string help;
};

// PCSS and its variants ("pcss", "pcss_*") render one view and take sample
// counts; every other technique takes a view count and no sample counts.
bool is_pcss(std::string_view technique);

// serial, partial:K (K >= 1), parallel, gs; serial and partial:K may end in +acc.
bool valid_splat(std::string_view splat);

// Scene list as given, with `ladder` replaced by <ladder_dir>/scene_{10k,100k,500k,2m}.glb.
// Error when a ladder file or a named scene does not exist.
Result<std::vector<std::string>> expand_scene_list(const std::vector<std::string>& scenes,
                                                   const std::filesystem::path& ladder_dir);

// Parses and checks the command line (see README.md). Errors are one line,
// for exit status 2. The ladder lives in PENUMBRA_LADDER_DIR unless given.
Result<SweepOptions> parse_sweep_options(int argc, const char* const* argv);
Result<SweepOptions> parse_sweep_options(int argc, const char* const* argv, const std::filesystem::path& ladder_dir);

// Every configuration, in a fixed order: scene, technique (as listed), then
// views then res for multi-view techniques, res then samples for PCSS (whose
// views is 1 and which appears once per res x samples whatever --views says).
std::vector<BenchConfig> expand_sweep(const SweepOptions& options);

// "scene_10k" for ".../scene_10k.glb": the name rows and image files use.
std::string scene_name(const std::string& scene_path);

}  // namespace penumbra::bench
