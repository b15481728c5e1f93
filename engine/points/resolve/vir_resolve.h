#pragma once
// VIR's resolve: each camera pixel tested against the V splatted maps
// (shaders/shadow/resolve_vir.comp; docs/ARCHITECTURE.md, "The VIR resolve").
// At stride 1 one pass traces every pixel (`shadow_resolve`). Above it, the
// grid of every stride-th pixel is traced (`shadow_resolve_trace`), the pixels
// between blend their four grid neighbours where those lie on one surface and
// agree, and list themselves otherwise (`shadow_resolve`), and the listed
// pixels are traced (`shadow_resolve_edges`, an indirect dispatch of the
// count the fill wrote). The hybrid's raster depth maps, when it has them,
// are tested beside the points' (resolve_vir_raster.comp).
#include <cstdint>
#include <map>
#include <memory>
#include <utility>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/frame_resources.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "points/vir_settings.h"

namespace penumbra::points {

// What one frame's resolve reads.
struct ResolveInputs {
  fg::ImageHandle depth;             // the camera's depth
  fg::ImageHandle maps;              // the V splatted maps: depth bits in r32ui texels
  fg::ImageHandle raster_depth;      // the hybrid's raster meshes' D32 maps, when it has them
  BufferRange views;                 // the light-sample views (resolve_common.glsl's uniform buffer)
  size_t view_count = 0;
  fg_vulkan::UploadSpan uniforms;    // shader::ResolveUniforms, host-written
  DescriptorArena* arena = nullptr;  // the frame slot's, without push descriptors
  uint32_t width = 0, height = 0;    // the camera's image
};

class VirResolve {
 public:
  static Result<std::unique_ptr<VirResolve>> create(Device& device);
  ~VirResolve();
  VirResolve(const VirResolve&) = delete;
  VirResolve& operator=(const VirResolve&) = delete;

  // The resolve's passes; returns the visibility image (R32F, width x height).
  fg::ImageHandle add_passes(fg::FrameGraph& graph, const ResolveInputs& in, const VirSettings& vir);
  // The sampler the resolve reads raw depths with (nearest, no comparison).
  VkSampler nearest() const { return nearest_; }

 private:
  // The three forms (trace; blend between traced pixels and list the rest;
  // trace the listed), specialized for each stride, with or without the
  // hybrid's raster depth maps, made on first use.
  struct Pipelines { VkPipeline trace = VK_NULL_HANDLE, fill = VK_NULL_HANDLE, edges = VK_NULL_HANDLE; };
  struct Resources { fg::ImageHandle depth, maps, raster_depth, visibility; fg::BufferHandle count, edges; };
  struct Frame {  // what the forms' recording needs beside the pass's resources
    ResolveInputs in;
    uint32_t stride = 1;
    float blend_spread = 0.0f, same_surface = 0.0f;
  };
  enum class Dispatch { Grid, Cells, Edges };  // the traced grid, its cells, the listed edges

  explicit VirResolve(Device& device) : device_(device) {}
  Status create_pipelines();
  const Pipelines& pipelines(uint32_t stride, bool raster_depth);
  void record(const Resources& d, const Frame& frame, const fg_vulkan::VkPass& ctx, VkPipeline pipeline,
              Dispatch dispatch) const;

  Device& device_;
  // Bindings 0-5 as the other resolves' (5: the raster depth maps when there
  // are some), 6 and 7 the edge count and list; push constants VirResolvePush.
  DescriptorLayout descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkShaderModule shader_ = VK_NULL_HANDLE;         // the points' maps alone
  VkShaderModule raster_shader_ = VK_NULL_HANDLE;  // and the hybrid's raster depth maps
  std::map<std::pair<uint32_t, bool>, Pipelines> pipelines_;  // by stride, raster depth maps
  VkSampler nearest_ = VK_NULL_HANDLE;
};

}  // namespace penumbra::points
