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

// The casters' draw, as the shadow_maps system will hand it on, replaced by `broken(draw)`.
template <typename Broken>
void wrap_caster_draw(Registry& registry, Broken broken) {
  registry.view<render::AreaShadowPoints>().each([&](ecs::Entity, render::AreaShadowPoints& points) {
    if (points.made) points.casters.draw = broken(points.casters.draw);
  });
}

void draw_no_subsets(Registry& registry, CommandBuffer&, const FrameContext&) {
  wrap_caster_draw(registry, [](render::DrawScene draw) -> render::DrawScene {
    return [draw](VkCommandBuffer cmd, VkPipelineLayout layout, std::span<const VkBuffer> skinned,
                  glm::uvec4 params, uint32_t instances, const render::DrawSubset& subset) {
      if (subset.only.empty()) draw(cmd, layout, skinned, params, instances, subset);
    };
  });
}

void draw_coarsest_outlines(Registry& registry, CommandBuffer&, const FrameContext&) {
  wrap_caster_draw(registry, [](render::DrawScene draw) -> render::DrawScene {
    return [draw](VkCommandBuffer cmd, VkPipelineLayout layout, std::span<const VkBuffer> skinned,
                  glm::uvec4 params, uint32_t instances, const render::DrawSubset& subset) {
      if (!subset.outlines || !subset.outline_views) return draw(cmd, layout, skinned, params, instances, subset);
      points::HybridViews any_error = *subset.outline_views;
      any_error.outline_texels = 1e30f;  // every level's error is allowed: the coarsest is chosen
      render::DrawSubset coarse = subset;
      coarse.outline_views = &any_error;
      draw(cmd, layout, skinned, params, instances, coarse);
    };
  });
}

// The frame's VIR maps, the hybrid's raster meshes drawn in, copied into the
// kept static maps, which should hold the static points only.
void overwrite_kept_maps(Registry& registry, CommandBuffer&, const FrameContext&) {
  registry.view<const render::RenderContext, const render::AreaShadowMaps>().each(
      [](ecs::Entity, const render::RenderContext& render_ctx, const render::AreaShadowMaps& out) {
        fg::FrameGraph& graph = *render_ctx.graph;
        const fg::ImageHandle kept = graph.latest_image("vir_static_maps");
        if (!out.made || !out.maps.splatted || !kept.valid() || kept == out.maps.maps) return;
        if (!(graph.desc(kept) == graph.desc(out.maps.maps))) return;
        struct Copy { fg::ImageHandle from, to; };
        graph.add_pass<Copy>(
            "broken_overwrite_kept_maps",
            [&](fg::PassBuilder& b, Copy& d) {
              d.from = b.read(out.maps.maps, fg::Use::TransferSrc);
              d.to = b.write(kept, fg::Use::TransferDst);
              b.side_effect();  // read by later frames only
            },
            [layers = graph.desc(kept).layers](const Copy& d, fg::PassContext& pass_ctx) {
              const fg_vulkan::VkPass ctx(pass_ctx);
              const Image& from = ctx.image(d.from);
              VkImageCopy copy{};
              copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
              copy.dstSubresource = copy.srcSubresource;
              copy.extent = {from.extent.width, from.extent.height, 1};
              vkCmdCopyImage(ctx.cmd(), from.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, ctx.image(d.to).image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
            });
      });
}

void add_caster_wrap(render::FrameLoop& loop, const char* name, ecs::SystemFn run) {
  loop.schedule().add_system({.name = name,
                              .phase = ecs::Phase::Render,
                              .writes = ecs::components<render::AreaShadowPoints>(),
                              .after = {"shadow_points"},
                              .before = {"shadow_maps"},
                              .run = run});
}

}  // namespace

void hybrid_raster_meshes_draw_nothing(render::FrameLoop& loop) {
  add_caster_wrap(loop, "broken_hybrid_draws_nothing", &draw_no_subsets);
}

void coarsest_outlines(render::FrameLoop& loop) { add_caster_wrap(loop, "broken_coarsest_outlines", &draw_coarsest_outlines); }

void drop_skinned_draws(render::FrameLoop& loop) {
  loop.schedule().add_system({.name = "broken_drop_skinned_draws",
                              .phase = ecs::Phase::Extract,
                              .writes = ecs::components<render::FramePacket>(),
                              .after = {"fit_light_views"},
                              .run = &drop_skinned});
}

void raster_meshes_into_kept_maps(render::FrameLoop& loop) {
  loop.schedule().add_system({.name = "broken_overwrite_kept_maps",
                              .phase = ecs::Phase::Render,
                              .reads = ecs::components<render::RenderContext, render::AreaShadowMaps>(),
                              .after = {"shadow_maps"},
                              .before = {"shadow_resolve"},
                              .serial = true,
                              .run = &overwrite_kept_maps});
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
