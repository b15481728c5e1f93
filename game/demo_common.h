#pragma once
// What the headless and windowed runs share: device options, per-frame
// bookkeeping and the end-of-run outputs (plan dump, trace, timings, summary).
#include <chrono>
#include <string>

#include "core/result.h"
#include "fg/trace.h"
#include "game/frame_stats.h"
#include "game/options.h"
#include "gpu/device.h"
#include "frame/frame_loop.h"

namespace penumbra::game {

DeviceOptions device_options(const DemoOptions& options);
render::FrameLoopOptions loop_options(const DemoOptions& options, uint32_t frames_in_flight);

// Times frames and collects the frame graph's timings for the trace and table.
class RunRecorder {
 public:
  explicit RunRecorder(const DemoOptions& options) : options_(options) {}
  void frame_started() { start_ = std::chrono::steady_clock::now(); }
  void frame_finished(const fg::FrameGraph& graph, const ecs::Schedule& schedule);
  // Writes the plan dump and the trace when asked; prints the pass table.
  Status finish(render::FrameLoop& loop);
  const FrameStats& stats() const { return stats_; }

 private:
  const DemoOptions& options_;
  std::chrono::steady_clock::time_point start_;
  FrameStats stats_;
  fg::TraceWriter trace_;
  std::vector<double> cpu_phases_ms_;  // per frame: the schedule's phases before Render
  std::vector<double> render_phase_ms_;  // per frame: the Render systems adding passes
};

// Prints the summary line and returns the exit code: 1 with validation errors.
int finish_run(const FrameStats& stats, Device& device, const Status& status);

}  // namespace penumbra::game
