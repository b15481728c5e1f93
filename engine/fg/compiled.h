#pragma once
// What FrameGraph::compile() produces and the backend consumes: the surviving
// passes in execution order, each with its accesses and the one barrier batch
// to record before it, the culled passes with a reason, resource lifetimes and
// the final barriers of imported resources. Plain data; the plan dumps print it.
#include <cstdint>
#include <string>
#include <vector>

#include "fg/handles.h"
#include "fg/resources.h"

namespace penumbra::fg {

inline constexpr uint32_t kNoPass = UINT32_MAX;

// One resource as one pass uses it (several declarations of the same resource
// in one pass are merged into one access).
struct ResourceAccess {
  ResourceId resource = kInvalidResource;
  std::string name;
  bool is_image = true;
  uint32_t version_read = 0;     // the version the pass sees on entry
  uint32_t version_written = 0;  // == version_read unless writes
  bool writes = false;
  ResourceState state;  // the uses, stages and layout the pass needs
};

// A synchronization2-style barrier: everything in `src` must finish (and its
// writes be visible) before `dst`; for images, also a layout transition from
// src.layout to dst.layout (src.layout Undefined means the contents may be
// discarded). The backend maps this to one VkImageMemoryBarrier2 or
// VkBufferMemoryBarrier2 over the whole resource.
struct Barrier {
  ResourceId resource = kInvalidResource;
  std::string name;
  bool is_image = true;
  uint64_t physical = 0;  // the backend object; filled in by execute(), 0 in a compile-only plan
  ImageDesc image;        // valid if is_image (format -> aspect, layers, mips)
  BufferDesc buffer;      // valid if !is_image
  ResourceState src;
  ResourceState dst;
};

struct CompiledPass {
  uint32_t index = 0;        // position in execution order
  uint32_t declaration = 0;  // position in add_pass() order
  std::string name;
  bool side_effect = false;
  std::vector<ResourceAccess> accesses;  // sorted by resource id
  std::vector<Barrier> barriers;         // the batch recorded before this pass; may be empty
  std::string owner = {};                // the system that added it, or empty
};

struct CulledPass {
  uint32_t declaration = 0;
  std::string name;
  std::string reason;  // e.g. "nothing reads 'shadow_map' v1"
  std::string owner = {};  // the system that added (or skipped) it, or empty
};

// A resource over the whole frame: its lifetime in executed-pass indices and,
// for transients, the pool slot that backs it.
struct ResourceInfo {
  ResourceId id = kInvalidResource;
  std::string name;
  bool is_image = true;
  bool imported = false;
  ImageDesc image;
  BufferDesc buffer;
  uint32_t versions = 1;       // how many versions were declared (1 + number of writes)
  UseMask uses = 0;            // union over executed passes
  uint32_t first_pass = kNoPass;  // executed-pass index of the first use
  uint32_t last_pass = kNoPass;   // ... and of the last use
  int pool_slot = -1;             // transients that are used: TransientPool slot
  bool pool_reused = false;       // the slot existed before this frame
  // A transient whose lifetime starts after an earlier one ended shares that
  // one's object (same description) or memory (another description, a
  // memory group): this is the earlier one. Its first barrier waits for the
  // earlier one's last use.
  ResourceId aliases = kInvalidResource;
  bool aliases_memory = false;    // `aliases` shares the memory, not the object
  uint64_t bytes = 0;             // what the object takes (estimate: texels x texel size, or the buffer size)
  ResourceState initial;          // imported: as declared; transient: Undefined, after the
                                  // stages its pool slot was last used in (previous frame)
  ResourceState end_state;        // after the frame (after the final barrier, if any)
  bool used() const { return first_pass != kNoPass; }
};

struct CompiledGraph {
  std::vector<CompiledPass> passes;  // execution order
  std::vector<CulledPass> culled;    // declaration order
  std::vector<ResourceInfo> resources;  // by resource id
  std::vector<Barrier> final_barriers;  // imported resources with a final state, by resource id
  // Transient bytes saved by sharing: an object with an earlier transient of
  // the same description, or memory with earlier ones of others (a group's
  // members' bytes less its largest member's). Estimates (ResourceInfo::bytes).
  uint64_t aliased_bytes = 0;
};

}  // namespace penumbra::fg
