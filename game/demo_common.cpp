#include "game/demo_common.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "core/log.h"
#include "render/asset_scene.h"

namespace penumbra::game {

DeviceOptions device_options(const DemoOptions& options) {
  DeviceOptions device;
  device.validate = options.validate;
  device.sync_validation = options.sync_validation;
  device.device_name = options.device_name;
  return device;
}

render::FrameLoopOptions loop_options(const DemoOptions& options, uint32_t frames_in_flight) {
  render::FrameLoopOptions loop;
  loop.width = options.width;
  loop.height = options.height;
  loop.shadows = options.shadows;
  loop.frames_in_flight = frames_in_flight;
  loop.timing = options.timing;
  loop.schedule_threads = options.threads;
  if (options.scene_path != "builtin") loop.scene_path = options.scene_path;
  if (options.technique) loop.shadow_technique = render::parse_shadow_technique(*options.technique).value();
  loop.shadow_views = options.views;
  loop.shadow_resolution = options.resolution;
  loop.vir_hybrid = options.vir_hybrid;
  loop.vir_costs = options.vir_costs;
  loop.shadow_assignments = options.shadow_assignments;
  if (!options.sampling_view_path.empty()) loop.vir_sampling_view = options.sampling_view_mode;
  return loop;
}

namespace {

double median_of(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

}  // namespace

void RunRecorder::frame_finished(const fg::FrameGraph& graph, const ecs::Schedule& schedule) {
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  const auto& phases = schedule.last_phase_ms();
  double cpu = 0.0;
  for (size_t p = 0; p < ecs::kPhaseCount; ++p)
    if (static_cast<ecs::Phase>(p) != ecs::Phase::Render) cpu += phases[p];
  cpu_phases_ms_.push_back(cpu);
  render_phase_ms_.push_back(phases[static_cast<size_t>(ecs::Phase::Render)]);
  stats_.add_frame(ms, graph.last_timings());
  if (!options_.trace_path.empty()) trace_.add_frame(graph.last_timings());
}

Status RunRecorder::finish(render::FrameLoop& loop) {
  if (!options_.dump_graph_path.empty()) {
    const std::string& path = options_.dump_graph_path;
    const bool dot = path.size() >= 4 && path.compare(path.size() - 4, 4, ".dot") == 0;
    std::ofstream file(path, std::ios::binary);
    file << (dot ? loop.plan_dot() : loop.plan_text());
    if (!file) return Error{"--dump-graph: cannot write " + path};
  }
  if (!options_.dump_schedule_path.empty()) {
    std::ofstream file(options_.dump_schedule_path, std::ios::binary);
    file << loop.schedule_text();
    if (!file) return Error{"--dump-schedule: cannot write " + options_.dump_schedule_path};
  }
  if (!options_.trace_path.empty()) {
    if (Status written = trace_.write_file(options_.trace_path); !written) return written;
  }
  std::printf("%s", stats_.pass_table().c_str());
  std::printf("schedule: threads=%u cpu_phases_median_ms=%.3f render_phase_median_ms=%.3f\n", loop.schedule().threads(),
              median_of(cpu_phases_ms_), median_of(render_phase_ms_));
  if (loop.packet().area_light && loop.packet().area.technique == render::ShadowTechnique::Vir)
    std::printf("%s\n", points::describe(loop.point_stats()).c_str());
  return Ok{};
}

int finish_run(const FrameStats& stats, Device& device, const Status& status) {
  if (!status) PENUMBRA_ERROR("%s", status.error().message.c_str());
  std::printf("%s\n", memory_report_line(device).c_str());  // the peak: what the run needed at most
  destroy_device(device);  // the layer reports leaks at destruction: count them too
  const uint32_t errors = device.validation_error_count();
  std::printf("%s\n", stats.summary_line(errors).c_str());
  std::fflush(stdout);
  if (!status) return 1;
  return errors > 0 ? 1 : 0;
}

}  // namespace penumbra::game
