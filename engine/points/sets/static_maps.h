#pragma once
// The static point set splatted into its own V maps and kept across frames
// (VirSettings::cache_static_maps): while the static points, the views and
// the splat settings hold still, a frame copies these maps and splats only
// the dynamic points over the copy, instead of splatting every point again.
// The maps are a persistent image imported into each frame's graph, like the
// point sets' buffers.
#include <cstdint>
#include <span>

#include "fg/frame_graph.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "shared/point_types.h"
#include "shared/shadow_types.h"

namespace penumbra::points {

// Everything the static set's maps depend on: the set (its key and how often
// it was made, since a set made again after an overflow holds other points),
// every view's projection, where the set sits relative to this frame's camera
// (the splat adds it to each point), and the splat's parameters (resolution,
// density, level, footprints).
uint64_t static_maps_key(uint64_t set_key, uint64_t set_generations, std::span<const shader::ShadowView> views,
                         const shader::SplatPush& push);

class StaticMaps {
 public:
  explicit StaticMaps(Device& device) : device_(device) {}
  ~StaticMaps();
  StaticMaps(const StaticMaps&) = delete;
  StaticMaps& operator=(const StaticMaps&) = delete;

  // Makes the image V x R x R (r32ui); a new size forgets what it held.
  void ensure(uint32_t views, uint32_t resolution);
  // Whether the maps already hold the splat `key` names.
  bool holds(uint64_t key) const { return valid_ && key_ == key; }
  // This frame splats `key` into them.
  void splatting(uint64_t key);
  // Forget the contents (the splat that was to fill them did not run).
  void invalidate() { valid_ = false; }
  uint64_t splats() const { return splats_; }

  // This frame's handle, in the state the last frame left the image in
  // (a persistent resource of the graph).
  fg::ImageHandle import(fg::FrameGraph& graph);

 private:
  Device& device_;
  Image image_{};
  uint32_t views_ = 0, resolution_ = 0;
  bool valid_ = false;
  uint64_t key_ = 0;
  uint64_t splats_ = 0;
};

}  // namespace penumbra::points
