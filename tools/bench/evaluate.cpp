#include "bench/evaluate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <glm/geometric.hpp>

#include "groundtruth/cache.h"
#include "groundtruth/embree_scene.h"
#include "groundtruth/visibility.h"
#include "metrics/error_stats.h"
#include "metrics/pfm.h"
#include "metrics/png.h"

namespace penumbra::bench {
namespace {

namespace fs = std::filesystem;
using groundtruth::CachedImage;
using metrics::VisibilityImage;

// The runner is another team's code: a broken contract fails this
// configuration with a message instead of asserting inside Embree or metrics.
Status check_run(const BenchConfig& config, const RunResult& run) {
  const VisibilityImage& image = run.visibility;
  if (image.width != config.width || image.height != config.height)
    return Error{"runner returned a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                 " visibility image for a " + std::to_string(config.width) + "x" + std::to_string(config.height) +
                 " grid"};
  if (image.visibility.size() != image.pixel_count() || image.receiver_mask.size() != image.pixel_count())
    return Error{"runner returned a visibility image whose arrays do not hold width x height values"};
  if (run.camera.width != config.width || run.camera.height != config.height)
    return Error{"runner returned a camera whose size differs from the grid"};
  if (run.total_ms.empty()) return Error{"runner returned no timed frames"};
  for (const PassTimes& pass : run.passes)
    if (pass.ms.size() != run.total_ms.size())
      return Error{"runner returned " + std::to_string(pass.ms.size()) + " times for pass " + pass.pass + " but " +
                   std::to_string(run.total_ms.size()) + " frames"};
  if (run.light_samples.empty()) return Error{"runner returned no light samples"};
  const groundtruth::RectLight& light = run.light;
  // The tolerance render_converged asserts with (groundtruth/visibility.cpp).
  constexpr float kTolerance = 1e-4f;
  if (!(std::abs(glm::length(light.axis_u) - 1.0f) < kTolerance &&
        std::abs(glm::length(light.axis_v) - 1.0f) < kTolerance &&
        std::abs(glm::dot(light.axis_u, light.axis_v)) < kTolerance))
    return Error{"runner returned a light whose axes are not unit length and orthogonal (within 1e-4)"};
  if (!(light.half_width >= 0.0f && light.half_height >= 0.0f))
    return Error{"runner returned a light with a negative half size"};
  if (run.indices.empty() || run.indices.size() % 3 != 0)
    return Error{"runner returned " + std::to_string(run.indices.size()) + " indices (not whole triangles)"};
  for (uint32_t index : run.indices)
    if (index >= run.positions.size())
      return Error{"runner returned index " + std::to_string(index) + " past its " +
                   std::to_string(run.positions.size()) + " positions"};
  return Ok{};
}

// Embree scene and primary hits, built only when some ground truth misses the cache.
class LazyTrace {
 public:
  explicit LazyTrace(const RunResult& run) : run_(run) {}
  const groundtruth::EmbreeScene& scene() {
    build();
    return *scene_;
  }
  // The receivers' mask without silhouette pixels: on a depth discontinuity
  // the comparison would measure coverage (which surface a rasterizer and a
  // ray through the pixel centre pick), not shadows. Primary rays only, so it
  // is computed even when both references come from the cache.
  const std::vector<uint8_t>& comparable() {
    build();
    if (comparable_.empty()) {
      groundtruth::Receivers copy = receivers_;
      groundtruth::exclude_silhouettes(copy, run_.camera.position);
      comparable_ = std::move(copy.mask);
    }
    return comparable_;
  }
  const groundtruth::Receivers& receivers() {
    build();
    return receivers_;
  }

