// The benchmark's renderer: one render::FrameLoop per configuration, offscreen
// at the grid size, with the scene frozen at config.time_s (the first frame
// poses it; then the clips pause, so every timed frame draws the geometry the
// ground truth traces and no skin pass is timed).
#include <algorithm>
#include <set>

#include "bench/runner.h"
#include "core/log.h"
#include "gpu/device.h"
#include "render/asset_scene.h"
#include "render/frame_loop.h"

namespace penumbra::bench {
namespace {

// The clear colour of the shade pass, (0.55, 0.68, 0.85) in RGBA8: pixels that
// still hold it are sky, not receivers.
bool is_sky(const uint8_t* rgba) { return rgba[0] == 140 && rgba[1] == 173 && rgba[2] == 217; }

Result<render::ShadowSettings> settings_for(const BenchConfig& config) {
  auto technique = render::parse_shadow_technique(config.technique);
  if (!technique) return technique.error();
  render::ShadowSettings settings;
  settings.technique = technique.value();
  settings.views = config.views;
  settings.resolution = config.res;
  settings.pcss_blocker_samples = config.pcss_blocker_samples;
  settings.pcss_filter_samples = config.pcss_filter_samples;
  if (std::isfinite(config.normal_offset_texels)) settings.normal_offset_texels = static_cast<float>(config.normal_offset_texels);
  if (std::isfinite(config.slope_bias)) settings.slope_bias = static_cast<float>(config.slope_bias);
  if (std::isfinite(config.depth_bias)) settings.depth_bias = static_cast<float>(config.depth_bias);
  return settings;
}

class GpuRunner : public Runner {
 public:
  explicit GpuRunner(std::unique_ptr<Device> device) : device_(std::move(device)) {}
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
    options.readback_visibility = true;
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

    const std::vector<float> visibility = loop.read_visibility();
    const std::vector<uint8_t> pixels = loop.read_pixels();
    if (visibility.size() != size_t{config.width} * config.height)
      return Error{"penumbra-bench: " + config.technique + " produced no visibility image"};
    result.visibility.width = config.width;
    result.visibility.height = config.height;
    result.visibility.visibility = visibility;
    result.visibility.receiver_mask.resize(visibility.size());
    for (size_t i = 0; i < visibility.size(); ++i) {
      result.visibility.receiver_mask[i] = is_sky(&pixels[i * 4]) ? 0 : 1;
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
