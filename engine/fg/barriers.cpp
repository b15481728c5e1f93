// Compile step 6: one barrier batch per pass. Walking each resource's uses in
// execution order, consecutive reads in the same layout form one group that
// needs no barriers among its members: the barrier into the group covers all
// of their stages, and the next write waits for all of them. Between groups a
// barrier is needed when either side writes or the image layout changes.
#include <vector>

#include <algorithm>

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
  std::vector<std::vector<Barrier>> batches(out.passes.size());
  // Lifetimes in the order they start, so that a transient sharing an
  // earlier one's slot (ResourceInfo::aliases) sees where that one ended.
  std::vector<ResourceInfo*> order;
  for (ResourceInfo& info : out.resources) order.push_back(&info);
  std::stable_sort(order.begin(), order.end(),
                   [](const ResourceInfo* a, const ResourceInfo* b) { return a->first_pass < b->first_pass; });
  for (ResourceInfo* resource : order) {
    ResourceInfo& info = *resource;
    if (info.aliases != kInvalidResource) {  // contents undefined, after the earlier occupant's last use
      const ResourceState& before = out.resources[info.aliases].end_state;
      info.initial = ResourceState{before.uses, before.stages, Layout::Undefined};
    }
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
  // Each batch, and the final barriers, by resource id.
  const auto by_id = [](const Barrier& a, const Barrier& b) { return a.resource < b.resource; };
  for (std::vector<Barrier>& batch : batches) std::stable_sort(batch.begin(), batch.end(), by_id);
  std::stable_sort(out.final_barriers.begin(), out.final_barriers.end(), by_id);
  for (CompiledPass& p : out.passes) p.barriers = std::move(batches[p.index]);
}

}  // namespace penumbra::fg::detail
