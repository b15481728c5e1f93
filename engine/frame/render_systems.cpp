#include "frame/render_systems.h"

#include <algorithm>
#include <string>
#include <utility>

#include "anim/animation_systems.h"
#include "shadows/area_shadows.h"  // Renderer's inline constructor destroys its AreaShadows
#include "render/components.h"
#include "render/gpu_skinning.h"
#include "render/skinning_system.h"

namespace penumbra::render {
namespace {

using ecs::CommandBuffer;
using ecs::FrameContext;
using ecs::Registry;

// Every Render system works on the frame entity's components (a singleton);
// `f` is called once with them.
template <class... Ts, class F>
void for_frame(Registry& registry, F&& f) {
  registry.view<const RenderContext, Ts...>().each(std::forward<F>(f));
}

void skin_meshes(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<SkinnedVertices>(registry, [&](const RenderContext& ctx, SkinnedVertices& out) {
    out.by_mesh.clear();
    if (ctx.skinning == nullptr) return;
    out.by_mesh = add_character_skinning(registry, *ctx.skinning, *ctx.graph, *ctx.frame);
  });
}

void upload_scene(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const SkinnedVertices, SceneBuffers>(
      registry, [](const RenderContext& ctx, const FramePacket& packet, const SkinnedVertices& skinned,
                   SceneBuffers& out) {
        out.inputs = ctx.renderer->begin_frame(*ctx.graph, packet, *ctx.frame, skinned.by_mesh);
      });
}

void depth_prepass(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const SceneBuffers, CameraDepth>(
      registry, [](const RenderContext& ctx, const FramePacket& packet, const SceneBuffers& scene, CameraDepth& out) {
        out.depth = ctx.renderer->add_depth_prepass(*ctx.graph, packet, scene.inputs, ctx.output.width,
                                                    ctx.output.height);
      });
}

// The built-in scene's light. Its map is in the graph whether or not the
// light casts a shadow; when shade does not read it the graph culls it (and
// the plan says so).
void directional_shadow(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const SceneBuffers, HardShadowMap>(
      registry, [](const RenderContext& ctx, const FramePacket& packet, const SceneBuffers& scene, HardShadowMap& out) {
        out.map = {};
        if (packet.area_light) return;
        const fg::ImageHandle map = ctx.renderer->add_directional_shadow(*ctx.graph, packet, scene.inputs);
        if (packet.shadows) out.map = map;
      });
}

// What the technique's maps are made from: VIR's point sets, each made
// again where its meshes, the light or a pose changed (else skipped with the
// reason); the raster techniques add nothing here.
void shadow_points(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const SceneBuffers, AreaShadowPoints>(
      registry, [](const RenderContext& ctx, const FramePacket& packet, const SceneBuffers& scene,
                   AreaShadowPoints& out) {
        out = {};
        if (!packet.area_light) return;
        out.casters = ctx.renderer->shadow_casters(packet);
        out.points = ctx.area_shadows->add_points(*ctx.graph, packet, ctx.slot, *ctx.frame, scene.inputs,
                                                  ctx.output.width, ctx.output.height, out.casters.draw,
                                                  out.casters.triangles);
        out.made = true;
      });
}

// The technique's maps (VIR's splat and the hybrid's raster meshes, or MVR's
// or PCSS's raster). With the technique Off the passes are still added, so
// that the plan lists them as culled: nothing resolves them.
void shadow_maps(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const SceneBuffers, const AreaShadowPoints, AreaShadowMaps>(
      registry, [](const RenderContext& ctx, const FramePacket& packet, const SceneBuffers& scene,
                   const AreaShadowPoints& points, AreaShadowMaps& out) {
        out = {};
        if (!points.made) return;
        out.maps = ctx.area_shadows->add_maps(*ctx.graph, packet, ctx.slot, scene.inputs, ctx.output.width,
                                              ctx.output.height, points.casters.draw, points.casters.triangles,
                                              points.points);
        out.made = true;
      });
}

// The maps resolved into the camera's pixels (visibility); nothing reads it
// with the technique Off, and the graph culls the area shadow's passes.
void shadow_resolve(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const CameraDepth, const AreaShadowMaps, ShadowVisibility>(
      registry, [](const RenderContext& ctx, const FramePacket& packet, const CameraDepth& depth,
                   const AreaShadowMaps& maps, ShadowVisibility& out) {
        out.visibility = {};
        if (!maps.made) return;
        const fg::ImageHandle visibility = ctx.area_shadows->add_resolve(*ctx.graph, packet, ctx.slot, depth.depth,
                                                                         maps.maps, ctx.output.width,
                                                                         ctx.output.height);
        if (packet.area.technique != ShadowTechnique::Off) out.visibility = visibility;
      });
}

void shade(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FramePacket, const SceneBuffers, const CameraDepth, const HardShadowMap, const ShadowVisibility,
            FrameColor>(registry, [](const RenderContext& ctx, const FramePacket& packet, const SceneBuffers& scene,
                                     const CameraDepth& depth, const HardShadowMap& hard,
                                     const ShadowVisibility& area, FrameColor& out) {
    out.color = ctx.renderer->add_shade(*ctx.graph, packet, scene.inputs, depth.depth, hard.map, area.visibility,
                                        ctx.output.width, ctx.output.height);
    out.swapchain = false;
  });
}

void debug_view(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const ShadowVisibility, FrameColor>(
      registry, [](const RenderContext& ctx, const ShadowVisibility& area, FrameColor& out) {
        if (area.visibility.valid()) {
          DebugSources sources = ctx.area_shadows->debug_sources();
          sources.visibility = area.visibility;
          out.color = ctx.renderer->add_debug_view(*ctx.graph, sources, out.color, ctx.output.width, ctx.output.height);
        }
      });
}

void present_blit(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<FrameColor>(registry, [](const RenderContext& ctx, FrameColor& out) {
    if (ctx.output.swapchain_image == nullptr) return;
    out.color = ctx.renderer->add_present_blit(*ctx.graph, out.color, *ctx.output.swapchain_image,
                                               ctx.output.width, ctx.output.height);
    out.swapchain = true;
  });
}

// Over the swapchain image after present_blit, or over the colour before it
// is read back (the engine sees only the callback: render/overlay_hook.h).
void overlay(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<FrameColor>(registry, [](const RenderContext& ctx, FrameColor& out) {
    if (ctx.output.overlay) out.color = add_overlay_pass(*ctx.graph, out.color, ctx.output.overlay);
  });
}

// A windowed frame is presented; an offscreen one is for its captures
// (FrameLoop::render_offscreen always asks for "color").
void output_frame(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FrameColor>(registry, [](const RenderContext& ctx, const FrameColor& frame) {
    if (frame.swapchain) ctx.graph->present(frame.color);
  });
}

// The images asked for through FrameLoop::capture, copied last
// (frame/frame_capture.h names the points).
void capture(Registry& registry, CommandBuffer&, const FrameContext&) {
  for_frame<const FrameColor, const ShadowVisibility, const AreaShadowMaps>(
      registry, [](const RenderContext& ctx, const FrameColor& frame, const ShadowVisibility& area,
                   const AreaShadowMaps& maps) {
        if (ctx.captures == nullptr) return;
        const CapturePoint points[] = {{"color", frame.swapchain ? fg::ImageHandle{} : frame.color},
                                       {"visibility", area.visibility},
                                       {"shadow_maps", maps.maps.whole},
                                       {"sampling_view", maps.maps.sampling_view}};
        ctx.captures->add_passes(*ctx.graph, ctx.slot, points);
      });
}

ecs::SystemDesc render_system(std::string name, ecs::ComponentSet reads, ecs::ComponentSet writes,
                              ecs::SystemFn run, std::vector<std::string> after = {}) {
  reads.items.insert(reads.items.begin(), ecs::component_info<RenderContext>());
  return {.name = std::move(name), .phase = ecs::Phase::Render, .reads = std::move(reads),
          .writes = std::move(writes), .after = std::move(after), .serial = true, .run = run};
}

// "name" or "name (culled: why)" for each pass `owner` added, in declaration order.
std::vector<std::pair<uint32_t, std::string>> passes_of(const fg::FrameGraph& graph, const std::string& owner) {
  std::vector<std::pair<uint32_t, std::string>> passes;
  const fg::CompiledGraph& compiled = graph.compiled();
  for (const fg::CompiledPass& p : compiled.passes)
    if (p.owner == owner) passes.emplace_back(p.declaration, p.name);
  for (const fg::CulledPass& p : compiled.culled)
    if (p.owner == owner) passes.emplace_back(p.declaration, p.name + " (culled: " + p.reason + ")");
  for (const fg::CulledPass& p : graph.skipped())
    if (p.owner == owner) passes.emplace_back(p.declaration, p.name + " (skipped: " + p.reason + ")");
  std::stable_sort(passes.begin(), passes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return passes;
}

}  // namespace

std::string describe_frame_schedule(const ecs::Schedule& schedule, const fg::FrameGraph& graph) {
  const ecs::SchedulePlan& plan = schedule.plan();
  const std::vector<ecs::SystemDesc>& systems = schedule.systems();
  std::string out = "frame schedule, frame " + std::to_string(graph.frame_index()) + ": " +
                    std::to_string(systems.size()) + " systems, " + std::to_string(schedule.threads()) +
                    (schedule.threads() == 1 ? " thread\n" : " threads\n");
  size_t position = 0;
  for (const ecs::PhasePlan& phase : plan.phases) {
    out += "phase " + std::string(ecs::phase_name(phase.phase)) + "\n";
    for (uint32_t s : phase.order) {
      const ecs::SystemDesc& system = systems[s];
      out += "  " + std::to_string(++position) + ". " + system.name + " (stage " + std::to_string(plan.stage[s]) +
             (system.serial ? ", serial" : "") + ")\n";
      out += "       reads:  " + system.reads.names() + "\n       writes: " + system.writes.names() + "\n";
      if (phase.phase != ecs::Phase::Render) continue;
      const auto passes = passes_of(graph, system.name);
      out += "       passes:" + std::string(passes.empty() ? " none this frame" : "") + "\n";
      for (const auto& [declaration, pass] : passes) out += "         " + pass + "\n";
    }
  }
  return out;
}

void add_render_components(ecs::Registry& registry, ecs::Entity frame) {
  registry.add(frame, RenderContext{});
  registry.add(frame, SkinnedVertices{});
  registry.add(frame, SceneBuffers{});
  registry.add(frame, CameraDepth{});
  registry.add(frame, HardShadowMap{});
  registry.add(frame, AreaShadowPoints{});
  registry.add(frame, AreaShadowMaps{});
  registry.add(frame, ShadowVisibility{});
  registry.add(frame, FrameColor{});
}

// Each system is ordered after the systems whose handles it reads (the
// schedule requires an order wherever access conflicts).
void register_render_phase(ecs::Schedule& schedule) {
  using ecs::components;
  schedule.add_system(render_system("skin_meshes", components<anim::AssetInstance, anim::SkinPalettes>(),
                                    components<GpuSkinnedInstance, SkinnedVertices>(), &skin_meshes));
  schedule.add_system(render_system("upload_scene", components<FramePacket, SkinnedVertices>(),
                                    components<SceneBuffers>(), &upload_scene, {"skin_meshes"}));
  schedule.add_system(render_system("depth_prepass", components<FramePacket, SceneBuffers>(),
                                    components<CameraDepth>(), &depth_prepass, {"upload_scene"}));
  schedule.add_system(render_system("directional_shadow", components<FramePacket, SceneBuffers>(),
                                    components<HardShadowMap>(), &directional_shadow, {"upload_scene"}));
  schedule.add_system(render_system("shadow_points", components<FramePacket, SceneBuffers>(),
                                    components<AreaShadowPoints>(), &shadow_points, {"upload_scene"}));
  schedule.add_system(render_system("shadow_maps", components<FramePacket, SceneBuffers, AreaShadowPoints>(),
                                    components<AreaShadowMaps>(), &shadow_maps, {"shadow_points"}));
  schedule.add_system(render_system("shadow_resolve", components<FramePacket, CameraDepth, AreaShadowMaps>(),
                                    components<ShadowVisibility>(), &shadow_resolve, {"depth_prepass", "shadow_maps"}));
  schedule.add_system(render_system(
      "shade", components<FramePacket, SceneBuffers, CameraDepth, HardShadowMap, ShadowVisibility>(),
      components<FrameColor>(), &shade, {"directional_shadow", "shadow_resolve"}));
  schedule.add_system(
      render_system("debug_view", components<ShadowVisibility>(), components<FrameColor>(), &debug_view, {"shade"}));
  schedule.add_system(render_system("present_blit", {}, components<FrameColor>(), &present_blit, {"debug_view"}));
  schedule.add_system(render_system("overlay", {}, components<FrameColor>(), &overlay, {"present_blit"}));
  schedule.add_system(render_system("output_frame", components<FrameColor>(), {}, &output_frame, {"overlay"}));
  schedule.add_system(render_system("capture", components<FrameColor, ShadowVisibility, AreaShadowMaps>(), {},
                                    &capture, {"output_frame"}));
}

}  // namespace penumbra::render
