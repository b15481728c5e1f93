// Compile step 5 (compile_steps.h): the pool objects and the memory behind
// the frame's transients.
//
//   a. Transients of one description (PoolKey) whose lifetimes follow each
//      other share one object, a virtual slot: the later aliases the earlier.
//   b. Virtual slots of different descriptions whose lifetimes follow each
//      other share one allocation, a memory group (Backend::create_sharing_memory):
//      each slot joins the group whose last member ended before it begins and
//      that grows least by taking it (none grows by more than the slot).
//   c. Each virtual slot takes its pool slot, alone (TransientPool::acquire)
//      or with its group (acquire_group): the same objects as last frame when
//      the descriptions and the groups are the same.
//
// A sink's contents are what the frame is for: it shares neither. Whatever
// shares starts where the earlier occupant ended (ResourceInfo::aliases); the
// first of a slot or a group where the last frame left it. Contents are
// discarded either way (layout Undefined).
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "fg/compile_steps.h"

namespace penumbra::fg::detail {
namespace {

uint64_t resource_bytes(const ResourceInfo& info) { return info.is_image ? image_bytes(info.image) : info.buffer.size; }

// Transients in the order their lifetimes start (ties: declaration order),
// so each looks for a slot among those whose occupants have already ended.
std::vector<ResourceInfo*> by_first_use(CompiledGraph& out) {
  std::vector<ResourceInfo*> order;
  for (ResourceInfo& info : out.resources)
    if (!info.imported && info.used()) order.push_back(&info);
  std::stable_sort(order.begin(), order.end(),
                   [](const ResourceInfo* a, const ResourceInfo* b) { return a->first_pass < b->first_pass; });
  return order;
}

bool is_sink(const GraphState& s, const ResourceInfo& info) {
  const std::vector<VersionNode>& versions = s.resources[info.id].versions;
  return std::any_of(versions.begin(), versions.end(), [](const VersionNode& v) { return v.sink; });
}

struct VirtualSlot {
  PoolKey key;
  std::vector<ResourceInfo*> occupants;  // in lifetime order
  uint32_t first_pass = 0;
  uint32_t last_pass = 0;  // kNoPass: a sink holds it to the end of the frame
  uint64_t bytes = 0;
};

struct MemoryGroup {
  std::vector<size_t> members;  // virtual slots, in lifetime order
  uint32_t last_pass = 0;       // kNoPass: never shared
  uint64_t bytes = 0;           // the largest member's
};

// a. One object per run of same-key transients.
std::vector<VirtualSlot> share_objects(GraphState& s) {
  std::vector<VirtualSlot> slots;
  for (ResourceInfo* info : by_first_use(s.result)) {
    info->bytes = resource_bytes(*info);
    const PoolKey key{info->is_image, info->is_image ? info->image : ImageDesc{},
                      info->is_image ? BufferDesc{} : info->buffer, info->uses};
    const uint32_t last = is_sink(s, *info) ? kNoPass : info->last_pass;
    auto free = std::find_if(slots.begin(), slots.end(), [&](const VirtualSlot& slot) {
      return slot.key == key && slot.last_pass < info->first_pass;
    });
    if (free == slots.end()) {
      slots.push_back({key, {info}, info->first_pass, last, info->bytes});
      continue;
    }
    info->aliases = free->occupants.back()->id;
    s.result.aliased_bytes += info->bytes;
    free->occupants.push_back(info);
    free->last_pass = last;
  }
  return slots;
}

// b. Memory groups over the virtual slots (in the order they begin).
std::vector<MemoryGroup> share_memory(const std::vector<VirtualSlot>& slots) {
  std::vector<MemoryGroup> groups;
  for (size_t i = 0; i < slots.size(); ++i) {
    const VirtualSlot& slot = slots[i];
    MemoryGroup* best = nullptr;
    uint64_t best_growth = 0;
    for (MemoryGroup& group : groups) {
      if (slot.last_pass == kNoPass || group.last_pass == kNoPass || group.last_pass >= slot.first_pass) continue;
      const uint64_t growth = std::max(group.bytes, slot.bytes) - group.bytes;
      if (!best || growth < best_growth) {
        best = &group;
        best_growth = growth;
      }
    }
    if (!best) {
      groups.push_back({{i}, slot.last_pass, slot.bytes});
      continue;
    }
    best->members.push_back(i);
    best->last_pass = slot.last_pass;
    best->bytes = std::max(best->bytes, slot.bytes);
  }
  return groups;
}

// c. The pool slots of one group's virtual slots; the chain of aliases
// through the group's members, and where the first begins.
void take_pool_slots(GraphState& s, TransientPool& pool, const std::vector<VirtualSlot>& slots,
                     const MemoryGroup& group) {
  std::vector<uint32_t> pool_slots;
  bool reused = false;
  if (group.members.size() == 1) {
    const VirtualSlot& slot = slots[group.members.front()];
    pool_slots.push_back(pool.acquire(slot.key, s.frame, slot.occupants.front()->name, &reused));
  } else {
    std::vector<PoolKey> keys;
    std::vector<std::string> names;
    uint64_t total = 0;
    for (size_t m : group.members) {
      keys.push_back(slots[m].key);
      names.push_back(slots[m].occupants.front()->name);
      total += slots[m].bytes;
    }
    pool_slots = pool.group(pool.acquire_group(keys, names, s.frame, &reused)).slots;
    s.result.aliased_bytes += total - group.bytes;
    for (size_t k = 1; k < group.members.size(); ++k) {
      ResourceInfo& first = *slots[group.members[k]].occupants.front();
      first.aliases = slots[group.members[k - 1]].occupants.back()->id;
      first.aliases_memory = true;
    }
  }
  for (size_t k = 0; k < group.members.size(); ++k) {
    const std::vector<ResourceInfo*>& occupants = slots[group.members[k]].occupants;
    for (size_t j = 0; j < occupants.size(); ++j) {
      occupants[j]->pool_slot = static_cast<int>(pool_slots[k]);
      occupants[j]->pool_reused = reused || j > 0;
    }
  }
  ResourceInfo& first = *slots[group.members.front()].occupants.front();
  if (const std::optional<ResourceState> history = pool.history(pool_slots.front()))
    first.initial = ResourceState{history->uses, history->stages, Layout::Undefined};
}

}  // namespace

void assign_transients(GraphState& s, TransientPool& pool) {
  pool.begin_acquire();
  const std::vector<VirtualSlot> slots = share_objects(s);
  for (const MemoryGroup& group : share_memory(slots)) take_pool_slots(s, pool, slots, group);
}

}  // namespace penumbra::fg::detail