 private:
  void build() {
    if (scene_) return;
    scene_ = std::make_unique<groundtruth::EmbreeScene>();
    scene_->add_mesh(run_.positions, run_.indices);
    scene_->commit();
    receivers_ = groundtruth::trace_receivers(*scene_, run_.camera);
  }
  const RunResult& run_;
  std::unique_ptr<groundtruth::EmbreeScene> scene_;
  groundtruth::Receivers receivers_;
  std::vector<uint8_t> comparable_;
};

struct Converged {
  VisibilityImage image;
  groundtruth::NoiseFloor noise;
  bool from_cache = false;
};

// The cache stores images only, so the noise floor gets its own entry: a 2x1
// image (half_vs_half_rmse, full_estimate_error) under the converged key with a
// prefix. If the image is cached but that entry is missing (an older cache),
// the converged image is traced again for its noise: the estimate is
// deterministic, so the figure is the one that image really has.
Result<Converged> converged_ground_truth(const RunResult& run, const SweepOptions& options, LazyTrace& trace,
                                         uint64_t geometry, double time) {
  groundtruth::ConvergedOptions converged_options;
  converged_options.strata_per_axis = options.gt_strata;
  const std::string key = groundtruth::describe_converged(geometry, run.camera, time, run.light, converged_options);
  std::optional<groundtruth::NoiseFloor> traced_noise;
  auto trace_converged = [&] {
    groundtruth::GroundTruth truth =
        groundtruth::render_converged(trace.scene(), trace.receivers(), run.light, converged_options);
    traced_noise = truth.noise;
    return truth.image;
  };
  Result<CachedImage> image = groundtruth::cached_ground_truth(options.cache_dir, key, trace_converged);
  if (!image) return image.error();
  Result<CachedImage> noise = groundtruth::cached_ground_truth(
      options.cache_dir, "penumbra-bench noise-floor v1\n" + key, [&] {
        if (!traced_noise) trace_converged();
        VisibilityImage values;
        values.width = 2;
        values.height = 1;
        values.visibility = {static_cast<float>(traced_noise->half_vs_half_rmse),
                             static_cast<float>(traced_noise->full_estimate_error)};
        values.receiver_mask = {1, 1};
        return values;
      });
  if (!noise) return noise.error();
  Converged converged{std::move(image.value().image), {}, image.value().from_cache};
  converged.noise.half_vs_half_rmse = noise.value().image.visibility.at(0);
  converged.noise.full_estimate_error = noise.value().image.visibility.at(1);
  return converged;
}

// Pixels both the GPU and the ray tracer see a receiver in, away from
// silhouettes. Pixels only one of them sees are not shadow error; they are
// counted apart (mask_mismatch_rate) so a wrong camera still shows.
struct SharedMask {
  std::vector<uint8_t> mask;
  double mismatch_rate = 0.0;  // pixels in exactly one mask / pixels in either
};

SharedMask shared_mask(const VisibilityImage& gpu, const VisibilityImage& reference,
                       const std::vector<uint8_t>& comparable) {
  SharedMask shared;
  shared.mask.resize(gpu.pixel_count());
  size_t either = 0, one = 0;
  for (size_t i = 0; i < gpu.pixel_count(); ++i) {
    const bool a = gpu.receiver_mask[i] != 0, b = reference.receiver_mask[i] != 0;
    shared.mask[i] = a && b && comparable[i];
    either += a || b;
    one += a != b;
  }
  shared.mismatch_rate = either ? static_cast<double>(one) / static_cast<double>(either) : 0.0;
  return shared;
}

metrics::ErrorStats compare(const VisibilityImage& gpu, const VisibilityImage& reference, const SharedMask& shared) {
  return metrics::compare_visibility(gpu.width, gpu.height, gpu.visibility, reference.visibility, shared.mask);
}

double or_nan(const metrics::RegionStats& region, double value) {
  return region.pixel_count ? value : kNotMeasured;
}

Status write_images(const BenchConfig& config, const RunResult& run, const Converged* converged,
                    const SweepOptions& options, std::set<std::string>& references_written) {
  const fs::path dir = options.out_dir / "images";
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return Error{dir.string() + ": cannot create: " + error.message()};
  const std::string stem = (dir / config_stem(config)).string();
  if (Status s = metrics::write_visibility_pfm(stem + ".pfm", run.visibility); !s) return s;
  if (!converged) return Ok{};
  if (Status s = metrics::write_error_map_png(stem + "_error.png", run.visibility, converged->image,
                                              kErrorMapSaturation);
      !s)
    return s;
  const std::string scene = scene_name(config.scene_path);
  if (!references_written.insert(scene).second) return Ok{};
  const std::string reference = (dir / (scene + "_reference")).string();
  if (Status s = metrics::write_visibility_pfm(reference + ".pfm", converged->image); !s) return s;
  return metrics::write_visibility_png(reference + ".png", converged->image);
}

void fill_times(const RunResult& run, BenchRow& row) {
  row.frames = static_cast<uint32_t>(run.total_ms.size());
  row.total_ms_median = median(run.total_ms);
  row.total_ms_min = *std::min_element(run.total_ms.begin(), run.total_ms.end());
  row.total_ms_max = *std::max_element(run.total_ms.begin(), run.total_ms.end());
  for (const PassTimes& pass : run.passes) row.pass_ms_median.emplace_back(pass.pass, median(pass.ms));
}

// The technique's own cost: its shadow-map pass and the resolve, per frame,
// without the depth prepass, shading and readbacks every technique shares.
double shadow_ms_median(const RunResult& run) {
  std::vector<double> per_frame(run.total_ms.size(), 0.0);
  for (const PassTimes& pass : run.passes) {
    const bool shadow = pass.pass.rfind("mvr", 0) == 0 || pass.pass.rfind("pcss", 0) == 0 ||
                        pass.pass.rfind("vir", 0) == 0 || pass.pass == "shadow_resolve";
    if (!shadow) continue;
    for (size_t f = 0; f < per_frame.size() && f < pass.ms.size(); ++f) per_frame[f] += pass.ms[f];
  }
  return per_frame.empty() ? kNotMeasured : median(per_frame);
}

BenchRow identity_row(const BenchConfig& config) {
  BenchRow row;
  row.scene = scene_name(config.scene_path);
  row.technique = config.technique;
  // VIR's variants get their own name, so tables and plots keep them apart.
  if (config.technique == "vir") {
    if (config.splat != "parallel") row.technique += "_" + config.splat;
    if (config.vir_generator != "compute") row.technique += "_" + config.vir_generator;
    for (const std::string& assignment : config.vir_set)
      if (assignment == "hybrid=1") row.technique += "_hybrid";
      else if (assignment.starts_with("resolve_stride=")) row.technique += "_s" + assignment.substr(15);
  }
  row.views = config.views;
  row.res = config.res;
  return row;
}

}  // namespace

double median(std::vector<double> values) {
  PENUMBRA_ASSERT(!values.empty(), "median of no values");
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle), values.end());
  const double upper = values[middle];
  if (values.size() % 2) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return 0.5 * (lower + upper);
}

