#include "ecs/schedule.h"

#include <algorithm>
#include <chrono>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace penumbra::ecs {

namespace {

std::string join(const std::vector<std::string>& lines, const std::string& separator) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : separator) + line;
  return out;
}

std::string count(size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

std::string describe_dependency(const SystemDesc& on, const Dependency& d) {
  std::vector<std::string> why;
  if (d.declared) why.push_back("declared");
  if (!d.data.empty()) {
    std::string data = d.unordered ? "UNORDERED CONFLICT on " : "";
    for (size_t i = 0; i < d.data.size(); ++i) data += (i ? ", " : "") + std::string(d.data[i].name);
    why.push_back(data);
  }
  return on.name + " (" + join(why, "; ") + ")";
}

}  // namespace

// A task arena of exactly the requested concurrency (the caller's thread is
// one of them), so "2 threads" means two whatever the machine has.
struct Schedule::Pool {
  explicit Pool(uint32_t threads) : arena(static_cast<int>(threads)) {}
  tbb::task_arena arena;
};

Schedule::Schedule() = default;
Schedule::Schedule(Schedule&&) noexcept = default;
Schedule& Schedule::operator=(Schedule&&) noexcept = default;
Schedule::~Schedule() = default;

void Schedule::set_threads(uint32_t threads) {
  PENUMBRA_ASSERT(!running_, "Schedule::set_threads while the schedule runs");
  threads_ = std::max(threads, 1u);
  pool_ = threads_ > 1 ? std::make_unique<Pool>(threads_) : nullptr;
}

void Schedule::add_system(SystemDesc system) {
  PENUMBRA_ASSERT(!running_, "Schedule::add_system('" + system.name + "') while the schedule runs");
  PENUMBRA_ASSERT(!system.name.empty(), "Schedule::add_system: a system needs a name");
  PENUMBRA_ASSERT(system.run != nullptr, "Schedule::add_system('" + system.name + "'): no .run function");
  for (const SystemDesc& s : systems_)
    PENUMBRA_ASSERT(s.name != system.name, "Schedule::add_system: a system named '" + system.name + "' already exists");
  buffers_.emplace_back(system.name);  // messages read "CommandBuffer 'spawn' command 3 of 7, ..."
  systems_.push_back(std::move(system));
  plan_.reset();
}

const SchedulePlan& Schedule::plan() const {
  if (!plan_) plan_ = std::make_unique<SchedulePlan>(plan_schedule(systems_));
  return *plan_;
}

std::vector<std::string> Schedule::validate() const {
  std::vector<std::string> problems = plan().ordering_errors;
  problems.insert(problems.end(), plan().conflicts.begin(), plan().conflicts.end());
  return problems;
}

std::vector<std::string> Schedule::execution_order() const {
  std::vector<std::string> names;
  for (const PhasePlan& phase : plan().phases)
    for (uint32_t s : phase.order) names.push_back(systems_[s].name);
  return names;
}

std::vector<std::string> Schedule::last_run_order() const {
  std::vector<std::string> names;
  for (uint32_t s : last_order_) names.push_back(systems_[s].name);
  return names;
}

std::string Schedule::describe() const {
  const SchedulePlan& p = plan();
  std::string out = "schedule: " + count(systems_.size(), "system") + " in " + count(p.phases.size(), "phase") + "\n";
  size_t position = 0;
  for (const PhasePlan& phase : p.phases) {
    out += "phase " + std::string(phase_name(phase.phase)) + "\n  stages:";
    for (const std::vector<uint32_t>& stage : phase.stages) {
      std::vector<std::string> names;
      for (uint32_t s : stage) names.push_back(systems_[s].name);
      out += " [" + join(names, ", ") + "]";
    }
    out += "\n";
    for (uint32_t s : phase.order) {
      const SystemDesc& system = systems_[s];
      std::vector<std::string> deps;
      for (const Dependency& d : p.dependencies[s]) deps.push_back(describe_dependency(systems_[d.on], d));
      out += "  " + std::to_string(++position) + ". " + system.name + " (stage " + std::to_string(p.stage[s]) +
             (system.serial ? ", serial" : "") + ")\n";
      out += "       reads:      " + system.reads.names() + "\n";
      out += "       writes:     " + system.writes.names() + "\n";
      out += "       depends on: " + (deps.empty() ? std::string("-") : join(deps, ", ")) + "\n";
    }
  }
  std::vector<std::string> problems = validate();
  if (!problems.empty()) out += "problems:\n  " + join(problems, "\n  ") + "\n";
  return out;
}

