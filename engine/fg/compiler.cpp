// FrameGraph::compile(): a numbered recipe of small steps (compile_steps.h).
// Everything iterates in declaration order so that the same graph always
// compiles to the same plan.
#include <algorithm>
#include <functional>
#include <map>
#include <queue>

#include "fg/compile_steps.h"
#include "fg/frame_graph.h"

namespace penumbra::fg {

Status FrameGraph::compile() {
  detail::GraphState& s = state_;
  s.result = CompiledGraph{};
  s.compiled = false;
  detail::count_references(s);                  // 1. how many live consumers each version and pass has
  detail::cull_from_sinks(s);                   // 2. drop passes no sink needs, keeping the reason
  if (Status ordered = detail::order_passes(s); !ordered.ok()) {
    return ordered;                             // 3. producer -> consumer order; a cycle is an error
  }
  detail::compute_lifetimes(s);                 // 4. first and last use of every resource
  detail::assign_transients(s, pool_);          // 5. pool slots behind the transients
  detail::derive_barriers(s);                   // 6. one barrier batch per pass, final barriers
  s.compiled = true;
  remember_persistent();                        // 7. the end states persistent resources carry over
  return Ok{};
}

namespace detail {
namespace {

std::string quoted(const std::string& name) { return "'" + name + "'"; }

bool pinned(const PassNode& p) { return p.side_effect || p.writes_imported; }

VersionNode& version_of(GraphState& s, const ResourceAccess& a, uint32_t v) {
  return s.resources[a.resource].versions[v];
}

std::string cull_reason(GraphState& s, const PassNode& p) {
  std::string reason;
  for (const ResourceAccess& a : p.accesses) {
    if (!a.writes) continue;
    const VersionNode& v = version_of(s, a, a.version_written);
    const std::string name = quoted(a.name) + " v" + std::to_string(a.version_written);
    if (!reason.empty()) reason += "; ";
    if (v.readers.empty()) {
      reason += "nothing reads " + name;
      continue;
    }
    reason += name + " is read only by culled passes";
    for (uint32_t r : v.readers) reason += " " + quoted(s.passes[r]->name);
  }
  return reason.empty() ? "writes nothing and has no side effect" : reason;
}

}  // namespace

// 1. A version is needed once per reader (a writer reads the version it
//    overwrites) and once more if it is a sink; a pass is needed once per
//    version it writes that is needed.
void count_references(GraphState& s) {
  for (ResourceNode& r : s.resources) {
    for (VersionNode& v : r.versions) v.refcount = static_cast<uint32_t>(v.readers.size()) + (v.sink ? 1u : 0u);
  }
  for (auto& p : s.passes) {
    p->culled = false;
    p->order = kNoPass;
    p->refcount = 0;
    p->writes_imported = false;
    for (const ResourceAccess& a : p->accesses) {
      if (!a.writes) continue;
      if (s.resources[a.resource].imported) p->writes_imported = true;
      if (version_of(s, a, a.version_written).refcount > 0) ++p->refcount;
    }
  }
}

// 2. Frostbite-style flood from the unneeded: a pass nobody needs is culled,
//    which releases what it read, which may leave its producers unneeded. A
//    pass with a side effect or writing an imported resource always stays.
void cull_from_sinks(GraphState& s) {
  std::vector<uint32_t> unneeded;
  for (const auto& p : s.passes) {
    if (p->refcount == 0 && !pinned(*p)) unneeded.push_back(p->declaration);
  }
  while (!unneeded.empty()) {
    PassNode& p = *s.passes[unneeded.back()];
    unneeded.pop_back();
    if (p.culled) continue;
    p.culled = true;
    for (const ResourceAccess& a : p.accesses) {
      VersionNode& consumed = version_of(s, a, a.version_read);
      if (--consumed.refcount > 0 || consumed.producer == kNoPass) continue;
      PassNode& producer = *s.passes[consumed.producer];
      if (--producer.refcount == 0 && !pinned(producer)) unneeded.push_back(producer.declaration);
    }
  }
  for (const auto& p : s.passes) {
    if (p->culled) s.result.culled.push_back(CulledPass{p->declaration, p->name, cull_reason(s, *p), p->owner});
  }
}

namespace {

using EdgeMap = std::map<std::pair<uint32_t, uint32_t>, std::string>;  // (from, to) -> why, for cycle reports

// Producer -> reader (read after write), reader of v -> writer of v+1 (write
// after read), explicit add_dependency(); only between surviving passes.
EdgeMap collect_edges(const GraphState& s) {
  EdgeMap edges;
  auto add_edge = [&](uint32_t from, uint32_t to, const std::string& why) {
    if (from == kNoPass || to == kNoPass || from == to) return;
    if (s.passes[from]->culled || s.passes[to]->culled) return;
    edges.emplace(std::make_pair(from, to), why);
  };
  for (const ResourceNode& r : s.resources) {
    for (size_t k = 0; k < r.versions.size(); ++k) {
      const VersionNode& v = r.versions[k];
      const uint32_t next_writer = k + 1 < r.versions.size() ? r.versions[k + 1].producer : kNoPass;
      const std::string name = quoted(r.name) + " v" + std::to_string(k);
      for (uint32_t reader : v.readers) {
        add_edge(v.producer, reader, "reads " + name);
        if (next_writer != kNoPass) {
          add_edge(reader, next_writer, "overwrites " + name + " after " + quoted(s.passes[reader]->name) + " reads it");
        }
      }
    }
  }
  for (auto [before, after] : s.dependencies) add_edge(before, after, "add_dependency()");
  return edges;
}

// Every pass Kahn's algorithm left unordered has an unordered predecessor:
// walk back until a pass repeats and report that loop in forward order,
// starting from the pass declared first.
std::string describe_cycle(const GraphState& s, const EdgeMap& edges) {
  std::vector<uint32_t> path;
  std::vector<int> seen(s.passes.size(), -1);
  uint32_t at = kNoPass;
  for (const auto& p : s.passes) {
    if (!p->culled && p->order == kNoPass) {
      at = p->declaration;
      break;
    }
  }
  while (seen[at] < 0) {
    seen[at] = static_cast<int>(path.size());
    path.push_back(at);
    for (const auto& [edge, why] : edges) {
      if (edge.second == at && s.passes[edge.first]->order == kNoPass) {
        at = edge.first;
        break;
      }
    }
  }
  std::vector<uint32_t> cycle(path.begin() + seen[at], path.end());
  std::reverse(cycle.begin(), cycle.end());
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  std::string message = "frame graph has a dependency cycle:";
  for (size_t i = 0; i < cycle.size(); ++i) {
    const uint32_t from = cycle[i], to = cycle[(i + 1) % cycle.size()];
    message += (i ? ", " : " ") + quoted(s.passes[from]->name) + " -> " + quoted(s.passes[to]->name) + " (" +
               edges.at({from, to}) + ")";
  }
  return message;
}

}  // namespace

// 3. Kahn's algorithm over the surviving passes, always taking the ready pass
//    declared first, so the order is deterministic and stays close to the
//    order the passes were written in.
Status order_passes(GraphState& s) {
  const EdgeMap edges = collect_edges(s);
  std::vector<std::vector<uint32_t>> successors(s.passes.size());
  std::vector<uint32_t> indegree(s.passes.size(), 0);
  for (const auto& [edge, why] : edges) {
    successors[edge.first].push_back(edge.second);
    ++indegree[edge.second];
  }
  std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
  size_t alive = 0;
  for (const auto& p : s.passes) {
    if (p->culled) continue;
    ++alive;
    if (indegree[p->declaration] == 0) ready.push(p->declaration);
  }
  while (!ready.empty()) {
    PassNode& p = *s.passes[ready.top()];
    ready.pop();
    p.order = static_cast<uint32_t>(s.result.passes.size());
    CompiledPass compiled{p.order, p.declaration, p.name, p.side_effect, p.accesses, {}, p.owner};
    std::sort(compiled.accesses.begin(), compiled.accesses.end(),
              [](const ResourceAccess& a, const ResourceAccess& b) { return a.resource < b.resource; });
    s.result.passes.push_back(std::move(compiled));
    for (uint32_t succ : successors[p.declaration]) {
      if (--indegree[succ] == 0) ready.push(succ);
    }
  }
  if (s.result.passes.size() == alive) return Ok{};
  const std::string message = describe_cycle(s, edges);
  s.result.passes.clear();
  return Error{message};
}

// 4. Lifetimes in executed-pass indices, and the union of uses (which the
//    pool needs as creation flags).
void compute_lifetimes(GraphState& s) {
  for (size_t id = 0; id < s.resources.size(); ++id) {
    const ResourceNode& r = s.resources[id];
    ResourceInfo info;
    info.id = static_cast<ResourceId>(id);
    info.name = r.name;
    info.is_image = r.is_image;
    info.imported = r.imported;
    info.image = r.image;
    info.buffer = r.buffer;
    info.versions = static_cast<uint32_t>(r.versions.size());
    info.initial = r.initial;
    s.result.resources.push_back(info);
  }
  for (const CompiledPass& p : s.result.passes) {
    for (const ResourceAccess& a : p.accesses) {
      ResourceInfo& info = s.result.resources[a.resource];
      info.uses |= a.state.uses;
      if (info.first_pass == kNoPass) info.first_pass = p.index;
      info.last_pass = p.index;
    }
  }
}

}  // namespace detail
}  // namespace penumbra::fg
