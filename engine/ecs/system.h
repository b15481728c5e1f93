#pragma once
// Systems are free functions registered with a name, a phase and the
// components they read and write:
//
//   void integrate(Registry& r, CommandBuffer& commands, const FrameContext& frame);
//   schedule.add_system({.name = "integrate", .phase = Phase::Simulate,
//                        .reads = components<Velocity>(), .writes = components<Transform>(),
//                        .after = {"steer"}, .run = &integrate});
//
// Inside a phase, systems are unordered unless `after` / `before` say
// otherwise; two unordered systems whose access conflicts (one writes what the
// other reads or writes) are a schedule error reported by Schedule::validate().
// Systems with no conflict between them may run at the same time
// (Schedule::set_threads), so a system touches only what it declares.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ecs/component.h"

namespace penumbra::ecs {

class Registry;
class CommandBuffer;

// The frame's CPU work in data-flow order (docs: "The frame, as data flowing
// through it"). Simulate comes before Animate because gameplay decides what
// plays (AnimationPlayer state) and animation samples it; both finish before
// Hierarchy turns local transforms into world matrices.
enum class Phase : uint8_t {
  Input,          // devices → controllers, cameras
  Simulate,       // gameplay, scripted movement
  Animate,        // sample clips → joint palettes
  Hierarchy,      // local → world matrices
  LightSampling,  // sample positions and view-projections per area light
  Extract,        // pack component arrays into upload buffers
  Render,         // add frame-graph passes
};
inline constexpr size_t kPhaseCount = 7;

constexpr std::string_view phase_name(Phase phase) {
  constexpr std::string_view names[kPhaseCount] = {"Input",     "Simulate",      "Animate", "Hierarchy",
                                                   "LightSampling", "Extract", "Render"};
  return names[static_cast<size_t>(phase)];
}

// Per-frame values every system may read. Long-lived engine services belong
// in components (a singleton entity), where access to them is declared too.
struct FrameContext {
  uint64_t frame_index = 0;
  double time_s = 0.0;
  float dt_s = 0.0f;
};

using SystemFn = void (*)(Registry& registry, CommandBuffer& commands, const FrameContext& frame);

struct SystemDesc {
  // Every member has a default so designated initializers may omit any of
  // them without -Wmissing-field-initializers.
  std::string name = {};  // unique in its schedule
  Phase phase = Phase::Simulate;
  ComponentSet reads = {};
  ComponentSet writes = {};  // a written component need not be listed in reads too
  // Ordering constraints by system name. A name in an earlier phase (for
  // `after`) or a later one (for `before`) is already satisfied by phase order.
  std::vector<std::string> after = {};
  std::vector<std::string> before = {};
  // A serial system changes state the registry cannot split by component
  // (the Render phase's systems add passes to the one frame graph). It runs
  // after its stage's parallel systems, one serial system at a time in
  // declaration order and on the thread that called Schedule::run, so what it
  // builds is the same whatever the thread count or shuffle.
  bool serial = false;
  SystemFn run = nullptr;
};

}  // namespace penumbra::ecs
