#include "render/debug_view.h"

#include <algorithm>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "gpu/vk_check.h"

namespace penumbra::render {
namespace {

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::VulkanBackend;

constexpr const char* kShaders[] = {"debug_view_visibility.comp", "debug_view_depth.comp",
                                    "debug_view_splatted.comp", "debug_view_rgba.comp"};
constexpr uint32_t kGroup = 8;  // debug_view_common.glsl's local size

struct Push {
  int32_t sizes[4];
  int32_t layer[4];
  float planes[4];
};

}  // namespace

Result<DebugViewPass> DebugViewPass::create(Device& device) {
  DebugViewPass pass;
  pass.device_ = &device;
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  const VkPushConstantRange push{compute, 0, sizeof(Push)};
  for (int source = 0; source < kSourceCount; ++source) {
    auto shader = load_shader(device, kShaders[source]);
    if (!shader) {
      pass.destroy(device);
      return shader.error();
    }
    const std::string shaders[] = {kShaders[source]};
    auto descriptors = create_reflected_layout(device, shaders);
    if (!descriptors) {
      vkDestroyShaderModule(device.device, shader.value(), nullptr);
      pass.destroy(device);
      return descriptors.error();
    }
    pass.descriptors_[source] = descriptors.value();
    pass.layouts_[source] = create_pipeline_layout(device, std::span(&pass.descriptors_[source].layout, 1),
                                                   std::span(&push, 1));
    pass.pipelines_[source] = create_compute_pipeline(device, pass.layouts_[source], shader.value());
    name_object(device, pass.pipelines_[source], kShaders[source]);
    vkDestroyShaderModule(device.device, shader.value(), nullptr);
  }
  pass.nearest_ = create_sampler(device, VK_FILTER_NEAREST, false);
  return pass;
}

void DebugViewPass::destroy(Device& device) {
  for (int source = 0; source < kSourceCount; ++source) {
    vkDestroyPipeline(device.device, pipelines_[source], nullptr);
    vkDestroyPipelineLayout(device.device, layouts_[source], nullptr);
    destroy_descriptor_layout(device, descriptors_[source]);
    pipelines_[source] = VK_NULL_HANDLE;
    layouts_[source] = VK_NULL_HANDLE;
  }
  vkDestroySampler(device.device, nearest_, nullptr);
  nearest_ = VK_NULL_HANDLE;
}

fg::ImageHandle DebugViewPass::add_pass(fg::FrameGraph& graph, DebugView view, uint32_t layer,
                                        const DebugSources& sources, fg::ImageHandle color, uint32_t width,
                                        uint32_t height, DescriptorArena* arena) const {
  fg::ImageHandle source;
  Source kind = kVisibility;
  int32_t source_size = static_cast<int32_t>(sources.map_resolution);
  int32_t points = 0;
  switch (view) {
    case DebugView::Shaded: return color;
    case DebugView::Visibility:
      source = sources.visibility;
      kind = kVisibility;
      source_size = 0;
      break;
    case DebugView::PointCloud:
      if (!sources.splatted) return color;
      source = sources.maps;
      kind = kSplatted;
      layer = 0;
      points = 1;
      break;
    case DebugView::SamplingRate:
      source = sources.sampling_view;
      kind = kRgba;
      break;
    case DebugView::ShadowMap:
      source = sources.maps;
      kind = sources.splatted ? kSplatted : kDepth;
      layer = std::min(layer, std::max(sources.map_layers, 1u) - 1);
      break;
  }
  if (!source.valid()) return color;
  Push push{{static_cast<int32_t>(width), static_cast<int32_t>(height),
                   source_size ? source_size : static_cast<int32_t>(width),
                   source_size ? source_size : static_cast<int32_t>(height)},
                  {static_cast<int32_t>(layer), points, 0, 0},
                  {1.0f, 2.0f, 0.0f, 0.0f}};
  if (layer < sources.planes.size()) {
    push.planes[0] = sources.planes[layer].x;
    push.planes[1] = sources.planes[layer].y;
  }
  struct Data { fg::ImageHandle source, color; };
  const Data& data = graph.add_pass<Data>(
      "debug_view",
      [&](PassBuilder& b, Data& d) {
        d.source = b.read(source, Use::SampledRead, Stage::Compute);
        d.color = b.write(color, Use::StorageWrite, Stage::Compute);
      },
      [this, kind, push, width, height, arena](const Data& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const std::array<DescriptorWrite, 2> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.color).view,
                             VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.source).view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest_)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_[kind]);
        bind_descriptors(*device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layouts_[kind], 0, descriptors_[kind], writes,
                         arena);
        vkCmdPushConstants(cmd, layouts_[kind], VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (width + kGroup - 1) / kGroup, (height + kGroup - 1) / kGroup, 1);
      });
  return data.color;
}

}  // namespace penumbra::render
