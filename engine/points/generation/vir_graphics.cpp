#include "points/generation/vir_graphics.h"

#include <algorithm>
#include <array>

#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "shared/point_types.h"

namespace penumbra::points {
namespace {

// A rendering scope of side x side pixels without attachments: the passes
// only write storage, so the render area just bounds the rasterizer.
void begin_scope(VkCommandBuffer cmd, uint32_t side) {
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {side, side}};
  rendering.layerCount = 1;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(side), static_cast<float>(side), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {side, side}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace

Status VirGraphics::supported(const Device& device) {
  const VkPhysicalDeviceFeatures& f = device.features.core;
  if (!f.geometryShader) return Error{"vir graphics: the device lacks geometryShader"};
  if (!f.vertexPipelineStoresAndAtomics)  // the raster generator's geometry shader appends centroids
    return Error{"vir graphics: the device lacks vertexPipelineStoresAndAtomics"};
  if (!f.fragmentStoresAndAtomics) return Error{"vir graphics: the device lacks fragmentStoresAndAtomics"};
  return Ok{};
}

Result<std::unique_ptr<VirGraphics>> VirGraphics::create(Device& device, VkPipelineLayout point_layout,
                                                         VkPipelineLayout splat_layout) {
  if (Status status = supported(device); !status) return status.error();
  std::unique_ptr<VirGraphics> vir(new VirGraphics(device));
  const VkPhysicalDeviceLimits& limits = device.properties.limits;
  vir->grid_size_ = std::min({16384u, limits.maxFramebufferWidth, limits.maxFramebufferHeight,
                              limits.maxViewportDimensions[0], limits.maxViewportDimensions[1]});

  const std::array<const char*, 6> files = {"vir_raster.vert", "vir_raster.geom", "vir_raster.frag",
                                            "splat_gs.vert",   "splat_gs.geom",   "splat_gs.frag"};
  std::array<VkShaderModule, 6> modules{};
  auto destroy_modules = [&] {
    for (VkShaderModule m : modules) vkDestroyShaderModule(device.device, m, nullptr);
  };
  for (size_t i = 0; i < files.size(); ++i) {
    auto shader = load_shader(device, files[i]);
    if (!shader) {
      destroy_modules();
      return shader.error();
    }
    modules[i] = shader.value();
  }

  // G and whether the rasterizer is conservative reach vir_raster.geom as
  // specialization constants 0 and 1 (the other stages have none, so they
  // ignore them). With VK_EXT_conservative_rasterization the geometry shader
  // draws the triangle itself and the rasterizer overestimates it; without,
  // it draws the triangle dilated by half a cell (the emulation). Either way
  // every cell the triangle touches gets a fragment, and the fragment shader's
  // test keeps the same samples as the compute generator.
  vir->hardware_conservative_ = device.extensions.conservative_rasterization;
  const std::array<uint32_t, 2> constants = {vir->grid_size_, vir->hardware_conservative_ ? 1u : 0u};
  const std::array<VkSpecializationMapEntry, 2> entries = {{{0, 0, sizeof(uint32_t)}, {1, 4, sizeof(uint32_t)}}};
  const VkSpecializationInfo grid{2, entries.data(), sizeof(constants), constants.data()};
  GraphicsPipelineInfo raster;
  raster.vertex = modules[0];
  raster.geometry = modules[1];
  raster.fragment = modules[2];
  raster.specialization = &grid;
  raster.cull_mode = VK_CULL_MODE_NONE;  // the winding carries no meaning here
  raster.conservative_overestimate = vir->hardware_conservative_;
  vir->raster_ = create_graphics_pipeline(device, point_layout, raster);
  name_object(device, vir->raster_, "vir_raster");

  GraphicsPipelineInfo splat;
  splat.vertex = modules[3];
  splat.geometry = modules[4];
  splat.fragment = modules[5];
  splat.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  splat.cull_mode = VK_CULL_MODE_NONE;
  vir->splat_ = create_graphics_pipeline(device, splat_layout, splat);
  name_object(device, vir->splat_, "splat_gs");
  destroy_modules();
  return vir;
}

VirGraphics::~VirGraphics() {
  vkDestroyPipeline(device_.device, raster_, nullptr);
  vkDestroyPipeline(device_.device, splat_, nullptr);
}

void VirGraphics::begin_generation(VkCommandBuffer cmd) const {
  begin_scope(cmd, grid_size_);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, raster_);
}

void VirGraphics::draw_generation(VkCommandBuffer cmd, uint32_t index_count) const {
  vkCmdDraw(cmd, index_count, 1, 0, 0);  // vertex pulling: gl_VertexIndex counts the draw's indices
}

void VirGraphics::end_generation(VkCommandBuffer cmd) const { vkCmdEndRendering(cmd); }

void VirGraphics::splat(VkCommandBuffer cmd, VkBuffer counters, uint32_t level, uint32_t resolution) const {
  begin_scope(cmd, resolution);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, splat_);
  vkCmdDrawIndirect(cmd, counters, (PENUMBRA_COUNTER_DRAW + 4 * level) * sizeof(uint32_t), 1, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace penumbra::points
