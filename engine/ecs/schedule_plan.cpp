#include "ecs/schedule_plan.h"

#include <algorithm>
#include <map>
#include <string_view>

#include "core/assert.h"

namespace penumbra::ecs {

namespace {

using NameIndex = std::map<std::string_view, uint32_t>;

std::string quoted(std::string_view name) { return "'" + std::string(name) + "'"; }

// One phase's systems, indexed locally 0..n-1 in declaration order, with n×n
// matrices (phases hold tens of systems, so dense is simplest and fast).
struct PhaseGraph {
  std::span<const SystemDesc> all;
  Phase phase;
  std::vector<uint32_t> members;    // local → global
  std::vector<uint8_t> declared;    // [u*n+v]: u declared to run before v
  std::vector<uint8_t> ancestor;    // [v*n+u]: u precedes v through declared edges
  std::vector<uint32_t> base_order;  // local ids
  std::vector<uint32_t> position;    // local → index in base_order

  size_t n() const { return members.size(); }
  const SystemDesc& desc(uint32_t local) const { return all[members[local]]; }
  std::string where() const { return "phase " + std::string(phase_name(phase)) + ": "; }
};

uint32_t local_of(const PhaseGraph& g, uint32_t global) {
  return static_cast<uint32_t>(std::find(g.members.begin(), g.members.end(), global) - g.members.begin());
}

void collect_declared_edges(PhaseGraph& g, const NameIndex& names, std::vector<std::string>& errors) {
  const size_t n = g.n();
  g.declared.assign(n * n, 0);
  for (uint32_t v = 0; v < n; ++v) {
    const SystemDesc& s = g.desc(v);
    auto constrain = [&](const std::string& other, bool s_after_other) {
      const char* relation = s_after_other ? "after" : "before";
      auto it = names.find(other);
      if (it == names.end()) {
        errors.push_back(g.where() + quoted(s.name) + " is declared " + relation + " " + quoted(other) +
                         ", which is not a system in this schedule");
        return;
      }
      const SystemDesc& o = g.all[it->second];
      if (&o == &s) {
        errors.push_back(g.where() + quoted(s.name) + " is declared " + relation + " itself");
      } else if (o.phase != s.phase) {
        // after an earlier phase / before a later one holds by construction.
        if ((o.phase < s.phase) != s_after_other)
          errors.push_back(g.where() + quoted(s.name) + " is declared " + relation + " " + quoted(other) +
                           ", which runs in the " + (s_after_other ? "later" : "earlier") + " phase " +
                           std::string(phase_name(o.phase)));
      } else {
        uint32_t u = local_of(g, it->second);
        if (s_after_other) g.declared[u * n + v] = 1;
        else g.declared[v * n + u] = 1;
      }
    };
    for (const std::string& other : s.after) constrain(other, true);
    for (const std::string& other : s.before) constrain(other, false);
  }
}

// Walks predecessors from `start` among unplaced nodes (each has one, or the
// sort would not be stuck) until a node repeats; returns the cycle in run order.
std::vector<uint32_t> find_cycle(const PhaseGraph& g, const std::vector<uint8_t>& placed, uint32_t start) {
  const size_t n = g.n();
  std::vector<uint32_t> path{start};
  while (true) {
    uint32_t cur = path.back();
    uint32_t pred = 0;
    while (placed[pred] || !g.declared[pred * n + cur]) ++pred;
    auto seen = std::find(path.begin(), path.end(), pred);
    if (seen != path.end()) {
      std::vector<uint32_t> cycle(seen, path.end());
      std::reverse(cycle.begin(), cycle.end());
      // Start at the earliest-declared member so the report is stable.
      std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
      return cycle;
    }
    path.push_back(pred);
  }
}

// Kahn's algorithm, lowest declaration index first. A cycle is reported and
// broken at its earliest-declared system so planning can go on.
void order_declared(PhaseGraph& g, std::vector<std::string>& errors) {
  const size_t n = g.n();
  std::vector<uint32_t> indegree(n, 0);
  for (size_t u = 0; u < n; ++u)
    for (size_t v = 0; v < n; ++v) indegree[v] += g.declared[u * n + v];
  std::vector<uint8_t> placed(n, 0);
  g.base_order.clear();
  while (g.base_order.size() < n) {
    uint32_t next = 0;
    while (next < n && (placed[next] || indegree[next] != 0)) ++next;
    if (next == n) {
      uint32_t first_unplaced = static_cast<uint32_t>(std::find(placed.begin(), placed.end(), 0) - placed.begin());
      std::vector<uint32_t> cycle = find_cycle(g, placed, first_unplaced);
      std::string text;
      for (uint32_t c : cycle) text += quoted(g.desc(c).name) + " -> ";
      errors.push_back(g.where() + "after/before constraints form a cycle: " + text + quoted(g.desc(cycle[0]).name));
      next = cycle.front();
    }
    placed[next] = 1;
    g.base_order.push_back(next);
    for (size_t v = 0; v < n; ++v)
      if (g.declared[next * n + v] && !placed[v]) --indegree[v];
  }
  g.position.assign(n, 0);
  for (uint32_t i = 0; i < n; ++i) g.position[g.base_order[i]] = i;
  // Edges a broken cycle left pointing backwards are dropped from here on.
  for (size_t u = 0; u < n; ++u)
    for (size_t v = 0; v < n; ++v)
      if (g.position[u] > g.position[v]) g.declared[u * n + v] = 0;
}

void compute_ancestors(PhaseGraph& g) {
  const size_t n = g.n();
  g.ancestor.assign(n * n, 0);
  for (uint32_t v : g.base_order)
    for (uint32_t u = 0; u < n; ++u) {
      if (!g.declared[u * n + v]) continue;
      g.ancestor[v * n + u] = 1;
      for (size_t w = 0; w < n; ++w) g.ancestor[v * n + w] |= g.ancestor[u * n + w];
    }
}

struct SharedAccess {
  ComponentInfo component;
  bool first_writes;
  bool second_writes;
};

// Components both touch where at least one writes, in `a`'s declaration order.
std::vector<SharedAccess> shared_access(const SystemDesc& a, const SystemDesc& b) {
  std::vector<SharedAccess> shared;
  auto consider = [&](const ComponentInfo& c) {
    bool aw = a.writes.contains(c.id);
    bool bw = b.writes.contains(c.id);
    bool br = b.reads.contains(c.id);
    if ((aw && (bw || br)) || (!aw && bw)) shared.push_back({c, aw, bw});
  };
  for (const ComponentInfo& c : a.writes.items) consider(c);
  for (const ComponentInfo& c : a.reads.items)
    if (!a.writes.contains(c.id)) consider(c);
  return shared;
}

std::string conflict_message(const PhaseGraph& g, const SystemDesc& a, const SystemDesc& b,
                             const std::vector<SharedAccess>& shared) {
  std::string on;
  for (const SharedAccess& s : shared) {
    if (!on.empty()) on += ", ";
    std::string who = s.first_writes && s.second_writes ? "written by both"
                      : s.first_writes ? "written by " + quoted(a.name) + ", read by " + quoted(b.name)
                                       : "read by " + quoted(a.name) + ", written by " + quoted(b.name);
    on += std::string(s.component.name) + " (" + who + ")";
  }
  return g.where() + quoted(a.name) + " and " + quoted(b.name) + " conflict on " + on +
         " with no order between them; add .after = {\"" + a.name + "\"} to " + quoted(b.name) +
         " or .after = {\"" + b.name + "\"} to " + quoted(a.name);
}

// Fills plan.dependencies for the phase's members: declared edges plus data
// dependencies oriented by declared order (or by base order for conflicts).
void add_dependencies(const PhaseGraph& g, SchedulePlan& plan) {
  const size_t n = g.n();
  std::vector<Dependency> table(n * n);  // [v*n+u]: v depends on u
  std::vector<uint8_t> present(n * n, 0);
  for (uint32_t u = 0; u < n; ++u)
    for (uint32_t v = 0; v < n; ++v)
      if (g.declared[u * n + v]) {
        present[v * n + u] = 1;
        table[v * n + u].declared = true;
      }
  for (uint32_t a = 0; a < n; ++a)
    for (uint32_t b = a + 1; b < n; ++b) {
      std::vector<SharedAccess> shared = shared_access(g.desc(a), g.desc(b));
      if (shared.empty()) continue;
      auto [first, second] = g.position[a] < g.position[b] ? std::pair{a, b} : std::pair{b, a};
      Dependency& d = table[second * n + first];
      present[second * n + first] = 1;
      for (const SharedAccess& s : shared) d.data.push_back(s.component);
      if (!g.ancestor[second * n + first]) {
        d.unordered = true;
        plan.conflicts.push_back(conflict_message(g, g.desc(a), g.desc(b), shared));
      }
    }
  for (uint32_t v = 0; v < n; ++v) {
    std::vector<Dependency>& out = plan.dependencies[g.members[v]];
    for (uint32_t u = 0; u < n; ++u)
      if (present[v * n + u]) {
        table[v * n + u].on = g.members[u];
        out.push_back(std::move(table[v * n + u]));
      }
  }
}

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Stage by stage: a stage's parallel systems (declaration order, or a random
// permutation when `rng` is set), then its serial ones in declaration order.
// Serial systems are never permuted: they change state the registry cannot
// split by component (the frame graph), so their order is the contract.
std::vector<uint32_t> stage_major_order(const PhasePlan& phase, std::span<const SystemDesc> systems, uint64_t* rng) {
  std::vector<uint32_t> order;
  for (const std::vector<uint32_t>& stage : phase.stages) {
    const size_t first = order.size();
    for (uint32_t s : stage)
      if (!systems[s].serial) order.push_back(s);
    if (rng)  // Fisher-Yates with splitmix64: the same seed gives the same orders on every platform
      for (size_t i = order.size() - first; i > 1; --i)
        std::swap(order[first + i - 1], order[first + static_cast<size_t>(splitmix64(*rng) % i)]);
    for (uint32_t s : stage)
      if (systems[s].serial) order.push_back(s);
  }
  return order;
}

// Stages and execution order; every dependency points forward in base order,
// so walking base order sees each system after all it depends on.
void finish_phase(const PhaseGraph& g, SchedulePlan& plan, PhasePlan& out) {
  uint32_t stage_count = 0;
  for (uint32_t v : g.base_order) {
    uint32_t global = g.members[v];
    uint32_t stage = 0;
    for (const Dependency& d : plan.dependencies[global]) stage = std::max(stage, plan.stage[d.on] + 1);
    plan.stage[global] = stage;
    stage_count = std::max(stage_count, stage + 1);
  }
  out.stages.assign(stage_count, {});
  for (uint32_t global : g.members) out.stages[plan.stage[global]].push_back(global);
  out.order = stage_major_order(out, g.all, nullptr);
}

}  // namespace

SchedulePlan plan_schedule(std::span<const SystemDesc> systems) {
  SchedulePlan plan;
  plan.dependencies.resize(systems.size());
  plan.stage.resize(systems.size(), 0);
  NameIndex names;
  for (uint32_t i = 0; i < systems.size(); ++i)
    if (!names.emplace(systems[i].name, i).second)
      plan.ordering_errors.push_back("two systems are named " + quoted(systems[i].name));

  for (size_t p = 0; p < kPhaseCount; ++p) {
    PhaseGraph g{systems, static_cast<Phase>(p), {}, {}, {}, {}, {}};
    for (uint32_t i = 0; i < systems.size(); ++i)
      if (systems[i].phase == g.phase) g.members.push_back(i);
    if (g.members.empty()) continue;
    collect_declared_edges(g, names, plan.ordering_errors);
    order_declared(g, plan.ordering_errors);
    compute_ancestors(g);
    add_dependencies(g, plan);
    PhasePlan& out = plan.phases.emplace_back();
    out.phase = g.phase;
    out.systems = g.members;
    finish_phase(g, plan, out);
  }
  return plan;
}

std::vector<uint32_t> shuffled_order(const PhasePlan& phase, std::span<const SystemDesc> systems,
                                     uint64_t& rng_state) {
  return stage_major_order(phase, systems, &rng_state);
}

}  // namespace penumbra::ecs
