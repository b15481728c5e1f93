#pragma once
// The registration table for systems and the loop that runs them. Order is
// phase, then declared after/before constraints, then declaration order as
// the tie-break; see schedule_plan.h for how dependencies and conflicts are
// derived from declared access.
//
//   Schedule schedule;
//   schedule.add_system({.name = "integrate", .phase = Phase::Simulate,
//                        .reads = components<Velocity>(), .writes = components<Transform>(),
//                        .run = &integrate});
//   EXPECT_THAT(schedule.validate(), IsEmpty());   // tests: any conflict is an error
//   schedule.run(registry, frame);                 // once per frame
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ecs/command_buffer.h"
#include "ecs/registry.h"
#include "ecs/schedule_plan.h"
#include "ecs/system.h"

namespace penumbra::ecs {

class Schedule {
 public:
  Schedule();
  Schedule(Schedule&&) noexcept;
  Schedule& operator=(Schedule&&) noexcept;

  // Asserts on an empty or duplicate name or a missing function.
  void add_system(SystemDesc system);

  const std::vector<SystemDesc>& systems() const { return systems_; }
  const SchedulePlan& plan() const;  // computed on first use after a change

  // Everything wrong with the schedule, one readable line each: ordering
  // errors (unknown names, cycles, constraints against phase order; run()
  // refuses these) and then access conflicts between unordered systems (run()
  // runs them in declaration order, but treat them as errors).
  std::vector<std::string> validate() const;

  // The resolved schedule as deterministic text: per phase its stages, then
  // each system in execution order with its reads, writes and dependencies.
  std::string describe() const;

  // System names in the order run() uses when not shuffling.
  std::vector<std::string> execution_order() const;

  // Shuffle mode: every run() executes each phase in a fresh random order that
  // respects all dependencies, drawn from `seed`. A correct schedule gives
  // identical results under every seed; a hidden order dependency does not.
  void enable_shuffle(uint64_t seed) { shuffle_state_ = seed; }
  void disable_shuffle() { shuffle_state_.reset(); }
  // The order the last run() used, by name.
  std::vector<std::string> last_run_order() const;
  // Wall-clock milliseconds each phase took in the last run() (its systems
  // and its phase boundary), by Phase; 0 for phases without systems.
  const std::array<double, kPhaseCount>& last_phase_ms() const { return last_phase_ms_; }

  // Threads for the parallel systems of a stage (1: everything runs on the
  // caller's thread, in execution order). More than one runs a stage's
  // parallel systems at the same time on a oneTBB task arena of that many
  // threads; serial systems still run on the caller's thread after them.
  void set_threads(uint32_t threads);
  uint32_t threads() const { return threads_; }

  // Called on the caller's thread just before (entering = true) and after
  // each serial system, e.g. to name the owner of the frame-graph passes it adds.
  using SerialHook = std::function<void(const SystemDesc& system, bool entering)>;
  void set_serial_hook(SerialHook hook) { serial_hook_ = std::move(hook); }

  // For each phase, stage by stage: the stage's parallel systems (at the same
  // time with set_threads > 1), then its serial ones, each system with its own
  // CommandBuffer; then the buffers are applied in declaration order (the
  // phase boundary).
  void run(Registry& registry, const FrameContext& frame);

  ~Schedule();

 private:
  struct Pool;  // the oneTBB arena (schedule.cpp), made by set_threads
  void run_system(Registry& registry, uint32_t index, const FrameContext& frame);
  void run_phase(Registry& registry, const PhasePlan& phase, const std::vector<uint32_t>& order,
                 const FrameContext& frame);

  std::vector<SystemDesc> systems_;
  std::vector<CommandBuffer> buffers_;  // one per system, reused every frame
  mutable std::unique_ptr<SchedulePlan> plan_;
  std::optional<uint64_t> shuffle_state_;
  std::vector<uint32_t> last_order_;
  std::array<double, kPhaseCount> last_phase_ms_{};
  bool running_ = false;
  uint32_t threads_ = 1;
  std::unique_ptr<Pool> pool_;
  SerialHook serial_hook_;
};

}  // namespace penumbra::ecs
