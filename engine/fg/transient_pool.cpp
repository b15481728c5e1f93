#include "fg/transient_pool.h"

#include "core/assert.h"
#include "fg/backend.h"

namespace penumbra::fg {

void TransientPool::begin_acquire() {
  for (Slot& s : slots_) s.taken = false;
}

uint32_t TransientPool::acquire(const PoolKey& key, uint64_t frame, std::string_view debug_name, bool* reused) {
  // Lowest index first, so the assignment is deterministic.
  for (uint32_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    if (!s.live || s.taken || !(s.key == key)) continue;
    s.taken = true;
    s.last_frame = frame;
    if (reused) *reused = true;
    return i;
  }
  uint32_t index = 0;
  while (index < slots_.size() && slots_[index].live) ++index;
  if (index == slots_.size()) slots_.emplace_back();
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

uint64_t TransientPool::realize(uint32_t index, Backend& backend) {
  Slot& s = slots_.at(index);
  PENUMBRA_ASSERT(s.live, "transient pool slot " + std::to_string(index) + " is not live");
  if (s.physical == 0) {
    s.physical = s.key.is_image ? backend.create_image(s.key.image, s.key.usage, s.debug_name)
                                : backend.create_buffer(s.key.buffer, s.key.usage, s.debug_name);
    PENUMBRA_ASSERT(s.physical != 0, "the backend returned no object for transient '" + s.debug_name + "'");
  }
  return s.physical;
}

void TransientPool::remember_state(uint32_t index, const ResourceState& state) {
  Slot& s = slots_.at(index);
  s.has_history = true;
  s.last_state = state;
}

void TransientPool::end_frame(uint64_t frame, Backend& backend) {
  for (Slot& s : slots_) {
    if (s.live && frame - s.last_frame > max_idle_frames_) destroy(s, backend);
  }
}

void TransientPool::release_all(Backend& backend) {
  for (Slot& s : slots_) {
    if (s.live) destroy(s, backend);
  }
  slots_.clear();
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
