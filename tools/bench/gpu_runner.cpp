// The benchmark's renderer: one render::FrameLoop per configuration, offscreen
// at the grid size, with the scene frozen at config.time_s (the first frame
// poses it; then the clips pause, so every timed frame draws the geometry the
// ground truth traces and no skin pass is timed).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <set>

#include <glm/gtc/type_ptr.hpp>

#include "bench/runner.h"
#include "core/log.h"
#include "points/hybrid/hybrid_costs.h"
#include "gpu/device.h"
#include "render/asset_scene.h"
#include "frame/frame_loop.h"
#include "render/shadow_settings_schema.h"
#include "render/sky.h"
#include "splat_native/native_splat.h"

namespace penumbra::bench {
namespace {

Result<render::ShadowSettings> settings_for(const BenchConfig& config) {
  // mvr_outline: MVR drawing each mesh's raster outline, as VIR's hybrid
  // does its raster meshes (render/mesh_outline.h).
  const bool outlines = config.technique == "mvr_outline";
  auto technique = render::parse_shadow_technique(outlines ? std::string("mvr") : config.technique);
  if (!technique) return technique.error();
  render::ShadowSettings settings;
  settings.technique = technique.value();
  settings.mvr_outlines = outlines;
  settings.views = config.views;
  settings.resolution = config.res;
  settings.pcss_blocker_samples = config.pcss_blocker_samples;
  settings.pcss_filter_samples = config.pcss_filter_samples;
  if (std::isfinite(config.normal_offset_texels)) settings.normal_offset_texels = static_cast<float>(config.normal_offset_texels);
  if (std::isfinite(config.slope_bias)) settings.slope_bias = static_cast<float>(config.slope_bias);
  if (std::isfinite(config.depth_bias)) settings.depth_bias = static_cast<float>(config.depth_bias);
  if (std::isfinite(config.normal_offset_texels)) settings.vir.normal_offset_texels = static_cast<float>(config.normal_offset_texels);
  if (std::isfinite(config.depth_bias)) settings.vir.depth_bias = static_cast<float>(config.depth_bias);
  render::VirSettings& vir = settings.vir;
  vir.cache_points = false;  // time generation every frame, as if everything moved
  std::string splat = config.splat;
  if (splat.size() > 4 && splat.ends_with("+acc")) {
    vir.accumulate = true;
    splat.resize(splat.size() - 4);
  }
  if (splat.size() > 4 && splat.ends_with("+buf")) {
    vir.splat_buffer = true;
    splat.resize(splat.size() - 4);
  }
  if (splat == "serial") vir.splat = render::SplatMethod::Serial;
  else if (splat == "gs") vir.splat = render::SplatMethod::GeometryShader;
  else if (splat.starts_with("partial:")) {
    vir.splat = render::SplatMethod::Partial;
    vir.views_per_traversal = static_cast<uint32_t>(std::stoul(splat.substr(8)));
  } else if (splat != "parallel") return Error{"penumbra-bench: unknown splat method " + config.splat};
  if (config.vir_generator == "raster") vir.generator = render::PointGenerator::Raster;
  if (!config.vir_costs.empty()) {
    auto costs = points::load_hybrid_costs(config.vir_costs, vir.costs);
    if (!costs) return costs.error();
    vir.costs = costs.value();
  }
  // VIR's settings by their names in the settings table (render/shadow_settings_schema.h), "vir." implied.
  for (const std::string& assignment : config.vir_set)
    if (Status set = render::apply_shadow_assignment(settings, assignment, "vir."); !set)
      return Error{"penumbra-bench: --vir-set " + assignment + ": " + set.error().message};
  return settings;
}

struct Coverage {
  uint64_t covered = 0, holes = 0;  // texels MVR covers; of those, the ones VIR leaves empty
  double depth_diff_p99 = -1.0;     // |VIR - MVR| where both cover (NDC); -1: none
};

Coverage compare_coverage(const std::vector<float>& mvr, const std::vector<float>& vir) {
  Coverage c;
  std::vector<float> difference;
  for (size_t i = 0; i < mvr.size() && i < vir.size(); ++i) {
    const bool mvr_covers = mvr[i] < 1.0f, vir_covers = std::isfinite(vir[i]);
    c.covered += mvr_covers;
    c.holes += mvr_covers && !vir_covers;
    if (mvr_covers && vir_covers && difference.size() < 4'000'000) difference.push_back(std::abs(vir[i] - mvr[i]));
  }
  if (!difference.empty()) {
    const size_t p99 = difference.size() * 99 / 100;
    std::nth_element(difference.begin(), difference.begin() + static_cast<std::ptrdiff_t>(p99), difference.end());
    c.depth_diff_p99 = difference[p99];
  }
  return c;
}

class GpuRunner : public Runner {
 public:
  explicit GpuRunner(std::unique_ptr<Device> device) : device_(std::move(device)) {}
  std::string device_name() const override {
    return std::string(device_->properties.deviceName) + " (driver " +
           std::to_string(device_->properties.driverVersion) + ", Vulkan " +
           std::to_string(VK_API_VERSION_MAJOR(device_->properties.apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(device_->properties.apiVersion)) + ")";
  }
  ~GpuRunner() override {
    destroy_device(*device_);
    if (const uint32_t errors = device_->validation_error_count(); errors > 0)
      PENUMBRA_ERROR("penumbra-bench: %u validation errors", errors);
  }

  Result<RunResult> run(const BenchConfig& config) override {
    auto settings = settings_for(config);
    if (!settings) return settings.error();
    render::FrameLoopOptions options;
    options.width = config.width;
    options.height = config.height;
    options.scene_path = config.scene_path;
    options.shadow_settings = settings.value();
    options.captures = {"visibility"};
    options.fixed_dt_s = config.time_s;  // frame 0 advances every clip from its start by time_s
    auto created = render::FrameLoop::create(*device_, options);
    if (!created) return created.error();
    render::FrameLoop& loop = *created.value();

    auto frame = [&]() -> Status {
      if (Status status = loop.render_offscreen(); !status) return status;
      loop.backend().wait_all();
      return Ok{};
    };
    if (Status status = frame(); !status) return status.error();
    if (auto* playback = loop.registry().try_get<anim::AnimationPlayback>(loop.scene().asset)) playback->playing = false;
    for (uint32_t i = 0; i < config.warmup_frames; ++i)
      if (Status status = frame(); !status) return status.error();

    RunResult result;
    std::set<std::string> clocks;
    for (uint32_t i = 0; i < config.timed_frames; ++i) {
      if (Status status = frame(); !status) return status.error();
      double total = 0.0;
      for (const fg::PassTiming& pass : loop.graph().last_timings().passes) {
        auto it = std::find_if(result.passes.begin(), result.passes.end(),
                               [&](const PassTimes& p) { return p.pass == pass.name; });
        if (it == result.passes.end()) it = result.passes.insert(result.passes.end(), PassTimes{pass.name, {}});
        it->ms.push_back(pass.gpu_ms);
        total += pass.gpu_ms;
        clocks.insert(fg::to_string(pass.gpu_clock));
      }
      result.total_ms.push_back(total);
    }
    for (const std::string& clock : clocks) result.clock += (result.clock.empty() ? "" : "+") + clock;
    if (settings.value().technique == render::ShadowTechnique::Vir)
      if (Status measured = measure_points(loop, config, settings.value(), result); !measured) return measured.error();

    const Result<render::Capture> visibility_capture = loop.capture("visibility");
    const Result<render::Capture> color = loop.capture("color");
    if (!visibility_capture || !color)
      return Error{"penumbra-bench: " + config.technique + " produced no visibility image (" +
                   (visibility_capture ? color : visibility_capture).error().message + ")"};
    const std::vector<float> visibility = visibility_capture.value().floats();
    const std::vector<uint8_t>& pixels = color.value().bytes;
    result.visibility.width = config.width;
    result.visibility.height = config.height;
    result.visibility.visibility = visibility;
    result.visibility.receiver_mask.resize(visibility.size());
    for (size_t i = 0; i < visibility.size(); ++i) {
      result.visibility.receiver_mask[i] = render::is_sky_rgba8(&pixels[i * 4]) ? 0 : 1;  // sky: not a receiver
      if (!result.visibility.receiver_mask[i]) result.visibility.visibility[i] = 0.0f;
    }

    // Camera-relative, like the GPU's own data (render::RayTracingFrame).
    render::RayTracingFrame traced = render::ray_tracing_frame(loop.registry(), loop.scene().asset, loop.packet());
    result.camera = {traced.view_proj, glm::vec3(0.0f), config.width, config.height};
    result.light = {traced.light_center, traced.light_axis_u, traced.light_axis_v, traced.light_half_width,
                    traced.light_half_height};
    result.light_samples = std::move(traced.light_samples);
    result.positions = std::move(traced.positions);
    result.indices = std::move(traced.indices);
    result.triangles = result.indices.size() / 3;
    return result;
  }

 private:
  // MVR's maps of the frame `settings` render (outlines: mvr_outline's).
  Result<std::vector<float>> mvr_maps(const BenchConfig& config, const render::ShadowSettings& settings,
                                      bool outlines) {
    render::FrameLoopOptions options;
    options.width = config.width;
    options.height = config.height;
    options.scene_path = config.scene_path;
    options.shadow_settings = settings;
    options.shadow_settings->technique = render::ShadowTechnique::Mvr;
    options.shadow_settings->mvr_outlines = outlines;
    options.captures = {"shadow_maps"};
    options.fixed_dt_s = config.time_s;
    auto mvr_loop = render::FrameLoop::create(*device_, options);
    if (!mvr_loop) return mvr_loop.error();
    if (Status status = mvr_loop.value()->render_offscreen(); !status) return status.error();
    auto maps = mvr_loop.value()->capture("shadow_maps");
    if (!maps) return maps.error();
    return maps.value().floats();
  }

  // VIR's extra columns: point counts, holes against MVR's maps of the same
  // frame, and (when asked) the native splat of the same points.
  Status measure_points(render::FrameLoop& loop, const BenchConfig& config, const render::ShadowSettings& settings,
                        RunResult& result) {
    const points::PointStats& stats = loop.point_stats();
    auto total = [&](auto field) {
      uint64_t sum = 0;
      for (const points::PointSetStats* set : stats.sets()) sum += field(*set);
      return static_cast<double>(sum);
    };
    result.extra.emplace_back("points", static_cast<double>(stats.splatted_points()));
    result.extra.emplace_back("points_culled", total([&](const points::PointSetStats& p) { return p.culled.at(0); }));
    result.extra.emplace_back("points_overflow", total([](const points::PointSetStats& p) { return p.overflow(); }));
    result.extra.emplace_back("sub_pixel_triangles", total([](const points::PointSetStats& p) { return p.sub_pixel; }));
    result.extra.emplace_back("deferred_triangles", total([](const points::PointSetStats& p) { return p.deferred; }));
    result.extra.emplace_back("vir_memory_mb", static_cast<double>(stats.memory_bytes) / 1e6);
    const render::HybridPlan& plan = loop.area_shadows().hybrid_plan();
    result.extra.emplace_back("raster_triangles", static_cast<double>(plan.raster_triangles));
    result.extra.emplace_back("point_triangles", static_cast<double>(plan.point_triangles));
    result.extra.emplace_back("raster_meshes", static_cast<double>(plan.raster_meshes));
    result.extra.emplace_back("point_meshes", static_cast<double>(plan.point_meshes));
    result.extra.emplace_back("raster_texels", plan.raster_texels);
    result.extra.emplace_back("point_texels", plan.point_texels);
    result.extra.emplace_back("density", settings.vir.density);
    if (config.holes) {
      if (Status wanted = loop.set_capture("shadow_maps"); !wanted) return wanted;
      if (Status status = loop.render_offscreen(); !status) return status;
      auto vir_maps = loop.capture("shadow_maps");
      if (!vir_maps) return vir_maps.error();
      const std::vector<float> vir = vir_maps.value().floats();
      // The reference rasterizes what the hybrid rasterizes (its raster
      // meshes' outlines), so holes count what the points miss. Against
      // MVR's own triangles the outlines' edges also differ wherever the
      // rasterizer's sub-pixel snapping of a long edge and of its many
      // short pieces puts a texel centre on different sides: counted apart.
      auto mvr = mvr_maps(config, settings, settings.vir.hybrid);
      if (!mvr) return mvr.error();
      if (mvr.value().size() != vir.size() || vir.empty())
        return Error{"penumbra-bench: shadow maps of VIR and MVR differ in size"};
      const Coverage coverage = compare_coverage(mvr.value(), vir);
      result.extra.emplace_back("holes", static_cast<double>(coverage.holes));
      result.extra.emplace_back("hole_rate", coverage.covered ? static_cast<double>(coverage.holes) /
                                                                    static_cast<double>(coverage.covered)
                                                              : 0.0);
      result.extra.emplace_back("mvr_covered_texels", static_cast<double>(coverage.covered));
      // Points each covered texel gets over all views: 2.25 is the ideal
      // lattice at density 1.5 (every texel centre one spacing's reach).
      result.extra.emplace_back("points_per_covered_texel",
                                coverage.covered ? static_cast<double>(stats.splatted_points()) * settings.views /
                                                       static_cast<double>(coverage.covered)
                                                 : 0.0);
      if (coverage.depth_diff_p99 >= 0.0) result.extra.emplace_back("depth_diff_p99", coverage.depth_diff_p99);
      if (settings.vir.hybrid) {
        auto triangles = mvr_maps(config, settings, false);
        if (!triangles) return triangles.error();
        result.extra.emplace_back("holes_vs_mvr_triangles",
                                  static_cast<double>(compare_coverage(triangles.value(), vir).holes));
      }
    }
    if (config.native_splat) {
      std::vector<glm::vec4> points;
      const glm::dvec3 camera(loop.packet().world.camera_position);
      for (const points::VirPoints::SetPoints& set : loop.area_shadows().vir().read_points(0)) {
        const glm::vec3 offset(set.origin - camera);
        for (const glm::uvec4& p : set.points) points.emplace_back(glm::uintBitsToFloat(glm::uvec3(p)) + offset, 1.0f);
      }
      // The bound does what vir_splat.comp does: the factored projection
      // (native_splat_ms); the 4x4 product per point and view is timed beside
      // it (native_matrix_splat_ms).
      const std::vector<shader::ShadowView>& views = loop.packet().area.views;
      std::vector<glm::mat4> view_proj;
      std::vector<tools::FactoredView> factored;
      for (const shader::ShadowView& v : views) {
        view_proj.push_back(v.view_proj);
        factored.push_back({v.frame_eye, v.tangent_map, v.frame_right.w});
      }
      tools::FactoredSplatInput factored_input{points, {}, {}, {}, factored, settings.resolution};
      if (!views.empty()) {
        factored_input.right = glm::vec3(views[0].frame_right);
        factored_input.up = glm::vec3(views[0].frame_up);
        factored_input.axis = glm::vec3(views[0].axis);
      }
      std::vector<uint32_t> depth(views.size() * size_t{settings.resolution} * settings.resolution);
      const auto median_of_3 = [&](const auto& input) {
        std::vector<double> ms;
        for (int run = 0; run < 3; ++run) {
          tools::clear_depths(depth);
          const auto start = std::chrono::steady_clock::now();
          tools::native_splat(input, depth, 2);
          ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(ms.begin(), ms.end());
        return ms[1];
      };
      result.extra.emplace_back("native_splat_ms", median_of_3(factored_input));
      result.extra.emplace_back("native_matrix_splat_ms",
                                median_of_3(tools::NativeSplatInput{points, view_proj, settings.resolution}));
      result.extra.emplace_back("native_points", static_cast<double>(points.size()));
    }
    return Ok{};
  }

  std::unique_ptr<Device> device_;
};

}  // namespace

Result<std::unique_ptr<Runner>> make_gpu_runner(const std::string& device_name, bool validate) {
  DeviceOptions options;
  options.device_name = device_name;
  options.validate = validate;
  auto device = create_device(options);
  if (!device) return device.error();
  return std::unique_ptr<Runner>(new GpuRunner(std::move(device).value()));
}

}  // namespace penumbra::bench
