#include "support/broken_variants.h"

#include <vector>

#include "fg_vulkan/vulkan_backend.h"
#include "frame/render_systems.h"
#include "render/components.h"

namespace penumbra::test_support {
namespace {

using ecs::CommandBuffer;
using ecs::FrameContext;
using ecs::Registry;

void drop_skinned(Registry& registry, CommandBuffer&, const FrameContext&) {
  registry.view<render::FramePacket>().each([](ecs::Entity, render::FramePacket& packet) {
    std::erase_if(packet.draws, [](const render::DrawItem& draw) { return draw.skinned_vertices >= 0; });
  });
}

// A new map of the same description, cleared to the far plane (1.0, lit everywhere).
void empty_shadow_map(Registry& registry, CommandBuffer&, const FrameContext&) {
  registry.view<const render::RenderContext, render::HardShadowMap>().each(
      [](ecs::Entity, const render::RenderContext& render_ctx, render::HardShadowMap& hard) {
        if (!hard.map.valid()) return;
        fg::FrameGraph& graph = *render_ctx.graph;
        const fg::ImageDesc desc = graph.desc(hard.map);
        struct Clear { fg::ImageHandle map; };
        const Clear& clear = graph.add_pass<Clear>(
            "broken_empty_shadow_map",
            [&](fg::PassBuilder& b, Clear& d) {
              d.map = b.write(b.create_image("broken_shadow_map", desc), fg::Use::TransferDst);
            },
            [](const Clear& d, fg::PassContext& pass_ctx) {
              const fg_vulkan::VkPass ctx(pass_ctx);
              const VkClearDepthStencilValue far{1.0f, 0};
              const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
              vkCmdClearDepthStencilImage(ctx.cmd(), ctx.image(d.map).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                          &far, 1, &range);
            });
        hard.map = clear.map;
      });
}

}  // namespace

void drop_skinned_draws(render::FrameLoop& loop) {
  loop.schedule().add_system({.name = "broken_drop_skinned_draws",
                              .phase = ecs::Phase::Extract,
                              .writes = ecs::components<render::FramePacket>(),
                              .after = {"fit_light_views"},
                              .run = &drop_skinned});
}

void empty_directional_shadow_map(render::FrameLoop& loop) {
  loop.schedule().add_system({.name = "broken_empty_shadow_map",
                              .phase = ecs::Phase::Render,
                              .reads = ecs::components<render::RenderContext>(),
                              .writes = ecs::components<render::HardShadowMap>(),
                              .after = {"directional_shadow"},
                              .before = {"shade"},
                              .serial = true,
                              .run = &empty_shadow_map});
}

}  // namespace penumbra::test_support
