#pragma once
// VIR's graphics-pipeline variants (docs/ARCHITECTURE.md, "VIR points"):
//
//   raster generator  vir_raster.vert/.geom/.frag: the geometry shader does
//                     vir_generate.comp's per-triangle setup and draws the
//                     triangle in its level-0 grid's pixels of a G x G
//                     viewport, conservatively (VK_EXT_conservative_rasterization,
//                     or dilated by half a cell without it); each fragment is
//                     one sample (same points as compute).
//   GS splat          splat_gs.vert/.geom/.frag (the dissertation's method 10):
//                     one point primitive per point and view, whose fragment
//                     writes the k x k block (same maps as vir_splat.comp).
//
// Both render without attachments: their output is storage writes. They use
// VirPoints' pipeline layouts; push constants go with kVirStages.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

#include "core/result.h"
#include "gpu/device.h"

namespace penumbra::points {

class VirGraphics {
 public:
  // Error naming the missing feature (geometry shaders, stores and atomics in
  // the vertex pipeline and in fragment shaders).
  static Status supported(const Device& device);
  static Result<std::unique_ptr<VirGraphics>> create(Device& device, VkPipelineLayout point_layout,
                                                     VkPipelineLayout splat_layout);
  ~VirGraphics();
  VirGraphics(const VirGraphics&) = delete;
  VirGraphics& operator=(const VirGraphics&) = delete;

  // G: the generator's viewport side, the most samples a triangle's grid may
  // have a side (fewer than vir_generate.comp's 16384 where the device's
  // framebuffer or viewport is smaller).
  uint32_t grid_size() const { return grid_size_; }

  // Generation, with set 0 bound on point_layout as for vir_generate.comp:
  // begin, then per draw push VirDrawPush (range x, y, z as for the compute
  // generator) and draw_generation(index count), then end.
  void begin_generation(VkCommandBuffer cmd) const;
  void draw_generation(VkCommandBuffer cmd, uint32_t index_count) const;
  void end_generation(VkCommandBuffer cmd) const;

  // One level of one point set into the maps, with set 0 bound on
  // splat_layout and SplatPush pushed (views.y at most 32): a point-list
  // vkCmdDrawIndirect of the counters' PENUMBRA_COUNTER_DRAW args, in its own
  // R x R rendering scope.
  void splat(VkCommandBuffer cmd, VkBuffer counters, uint32_t level, uint32_t resolution) const;

 private:
  explicit VirGraphics(Device& device) : device_(device) {}

  Device& device_;
  VkPipeline raster_ = VK_NULL_HANDLE, splat_ = VK_NULL_HANDLE;
  uint32_t grid_size_ = 0;
  bool hardware_conservative_ = false;  // the rasterizer overestimates; else vir_raster.geom dilates
};

}  // namespace penumbra::points