std::string config_stem(const BenchConfig& config) {
  std::string stem = scene_name(config.scene_path) + "_" + config.technique + "_v" + std::to_string(config.views) +
                     "_r" + std::to_string(config.res);
  if (is_pcss(config.technique)) stem += "_s" + std::to_string(config.pcss_filter_samples);
  return stem;
}

BenchRow failed_row(const BenchConfig& config) {
  BenchRow row = identity_row(config);
  if (is_pcss(config.technique)) row.extra.emplace_back("pcss_samples", config.pcss_filter_samples);
  row.extra.emplace_back("error", 1.0);
  return row;
}

Result<Evaluation> evaluate_run(const BenchConfig& config, const RunResult& run, const SweepOptions& options,
                                std::set<std::string>& references_written) {
  if (Status valid = check_run(config, run); !valid) return valid.error();
  Evaluation evaluation;
  BenchRow& row = evaluation.row;
  row = identity_row(config);
  row.triangles = run.triangles ? run.triangles : run.indices.size() / 3;
  fill_times(run, row);

  std::optional<Converged> converged;
  if (options.ground_truth) {
    LazyTrace trace(run);
    const uint64_t geometry = groundtruth::hash_geometry(run.positions, run.indices);
    Result<Converged> truth = converged_ground_truth(run, options, trace, geometry, config.time_s);
    if (!truth) return truth.error();
    converged = std::move(truth).value();
    const std::string matched_key =
        groundtruth::describe_matched(geometry, run.camera, config.time_s, run.light_samples);
    Result<CachedImage> matched = groundtruth::cached_ground_truth(options.cache_dir, matched_key, [&] {
      return groundtruth::render_matched(trace.scene(), trace.receivers(), run.light_samples).image;
    });
    if (!matched) return matched.error();
    evaluation.converged_from_cache = converged->from_cache;
    evaluation.matched_from_cache = matched.value().from_cache;

    const SharedMask shared = shared_mask(run.visibility, converged->image, trace.comparable());
    const metrics::ErrorStats main = compare(run.visibility, converged->image, shared);
    const metrics::ErrorStats vs_matched = compare(run.visibility, matched.value().image, shared);
    const metrics::RegionStats& all = main.receivers;
    if (all.pixel_count) {
      row.rmse = all.rmse;
      row.mae = all.mae;
      row.p99 = all.p99_abs;
      row.max_err = all.max_abs;
      row.bad_px_rate = all.bad_rate;
    }
    row.extra = {
        {"noise_floor", converged->noise.full_estimate_error},
        {"rmse_matched", or_nan(vs_matched.receivers, vs_matched.receivers.rmse)},
        {"max_err_matched", or_nan(vs_matched.receivers, vs_matched.receivers.max_abs)},
        {"penumbra_rmse", or_nan(main.penumbra, main.penumbra.rmse)},
        {"penumbra_bad_px_rate", or_nan(main.penumbra, main.penumbra.bad_rate)},
        {"leak_rate", or_nan(all, all.light_leak_rate)},
        {"overshadow_rate", or_nan(all, all.over_shadow_rate)},
        {"mask_mismatch_rate", shared.mismatch_rate},
        // A point light is traced with one exact ray per pixel whatever the strata.
        {"gt_spp", run.light.is_point() ? 1.0 : static_cast<double>(options.gt_strata) * options.gt_strata},
    };
  }
  row.extra.emplace_back("shadow_ms_median", shadow_ms_median(run));
  row.extra.insert(row.extra.end(), run.extra.begin(), run.extra.end());
  if (is_pcss(config.technique)) row.extra.emplace_back("pcss_samples", config.pcss_filter_samples);
  if (Status written = write_images(config, run, converged ? &*converged : nullptr, options, references_written);
      !written)
    return written.error();
  return evaluation;
}

}  // namespace penumbra::bench
