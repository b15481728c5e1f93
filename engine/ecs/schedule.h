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
#include <cstdint>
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
  Schedule() = default;
  Schedule(Schedule&&) = default;
  Schedule& operator=(Schedule&&) = default;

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

  // For each phase: run its systems in order, each with its own CommandBuffer,
  // then apply the buffers in declaration order (the phase boundary).
  void run(Registry& registry, const FrameContext& frame);

 private:
  void run_system(Registry& registry, uint32_t index, const FrameContext& frame);

  std::vector<SystemDesc> systems_;
  std::vector<CommandBuffer> buffers_;  // one per system, reused every frame
  mutable std::unique_ptr<SchedulePlan> plan_;
  std::optional<uint64_t> shuffle_state_;
  std::vector<uint32_t> last_order_;
  bool running_ = false;
};

}  // namespace penumbra::ecs
