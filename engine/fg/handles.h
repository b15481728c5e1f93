#pragma once
// Typed, versioned resource handles. An ImageHandle and a BufferHandle are
// distinct types so one cannot be passed where the other is expected, and each
// carries the version it names: PassBuilder::write() returns a handle with a
// higher version, and using the older one afterwards asserts (a "stale" handle),
// because it would silently name contents that no longer exist.
#include <cstdint>

namespace penumbra::fg {

// Index of a resource in the frame graph, in declaration order. Stable for the
// frame; meaningless after FrameGraph::reset().
using ResourceId = uint32_t;
inline constexpr ResourceId kInvalidResource = UINT32_MAX;

template <class Tag>
struct Handle {
  ResourceId id = kInvalidResource;
  uint32_t version = 0;

  constexpr bool valid() const { return id != kInvalidResource; }
  friend constexpr bool operator==(Handle, Handle) = default;
};

struct ImageTag {};
struct BufferTag {};
using ImageHandle = Handle<ImageTag>;
using BufferHandle = Handle<BufferTag>;

}  // namespace penumbra::fg
