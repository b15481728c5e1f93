#include "points/resolve/sampling_view.h"

#include <array>
#include <span>
#include <string>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "gpu/vk_check.h"

namespace penumbra::points {

Result<std::unique_ptr<SamplingView>> SamplingView::create(Device& device) {
  std::unique_ptr<SamplingView> view(new SamplingView(device));
  const std::string shaders[] = {"vir_sampling_view.comp"};
  auto descriptors = create_reflected_layout(device, shaders);
  if (!descriptors) return descriptors.error();
  view->descriptors_ = descriptors.value();
  const VkPushConstantRange mode{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(uint32_t)};
  view->layout_ = create_pipeline_layout(device, std::span(&view->descriptors_.layout, 1), std::span(&mode, 1));
  auto shader = load_shader(device, shaders[0]);
  if (!shader) return shader.error();
  view->pipeline_ = create_compute_pipeline(device, view->layout_, shader.value());
  vkDestroyShaderModule(device.device, shader.value(), nullptr);
  view->nearest_ = create_sampler(device, VK_FILTER_NEAREST, false);
  return view;
}

SamplingView::~SamplingView() {
  if (pipeline_) vkDestroyPipeline(device_.device, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(device_.device, layout_, nullptr);
  destroy_descriptor_layout(device_, descriptors_);
  if (nearest_) vkDestroySampler(device_.device, nearest_, nullptr);
}

fg::ImageHandle SamplingView::add_pass(fg::FrameGraph& graph, fg::ImageHandle counts, fg::ImageHandle coverage,
                                       uint32_t mode, uint32_t resolution, DescriptorArena* arena) {
  using fg::Stage;
  using fg::Use;
  struct Colour { fg::ImageHandle counts, depth, view; };
  const Colour& colour = graph.add_pass<Colour>(
      "vir_sampling_view",
      [&](fg::PassBuilder& b, Colour& d) {
        d.counts = b.read(counts, Use::StorageRead, Stage::Compute);
        d.depth = b.read(coverage, Use::SampledRead, Stage::Compute);
        d.view = b.write(b.create_image("sampling_view", {resolution, resolution, 1, fg::Format::RGBA8Unorm}),
                         Use::StorageWrite, Stage::Compute);
      },
      [this, arena, mode, resolution](const Colour& d, fg::PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const std::array<DescriptorWrite, 3> writes = {
            image_descriptor(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.counts).view, VK_IMAGE_LAYOUT_GENERAL),
            image_descriptor(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.image(d.depth).view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest_),
            image_descriptor(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.image(d.view).view, VK_IMAGE_LAYOUT_GENERAL)};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, descriptors_, writes, arena);
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(mode), &mode);
        vkCmdDispatch(cmd, (resolution + 7) / 8, (resolution + 7) / 8, 1);
      });
  return colour.view;
}

}  // namespace penumbra::points
