#pragma once
// What a pass's execute callback sees: the physical objects behind the handles
// it declared in setup, and the backend to record through. Accessing a
// resource the pass did not declare asserts, naming the pass and the resource,
// because the graph computed no barrier for it.
#include <cstdint>
#include <string>

#include "core/assert.h"
#include "fg/compiled.h"
#include "fg/handles.h"
#include "fg/resources.h"

namespace penumbra::fg {

class Backend;
class FrameGraph;

struct PhysicalImage {
  uint64_t handle = 0;
  ImageDesc desc;
  Layout layout = Layout::Undefined;  // the layout the barriers left it in for this pass
  UseMask uses = 0;                   // how this pass declared it
};

struct PhysicalBuffer {
  uint64_t handle = 0;
  BufferDesc desc;
  UseMask uses = 0;
};

class PassContext {
 public:
  const CompiledPass& pass() const { return pass_; }
  const std::string& pass_name() const { return pass_.name; }

  PhysicalImage image(ImageHandle handle) const;
  PhysicalBuffer buffer(BufferHandle handle) const;

  // The backend that runs this frame, e.g. ctx.backend<gpu::VulkanFrameBackend>()
  // to get at the current command buffer. Asserts if it is another type.
  template <class T>
  T& backend() const {
    T* typed = dynamic_cast<T*>(&backend_);
    PENUMBRA_ASSERT(typed != nullptr, "pass '" + pass_.name + "' asked for a backend of another type");
    return *typed;
  }

 private:
  friend class FrameGraph;
  PassContext(const FrameGraph& graph, const CompiledPass& pass, Backend& backend)
      : graph_(graph), pass_(pass), backend_(backend) {}
  const ResourceAccess& declared(ResourceId id, uint32_t version, bool is_image) const;

  const FrameGraph& graph_;
  const CompiledPass& pass_;
  Backend& backend_;
};

}  // namespace penumbra::fg