void Schedule::run(Registry& registry, const FrameContext& frame) {
  const SchedulePlan& p = plan();
  PENUMBRA_ASSERT(p.ordering_errors.empty(),
                  "Schedule::run: the schedule cannot be ordered:\n  " + join(p.ordering_errors, "\n  "));
  PENUMBRA_ASSERT(!running_, "Schedule::run called from inside a system");
  PENUMBRA_ASSERT(!registry.iterating(), "Schedule::run while a view of the registry is iterating");
  struct Running {
    bool& flag;
    explicit Running(bool& f) : flag(f) { flag = true; }
    ~Running() { flag = false; }
  } running(running_);

  // Leftovers exist only if a system asserted (and a test caught it) last run.
  for (CommandBuffer& buffer : buffers_) buffer.clear();
  // Every declared storage exists before any system runs: a system creating
  // one would grow the storage table while another system reads it.
  for (const SystemDesc& system : systems_) {
    for (const ComponentInfo& c : system.reads.items) registry.ensure_storage(c);
    for (const ComponentInfo& c : system.writes.items) registry.ensure_storage(c);
  }
  last_order_.clear();
  last_phase_ms_.fill(0.0);
  std::vector<uint32_t> shuffled;
  for (const PhasePlan& phase : p.phases) {
    const auto start = std::chrono::steady_clock::now();
    if (shuffle_state_) shuffled = shuffled_order(phase, systems_, *shuffle_state_);
    const std::vector<uint32_t>& order = shuffle_state_ ? shuffled : phase.order;  // no copy per frame unshuffled
    last_order_.insert(last_order_.end(), order.begin(), order.end());
    run_phase(registry, phase, order, frame);
    // Phase boundary. Declaration order, not execution order, so that entity
    // ids and dense order come out the same however the phase was ordered.
    for (uint32_t s : phase.systems) buffers_[s].apply(registry);
    last_phase_ms_[static_cast<size_t>(phase.phase)] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
}

// `order` is stage-major (schedule_plan.h): each stage's parallel systems,
// then its serial ones.
void Schedule::run_phase(Registry& registry, const PhasePlan& phase, const std::vector<uint32_t>& order,
                         const FrameContext& frame) {
  size_t first = 0;
  for (const std::vector<uint32_t>& stage : phase.stages) {
    const size_t end = first + stage.size();
    size_t serial = first;
    while (serial < end && !systems_[order[serial]].serial) ++serial;
    if (pool_ && serial - first > 1) {
      pool_->arena.execute([&] {
        tbb::parallel_for(first, serial, [&](size_t i) { run_system(registry, order[i], frame); });
      });
    } else {
      for (size_t i = first; i < serial; ++i) run_system(registry, order[i], frame);
    }
    for (size_t i = serial; i < end; ++i) {
      const SystemDesc& system = systems_[order[i]];
      if (serial_hook_) serial_hook_(system, true);
      run_system(registry, order[i], frame);
      if (serial_hook_) serial_hook_(system, false);
    }
    first = end;
  }
}

void Schedule::run_system(Registry& registry, uint32_t index, const FrameContext& frame) {
  const SystemDesc& system = systems_[index];
  SystemAccess access{system.name, &system.reads, &system.writes};
  struct Installed {
    Registry& registry;
    Installed(Registry& r, const SystemAccess* a) : registry(r) { registry.set_running_system(a); }
    ~Installed() { registry.set_running_system(nullptr); }
  } installed(registry, &access);
  system.run(registry, buffers_[index], frame);
}

}  // namespace penumbra::ecs
