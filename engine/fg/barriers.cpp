// Compile step 6: one barrier batch per pass. Walking each resource's uses in
// execution order, consecutive reads in the same layout form one group that
// needs no barriers among its members: the barrier into the group covers all
// of their stages, and the next write waits for all of them. Between groups a
// barrier is needed when either side writes or the image layout changes.
#include <vector>

#include "fg/compile_steps.h"

namespace penumbra::fg::detail {
namespace {

struct PassUse {
  uint32_t pass;
  const ResourceAccess* access;
};

Barrier make_barrier(const ResourceInfo& info, const ResourceState& src, const ResourceState& dst) {
  Barrier b;
  b.resource = info.id;
  b.name = info.name;
  b.is_image = info.is_image;
  b.image = info.image;
  b.buffer = info.buffer;
  b.src = src;
  b.dst = dst;
  return b;
}

bool needs_barrier(const ResourceState& before, const ResourceState& after, bool is_image) {
  if (is_image && before.layout != after.layout) return true;
  // A buffer nothing touched before has nothing to wait for.
  if (!is_image && before.uses == 0 && before.stages == Stage::None) return false;
  return before.writes() || after.writes();
}

}  // namespace

void derive_barriers(GraphState& s) {
  CompiledGraph& out = s.result;
  std::vector<std::vector<PassUse>> uses(out.resources.size());
  for (const CompiledPass& p : out.passes) {
    for (const ResourceAccess& a : p.accesses) uses[a.resource].push_back(PassUse{p.index, &a});
  }
  // Barriers are appended resource by resource, so each batch is sorted by id.
  std::vector<std::vector<Barrier>> batches(out.passes.size());
  for (ResourceInfo& info : out.resources) {
    const std::vector<PassUse>& list = uses[info.id];
    ResourceState previous = info.initial;
    for (size_t begin = 0; begin < list.size();) {
      ResourceState group = list[begin].access->state;
      size_t end = begin + 1;
      while (!group.writes() && end < list.size() && !list[end].access->writes &&
             list[end].access->state.layout == group.layout) {
        group.uses |= list[end].access->state.uses;
        group.stages |= list[end].access->state.stages;
        ++end;
      }
      if (needs_barrier(previous, group, info.is_image)) {
        batches[list[begin].pass].push_back(make_barrier(info, previous, group));
      }
      previous = group;
      begin = end;
    }
    // Imported resources leave in their declared final state; the rest as last used.
    const std::optional<ResourceState>& final_state = s.resources[info.id].final_state;
    if (final_state && *final_state != previous) {
      out.final_barriers.push_back(make_barrier(info, previous, *final_state));
      previous = *final_state;
    }
    info.end_state = previous;
  }
  for (CompiledPass& p : out.passes) p.barriers = std::move(batches[p.index]);
}

}  // namespace penumbra::fg::detail
