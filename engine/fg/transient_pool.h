#pragma once
// Physical objects behind transient resources, kept across frames. The graph
// is rebuilt every frame, but the same descriptor with the same usage gets the
// same physical object back, so steady-state frames create nothing. compile()
// only assigns slots (acquire); execute() realizes a slot through the backend
// the first time it is needed; end_frame() destroys slots left unused for more
// than `max_idle_frames` frames. Each slot also remembers the state its last
// frame left it in, so the first barrier of the next frame waits for that work.
// Within one frame two transients share a slot only when they have the same
// key and the second's lifetime begins after the first's ended (aliasing,
// decided by compile step 5, not by the pool). Slots of different keys whose
// lifetimes do not overlap may form a memory group (acquire_group): objects
// made together into one allocation (Backend::create_sharing_memory), taken,
// kept and destroyed together, with one history: the state the group's
// memory was last left in, whichever member left it.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fg/resources.h"

namespace penumbra::fg {

class Backend;

struct PoolKey {
  bool is_image = true;
  ImageDesc image;
  BufferDesc buffer;
  UseMask usage = 0;
  friend bool operator==(const PoolKey&, const PoolKey&) = default;
};

class TransientPool {
 public:
  struct Slot {
    PoolKey key;
    bool live = false;        // false: a vacated entry, free for a new key
    bool taken = false;       // acquired by the frame being compiled
    uint64_t physical = 0;    // 0 until realized
    uint64_t last_frame = 0;  // last frame that acquired it
    bool has_history = false; // a frame has executed with it
    ResourceState last_state; // what that frame left it in
    std::string debug_name;
    int group = -1;           // its memory group, or -1: memory of its own
  };
  struct Group {
    std::vector<uint32_t> slots;  // in the order their lifetimes follow each other
    bool live = false;
    bool taken = false;
    bool has_history = false;
    ResourceState last_state;     // what the last frame left the shared memory in
  };

  explicit TransientPool(uint32_t max_idle_frames = 3) : max_idle_frames_(max_idle_frames) {}
  TransientPool(const TransientPool&) = delete;
  TransientPool& operator=(const TransientPool&) = delete;

  // Forget which slots the current frame took (a new compile of the frame).
  void begin_acquire();
  // A slot for `key` not yet taken this frame: an existing one with the same
  // key if there is one (`reused` = true), else a new, unrealized one.
  uint32_t acquire(const PoolKey& key, uint64_t frame, std::string_view debug_name, bool* reused);
  // A group for these keys (in this order) not yet taken this frame: an
  // existing one of the same keys (`reused` = true), else new unrealized slots.
  uint32_t acquire_group(std::span<const PoolKey> keys, std::span<const std::string> debug_names, uint64_t frame,
                         bool* reused);
  // The physical object of a slot, created through the backend on first need
  // (a group member: the whole group at once).
  uint64_t realize(uint32_t slot, Backend& backend);
  // What the frame left the slot's object (a group member: the group's memory) in.
  void remember_state(uint32_t slot, const ResourceState& state);
  // What the last frame left the slot's memory in; nullopt: no frame yet.
  std::optional<ResourceState> history(uint32_t slot) const;
  // Destroy live slots not acquired in the last `max_idle_frames` frames.
  void end_frame(uint64_t frame, Backend& backend);
  // Destroy everything (shutdown, or before the backend goes away).
  void release_all(Backend& backend);

  const Slot& slot(uint32_t index) const { return slots_.at(index); }
  const Group& group(uint32_t index) const { return groups_.at(index); }
  uint32_t slot_count() const { return static_cast<uint32_t>(slots_.size()); }
  uint32_t realized_count() const;
  uint32_t max_idle_frames() const { return max_idle_frames_; }

 private:
  void destroy(Slot& slot, Backend& backend);
  uint32_t vacant_slot();

  std::vector<Slot> slots_;
  std::vector<Group> groups_;
  uint32_t max_idle_frames_;
};

}  // namespace penumbra::fg
