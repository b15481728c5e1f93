#include "fg/transient_pool.h"

#include <string>
#include <vector>

#include "core/assert.h"
#include "fg/backend.h"

namespace penumbra::fg {

void TransientPool::begin_acquire() {
  for (Slot& s : slots_) s.taken = false;
  for (Group& g : groups_) g.taken = false;
}

uint32_t TransientPool::vacant_slot() {
  uint32_t index = 0;
  while (index < slots_.size() && slots_[index].live) ++index;
  if (index == slots_.size()) slots_.emplace_back();
  return index;
}

uint32_t TransientPool::acquire(const PoolKey& key, uint64_t frame, std::string_view debug_name, bool* reused) {
  // Lowest index first, so the assignment is deterministic.
  for (uint32_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    if (!s.live || s.taken || s.group >= 0 || !(s.key == key)) continue;
    s.taken = true;
    s.last_frame = frame;
    if (reused) *reused = true;
    return i;
  }
  const uint32_t index = vacant_slot();
  Slot& s = slots_[index];
  s = Slot{};
  s.key = key;
  s.live = true;
  s.taken = true;
  s.last_frame = frame;
  s.debug_name = std::string(debug_name);
  if (reused) *reused = false;
  return index;
}

uint32_t TransientPool::acquire_group(std::span<const PoolKey> keys, std::span<const std::string> debug_names,
                                     uint64_t frame, bool* reused) {
  PENUMBRA_ASSERT(keys.size() == debug_names.size() && keys.size() > 1, "acquire_group: a group of two or more");
  auto same_keys = [&](const Group& g) {
    if (g.slots.size() != keys.size()) return false;
    for (size_t i = 0; i < keys.size(); ++i)
      if (!(slots_[g.slots[i]].key == keys[i])) return false;
    return true;
  };
  for (uint32_t i = 0; i < groups_.size(); ++i) {  // lowest index first: deterministic
    Group& g = groups_[i];
    if (!g.live || g.taken || !same_keys(g)) continue;
    g.taken = true;
    for (uint32_t slot : g.slots) {
      slots_[slot].taken = true;
      slots_[slot].last_frame = frame;
    }
    if (reused) *reused = true;
    return i;
  }
  uint32_t index = 0;
  while (index < groups_.size() && groups_[index].live) ++index;
  if (index == groups_.size()) groups_.emplace_back();
  Group& g = groups_[index];
  g = Group{};
  g.live = g.taken = true;
  for (size_t i = 0; i < keys.size(); ++i) {
    const uint32_t slot = vacant_slot();
    Slot& s = slots_[slot];
    s = Slot{};
    s.key = keys[i];
    s.live = s.taken = true;
    s.last_frame = frame;
    s.debug_name = debug_names[i];
    s.group = static_cast<int>(index);
    groups_[index].slots.push_back(slot);
  }
  if (reused) *reused = false;
  return index;
}

std::optional<ResourceState> TransientPool::history(uint32_t index) const {
  const Slot& s = slots_.at(index);
  if (s.group >= 0) {
    const Group& g = groups_[static_cast<size_t>(s.group)];
    return g.has_history ? std::optional(g.last_state) : std::nullopt;
  }
  return s.has_history ? std::optional(s.last_state) : std::nullopt;
}

uint64_t TransientPool::realize(uint32_t index, Backend& backend) {
  Slot& s = slots_.at(index);
  PENUMBRA_ASSERT(s.live, "transient pool slot " + std::to_string(index) + " is not live");
  if (s.physical == 0 && s.group >= 0) {
    const Group& g = groups_[static_cast<size_t>(s.group)];
    std::vector<SharedMemoryObject> objects;
    for (uint32_t member : g.slots) {
      const Slot& m = slots_[member];
      objects.push_back({m.key.is_image, m.key.image, m.key.buffer, m.key.usage, m.debug_name});
    }
    const std::vector<uint64_t> physical = backend.create_sharing_memory(objects);
    PENUMBRA_ASSERT(physical.size() == g.slots.size(), "the backend realized a memory group only in part");
    for (size_t i = 0; i < physical.size(); ++i) slots_[g.slots[i]].physical = physical[i];
  }
  if (s.physical == 0) {
    s.physical = s.key.is_image ? backend.create_image(s.key.image, s.key.usage, s.debug_name)
                                : backend.create_buffer(s.key.buffer, s.key.usage, s.debug_name);
    PENUMBRA_ASSERT(s.physical != 0, "the backend returned no object for transient '" + s.debug_name + "'");
  }
  return s.physical;
}

void TransientPool::remember_state(uint32_t index, const ResourceState& state) {
  Slot& s = slots_.at(index);
  if (s.group >= 0) {
    Group& g = groups_[static_cast<size_t>(s.group)];
    g.has_history = true;
    g.last_state = state;
    return;
  }
  s.has_history = true;
  s.last_state = state;
}

// A group's members are taken together, so they idle out together.
void TransientPool::end_frame(uint64_t frame, Backend& backend) {
  for (Slot& s : slots_) {
    if (s.live && frame - s.last_frame > max_idle_frames_) {
      if (s.group >= 0) groups_[static_cast<size_t>(s.group)] = Group{};
      destroy(s, backend);
    }
  }
}

void TransientPool::release_all(Backend& backend) {
  for (Slot& s : slots_) {
    if (s.live) destroy(s, backend);
  }
  slots_.clear();
  groups_.clear();
}

uint32_t TransientPool::realized_count() const {
  uint32_t n = 0;
  for (const Slot& s : slots_) n += s.live && s.physical != 0 ? 1u : 0u;
  return n;
}

void TransientPool::destroy(Slot& s, Backend& backend) {
  if (s.physical != 0) {
    if (s.key.is_image) {
      backend.destroy_image(s.physical);
    } else {
      backend.destroy_buffer(s.physical);
    }
  }
  s = Slot{};  // vacant: free for a new key
}

}  // namespace penumbra::fg
