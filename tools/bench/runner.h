#pragma once
// What the benchmark asks of a renderer: render one configuration, time it, and hand back its
// visibility image plus everything the ground truth needs (the same camera, light, light samples
// and geometry the GPU saw). All positions are relative to the camera (world minus the camera
// position), as the GPU's own data are, so that scenes far from the origin keep their precision.
//
// Contract the driver relies on (it checks these and fails the configuration, not the run):
// - visibility is config.width x config.height, camera.width/height the same;
// - visibility is 0 wherever receiver_mask is 0 (the VisibilityImage convention);
// - positions/indices are a camera-relative triangle soup (indices.size() % 3 == 0, each index
//   < positions.size()), posed at config.time_s exactly as the GPU drew it;
// - light_samples is not empty: the V points the technique rendered its shadow maps from
//   (PCSS: the one point of its single map, normally the light's centre);
// - one entry in total_ms and in every PassTimes::ms per timed frame.
// A configuration the device cannot run (too many views, too large a map) is an Error, not a crash.
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>
#include <glm/glm.hpp>
#include "core/result.h"
#include "groundtruth/visibility.h"
#include "metrics/visibility_image.h"
namespace penumbra::bench {
struct BenchConfig {
  std::string scene_path;
  std::string technique;          // "mvr", "mvr_layered", "pcss", ...
  uint32_t views = 32;            // V (PCSS: 1)
  uint32_t res = 1024;            // shadow-map resolution R
  uint32_t pcss_blocker_samples = 16;
  uint32_t pcss_filter_samples = 16;
  uint32_t width = 480, height = 270;   // visibility grid = render size
  uint32_t warmup_frames = 3;
  uint32_t timed_frames = 5;
  double time_s = 0.5;            // animation time the scene is frozen at
  // Bias overrides; NaN keeps the engine's defaults (render::ShadowSettings).
  double normal_offset_texels = std::numeric_limits<double>::quiet_NaN();
  double slope_bias = std::numeric_limits<double>::quiet_NaN();
  double depth_bias = std::numeric_limits<double>::quiet_NaN();
  // VIR: the splat method (serial, partial:K, parallel, gs; "+acc" adds the
  // accumulation buffer to serial and partial) and the point generator
  // (compute, raster). Points are made again every timed frame.
  std::string splat = "parallel";
  std::string vir_generator = "compute";
  // VIR tuning, name=value: density, conservative, centre_rate, culling, cull_cell, levels, lod.
  std::vector<std::string> vir_set;
  bool holes = true;          // VIR: also render MVR's maps of the frame and count texels VIR leaves empty
  bool native_splat = false;  // VIR: time a multithreaded C++ splat of the same points into the same buffers
  std::string vir_costs;      // VIR: a hybrid cost file (points/hybrid/hybrid_costs.h); empty: the defaults
};
struct PassTimes { std::string pass; std::vector<double> ms; };   // one entry per timed frame
struct RunResult {
  std::vector<PassTimes> passes;       // in execution order
  std::vector<double> total_ms;        // per timed frame: sum of the frame's GPU pass times
  metrics::VisibilityImage visibility; // GPU result, width x height, mask = pixels the GPU shaded (not sky)
  groundtruth::Camera camera;          // the camera that made it
  groundtruth::RectLight light;        // the area light
  std::vector<glm::vec3> light_samples;// the V positions the technique used (matched ground truth)
  std::vector<glm::vec3> positions;    // camera-relative triangles at time_s (CPU twin of skinning)
  std::vector<uint32_t> indices;
  uint64_t triangles = 0;
  std::string clock;                   // which clock timed the passes ("gpu-timestamp", ...)
  std::vector<std::pair<std::string, double>> extra;  // technique-specific columns (VIR: points, holes, ...)
};
class Runner {
 public:
  virtual ~Runner() = default;
  virtual Result<RunResult> run(const BenchConfig& config) = 0;
  virtual std::string device_name() const { return "unknown"; }  // as the driver names it
};
// Made by the GPU side (gpu_runner.cpp, not yours): nullptr + message on failure.
Result<std::unique_ptr<Runner>> make_gpu_runner(const std::string& device_name, bool validate);
}
