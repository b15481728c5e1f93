#pragma once
// The demo's debug views: instead of the shaded image, the frame shows the
// area light's visibility buffer, VIR's points as view 0's splat wrote them,
// VIR's sampling-rate view, or any one of the V depth maps. One compute pass,
// "debug_view", overwrites the shaded colour; the source images are the
// frame graph's own, so a view of a pass's output keeps that pass alive.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"

namespace penumbra::render {

enum class DebugView : uint8_t {
  Shaded,        // no debug view
  Visibility,    // visibility buffer, grey
  PointCloud,    // VIR: view 0's splatted map, each written texel a point, coloured by depth on black
  SamplingRate,  // VIR: the sampling-rate view of view 0 (VirSettings::sampling_view)
  ShadowMap,     // one of the V depth maps (the layer asked for, clamped to V - 1)
};

// The images a debug view may show this frame (invalid handles: absent).
struct DebugSources {
  fg::ImageHandle visibility;     // R32F, the frame's size
  fg::ImageHandle maps;           // the V maps: D32F (rasterized) or r32ui float bits (VIR, `splatted`)
  bool splatted = false;
  uint32_t map_resolution = 0, map_layers = 0;
  std::vector<glm::vec2> planes;  // near, far of each map's view
  fg::ImageHandle sampling_view;  // RGBA8, map_resolution squared
};

class DebugViewPass {
 public:
  static Result<DebugViewPass> create(Device& device);
  void destroy(Device& device);

  // Adds "debug_view" writing `color` (width x height, RGBA8) from the
  // source `view` asks for, and returns the new colour. A view whose source
  // is absent (the point cloud without VIR) leaves `color` as it is.
  fg::ImageHandle add_pass(fg::FrameGraph& graph, DebugView view, uint32_t layer, const DebugSources& sources,
                           fg::ImageHandle color, uint32_t width, uint32_t height, DescriptorArena* arena) const;

 private:
  enum Source { kVisibility, kDepth, kSplatted, kRgba, kSourceCount };
  Device* device_ = nullptr;
  std::array<DescriptorLayout, kSourceCount> descriptors_{};
  std::array<VkPipelineLayout, kSourceCount> layouts_{};
  std::array<VkPipeline, kSourceCount> pipelines_{};
  VkSampler nearest_ = VK_NULL_HANDLE;
};

}  // namespace penumbra::render
