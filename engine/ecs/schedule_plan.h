#pragma once
// Turning a list of SystemDesc into an execution plan, as a pure function so
// it can be tested and dumped without running anything. Per phase:
//   1. declared edges from `after` / `before` (unknown names, constraints
//      against phase order and cycles are ordering errors);
//   2. a base order: topological over declared edges, declaration order as
//      tie-break;
//   3. data dependencies: for each pair whose access conflicts, the one that
//      the declared edges (transitively) put first is a dependency of the
//      other; a conflicting pair with no declared order is a *conflict*, and
//      falls back to base order so the plan stays deterministic;
//   4. stages: a system's stage is one past its latest dependency, so each
//      stage is a batch of mutually non-conflicting systems;
//   5. execution order: stage by stage; in each, the parallel systems, then
//      the serial ones (SystemDesc::serial), each group in declaration order.
//      Run with several threads, a stage's parallel systems run at the same
//      time and its serial ones after them, one at a time in this order, so
//      what serial systems build (the frame graph) never depends on timing.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ecs/component.h"
#include "ecs/system.h"

namespace penumbra::ecs {

struct Dependency {
  uint32_t on = 0;                  // the system depended on (index in declaration order)
  bool declared = false;            // by after / before
  std::vector<ComponentInfo> data = {};  // components whose access conflicts between the two
  bool unordered = false;           // a conflict nothing declared ordered: a validate() error
};

struct PhasePlan {
  Phase phase = Phase::Input;
  std::vector<uint32_t> systems;              // declaration order
  std::vector<uint32_t> order;                // execution order (stage-major, see above)
  std::vector<std::vector<uint32_t>> stages;  // mutually independent batches, each in declaration order
};

struct SchedulePlan {
  std::vector<PhasePlan> phases;                      // phases with systems, in phase order
  std::vector<std::vector<Dependency>> dependencies;  // per system, sorted by `on`
  std::vector<uint32_t> stage;                        // per system, within its phase
  std::vector<std::string> ordering_errors;           // the schedule cannot run
  std::vector<std::string> conflicts;                 // it can, but the result depends on luck
};

SchedulePlan plan_schedule(std::span<const SystemDesc> systems);

// A random execution order of `phase`: each stage's parallel systems are
// permuted (they have no ordering relation), stages and serial systems keep
// their places. Advances `rng_state` (splitmix64), so a seed gives the same
// sequence on every platform.
std::vector<uint32_t> shuffled_order(const PhasePlan& phase, std::span<const SystemDesc> systems,
                                     uint64_t& rng_state);

}  // namespace penumbra::ecs
