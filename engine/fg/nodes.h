#pragma once
// Internal: the graph as declared (passes, resources, versions) plus the
// per-node state the compile steps fill in. Included by frame_graph.h only
// because add_pass<Data>() is a template; user code should not depend on it.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fg/compiled.h"
#include "fg/resources.h"

namespace penumbra::fg {
class PassContext;
}

namespace penumbra::fg::detail {

struct PassNode {
  virtual ~PassNode() = default;
  virtual void run(PassContext& ctx) = 0;

  std::string name;
  std::string owner;  // the system that added it (FrameGraph::set_pass_owner), or empty
  uint32_t declaration = 0;
  bool side_effect = false;
  std::vector<ResourceAccess> accesses;  // merged per resource, in declaration order

  // Filled by compile().
  bool writes_imported = false;
  uint32_t refcount = 0;  // versions it produces that someone still needs
  bool culled = false;
  uint32_t order = kNoPass;  // executed-pass index
};

// Data lives in the node, so the reference add_pass() returns stays valid
// until the graph is reset.
template <class Data, class Execute>
struct TypedPassNode final : PassNode {
  explicit TypedPassNode(Execute&& e) : execute(std::move(e)) {}
  void run(PassContext& ctx) override { execute(std::as_const(data), ctx); }
  Data data{};
  Execute execute;
};

struct VersionNode {
  uint32_t producer = kNoPass;     // declaration index of the pass that wrote it; none for v0
  std::vector<uint32_t> readers;   // passes that read it, including the writer of the next version
  bool sink = false;               // presented or read back
  uint32_t refcount = 0;           // readers + sink still alive (compile step 1/2)
};

struct ResourceNode {
  std::string name;
  bool is_image = true;
  bool imported = false;
  ImageDesc image;
  BufferDesc buffer;
  uint64_t physical = 0;  // imported: given; transient: realized by execute()
  bool persistent = false;  // import_persistent_*: its end state is kept for the next frame
  ResourceState initial;
  std::optional<ResourceState> final_state;
  std::vector<VersionNode> versions{1};
};

// What a persistent resource was left in by the last compiled frame that
// imported it (FrameGraph::import_persistent_*).
struct History {
  uint64_t physical = 0;
  bool is_image = true;
  ImageDesc image;
  BufferDesc buffer;
  ResourceState state;
};

struct GraphState {
  std::vector<std::unique_ptr<PassNode>> passes;  // declaration order
  std::vector<ResourceNode> resources;            // by ResourceId
  std::vector<std::pair<uint32_t, uint32_t>> dependencies;  // explicit (before, after)
  std::vector<CulledPass> skipped;  // skip_pass(), declaration order
  std::string owner;                // set_pass_owner(): given to the passes added next
  uint64_t frame = 0;
  bool compiled = false;
  CompiledGraph result;
};

}  // namespace penumbra::fg::detail
