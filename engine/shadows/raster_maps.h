#pragma once
// The rasterized shadow maps MVR and PCSS share: the scene drawn depth-only
// into V layers (PCSS: one, from the light's centre) in one of three forms.
//
//   mvr_shadow_maps   one render pass per view (MVR as the baseline defines it)
//   mvr_layered       one pass; a geometry shader routes instance v to layer v
//   mvr_multiview     one multiview render pass (V <= maxMultiviewViewCount)
//   pcss_shadow_map   the centre's one map, one pass
//
// and the resolve of such maps (resolve_mvr.comp, resolve_pcss.comp: one
// layout), a binary or bilinear comparison against each map.
#include <cstdint>
#include <vector>

#include "gpu/device.h"
#include "shadows/shadow_technique.h"

namespace penumbra::render {

class RasterMaps {
 public:
  // `draw_layout`, `draw_descriptors`: the renderer's (Renderer::draw_layout).
  static Result<std::unique_ptr<RasterMaps>> create(Device& device, VkPipelineLayout draw_layout,
                                                    const DescriptorLayout& draw_descriptors);
  ~RasterMaps();
  RasterMaps(const RasterMaps&) = delete;
  RasterMaps& operator=(const RasterMaps&) = delete;

  // The form's device needs: geometry shaders (layered), multiview and its view count.
  Status check(ShadowTechnique technique, uint32_t views) const;
  // The technique's maps: the form by technique (Pcss: one pass, one layer).
  fg::ImageHandle add_maps(ShadowMapsFrame& frame);
  // Depth-only draw of the scene into one R x R view of `frame`'s views (VIR's
  // sampling-rate coverage): the serial form's pipeline, without raster bias.
  void record_view(VkCommandBuffer cmd, const ShadowSlotBuffers& slot, VkImageView target, uint32_t resolution,
                   const DrawScene& draw, std::span<const VkBuffer> skinned) const;

  VkPipelineLayout draw_layout() const { return draw_layout_; }
  const DescriptorLayout& draw_descriptors() const { return draw_descriptors_; }

 private:
  RasterMaps(Device& device, VkPipelineLayout draw_layout, const DescriptorLayout& draw_descriptors)
      : device_(device), draw_layout_(draw_layout), draw_descriptors_(draw_descriptors) {}
  Status create_pipelines();
  // shadow_multiview.vert, one pipeline per view count (the view mask is part
  // of the pipeline), made on first use.
  VkPipeline multiview_pipeline(uint32_t views);

  Device& device_;
  VkPipelineLayout draw_layout_ = VK_NULL_HANDLE;
  DescriptorLayout draw_descriptors_;    // the renderer's; not owned
  VkPipeline serial_ = VK_NULL_HANDLE;   // shadow_view.vert, one view per render pass
  VkPipeline layered_ = VK_NULL_HANDLE;  // shadow_layered.vert + .geom; null without geometry shaders
  VkShaderModule multiview_vert_ = VK_NULL_HANDLE;  // null without multiview
  std::vector<VkPipeline> multiview_;               // by view count
};

// The resolve of rasterized maps (MVR's, PCSS's): one compute pass
// "shadow_resolve" over the camera's pixels with `pipeline`, the maps bound
// through `compare` (1) and raw (5, PCSS's blocker search).
class RasterResolve {
 public:
  static Result<RasterResolve> create(Device& device);
  void destroy(Device& device);
  fg::ImageHandle add_pass(const ShadowFrame& frame, fg::ImageHandle depth, fg::ImageHandle maps, VkPipeline pipeline,
                           VkSampler compare) const;
  VkPipelineLayout layout() const { return layout_; }
  VkSampler nearest() const { return nearest_; }

 private:
  Device* device_ = nullptr;
  DescriptorLayout descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkSampler nearest_ = VK_NULL_HANDLE;  // raw depths
};

}  // namespace penumbra::render
