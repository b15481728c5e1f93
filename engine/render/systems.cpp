#include "render/systems.h"

#include <algorithm>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/animation_systems.h"
#include "core/log.h"
#include "render/asset_scene.h"
#include "render/components.h"
#include "render/shadow_settings_schema.h"
#include "render/skinning_system.h"
#include "lights/light_view.h"
#include "render/view_math.h"

namespace penumbra::render {

// Rotation from the frame's absolute time rather than accumulated dt, so the
// same frame index always gives the same image (determinism).
void spin_entities(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext& frame) {
  registry.view<const Spin, Transform>().each([&](ecs::Entity, const Spin& spin, Transform& transform) {
    transform.rotation = glm::angleAxis(spin.radians_per_second * static_cast<float>(frame.time_s), spin.axis);
  });
}

void update_world_matrices(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext&) {
  registry.view<const Transform, WorldMatrix>().each([](ecs::Entity, const Transform& t, WorldMatrix& world) {
    world.value = glm::translate(glm::mat4(1.0f), t.translation) * glm::mat4_cast(t.rotation) *
                  glm::scale(glm::mat4(1.0f), t.scale);
  });
}

void sample_area_lights(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext& frame) {
  registry.view<const AreaLight, const ShadowSettings, LightSamples>().each(
      [&](ecs::Entity, const AreaLight& light, const ShadowSettings& settings, LightSamples& samples) {
        if (settings.technique == ShadowTechnique::Pcss) {  // effective_view_count: the centre alone
          samples.positions.assign(1, light.shape.center);
          return;
        }
        samples.positions = lights::sample_light(
            light.shape, {effective_view_count(settings), settings.seed, settings.rotate_per_frame}, frame.frame_index);
      });
}

namespace {

void extract_area_light(const AreaLight& light, const ShadowSettings& settings, const LightSamples& samples,
                        FramePacket& packet) {
  AreaShadowPacket& area = packet.area;
  area.technique = settings.technique;
  area.settings = settings;
  area.shape = light.shape;
  area.samples = samples.positions;
  area.views.clear();  // fit_light_views's
  packet.area_light = true;
  // Shading: the direction to the light is per fragment (w = 1: a position).
  packet.uniforms.light_direction = glm::vec4(light.shape.center, 1.0f);
  packet.uniforms.light_color = glm::vec4(light.color, light.ambient);
}

// The splat's form of view_proj (lights::factor_projection), from the
// camera-relative eye.
void factor_projection(shader::ShadowView& view) {
  const glm::vec3 axis(view.axis);
  const lights::FactoredProjection f =
      lights::factor_projection(glm::vec3(view.eye), axis, glm::vec2(view.tangents.x, view.tangents.y),
                                glm::vec2(view.tangents.z, view.tangents.w), view.range.x, view.range.y);
  view.frame_right = glm::vec4(f.axes.right, f.depth_offset);
  view.frame_up = glm::vec4(f.axes.up, 0.0f);
  view.frame_eye = glm::vec4(f.eye, f.depth_scale);
  view.tangent_map = f.tangent_map;
}

// World to camera-relative for everything the GPU reads, in double: M' = M T(c).
void make_camera_relative(FramePacket& packet) {
  const glm::dvec3 c(packet.world.camera_position);
  const glm::dmat4 from_relative = glm::translate(glm::dmat4(1.0), c);
  glm::vec4& light = packet.uniforms.light_direction;
  if (light.w > 0.5f) light = glm::vec4(glm::vec3(glm::dvec3(light) - c), 1.0f);
  packet.uniforms.light_view_proj = glm::mat4(glm::dmat4(packet.uniforms.light_view_proj) * from_relative);
}

// One view per light sample, fitted to the whole scene so that any receiver
// the camera sees is inside every map; camera-relative, as the GPU reads it.
void fit_views(const FramePacket& packet, std::vector<shader::ShadowView>& views) {
  const AreaShadowPacket& area = packet.area;
  const lights::Aabb receivers{packet.scene_bounds.min, packet.scene_bounds.max};
  const float near_min = 1e-3f * std::max(glm::length(receivers.max - receivers.min), 1e-3f);
  const glm::vec3 direction = area.shape.normal();
  const glm::dvec3 c(packet.world.camera_position);
  const glm::dmat4 from_relative = glm::translate(glm::dmat4(1.0), c);
  views.clear();
  for (const glm::vec3& eye : area.samples) {
    const lights::LightView fit = lights::fit_light_view(eye, direction, receivers, near_min);
    const float width_per_depth = fit.tan_half_max.x - fit.tan_half_min.x;
    shader::ShadowView view;
    view.view_proj = glm::mat4(glm::dmat4(fit.view_proj) * from_relative);
    view.eye = glm::vec4(glm::vec3(glm::dvec3(eye) - c), width_per_depth / static_cast<float>(area.settings.resolution));
    view.axis = glm::vec4(direction, fit.near_plane);
    view.range = glm::vec4(fit.near_plane, fit.far_plane, width_per_depth, fit.tan_half_max.y - fit.tan_half_min.y);
    view.tangents = glm::vec4(fit.tan_half_min, fit.tan_half_max);
    factor_projection(view);
    views.push_back(view);
  }
}

}  // namespace

void extract_frame_packet(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext&) {
  registry.view<FramePacket>().each([&](ecs::Entity, FramePacket& packet) {
    packet.draws.clear();
    registry.view<const WorldMatrix, const MeshInstance>().each(
        [&](ecs::Entity, const WorldMatrix& world, const MeshInstance& mesh) {
          const Bounds b = transform_bounds(mesh.local_bounds, world.value);
          packet.draws.push_back({mesh.mesh, -1, world.value, mesh.base_color, b});
        });
    append_asset_draws(registry, packet.draws);
    // Skinned draws move every frame; the rest hold still (the built-in
    // scene's spinning cube turns about its centre, inside its own bounds).
    std::optional<Bounds> still, moving;
    for (const DrawItem& draw : packet.draws) {
      std::optional<Bounds>& into = draw.skinned_vertices >= 0 ? moving : still;
      into = into ? merge_bounds(*into, draw.world_bounds) : draw.world_bounds;
    }
    const Bounds previous = packet.scene_bounds;  // the packet persists: last frame's box
    packet.scene_bounds = shadow_receiver_bounds(still ? &*still : nullptr, moving ? &*moving : nullptr,
                                                 packet.draws_seen ? &previous : nullptr);
    packet.draws_seen = true;
    registry.view<const Camera>().each([&](ecs::Entity, const Camera& camera) {
      packet.world.camera_view_proj = camera_view_projection(
          camera.position, camera.target, camera.vertical_fov_radians, camera.aspect, camera.near_plane,
          camera.far_plane, camera.up);
      packet.world.camera_position = camera.position;
      // The same camera standing at the origin: what the GPU uses.
      packet.uniforms.camera_view_proj =
          camera_view_projection(glm::vec3(0.0f), camera.target - camera.position, camera.vertical_fov_radians,
                                 camera.aspect, camera.near_plane, camera.far_plane, camera.up);
      packet.uniforms.camera_position = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    });
    packet.shadows = false;
    packet.area_light = false;
    packet.area.technique = ShadowTechnique::Off;
    registry.view<const AreaLight, const ShadowSettings, const LightSamples>().each(
        [&](ecs::Entity, const AreaLight& light, const ShadowSettings& settings, const LightSamples& samples) {
          extract_area_light(light, settings, samples, packet);
        });
    registry.view<const DirectionalLight>().each([&](ecs::Entity, const DirectionalLight& light) {
      const glm::vec3 dir = glm::normalize(light.direction_to_light);
      packet.uniforms.light_direction = glm::vec4(dir, 0.0f);
      packet.uniforms.light_color = glm::vec4(light.color, light.ambient);
      packet.uniforms.light_view_proj = directional_light_view_projection(dir, packet.scene_bounds);
      packet.uniforms.shadow_params =
          glm::vec4(1.0f / static_cast<float>(light.shadow_resolution), light.depth_bias, light.normal_offset, 0.0f);
      packet.shadows = light.casts_shadow;
      packet.shadow_resolution = light.shadow_resolution;
    });
    packet.world.light = packet.uniforms.light_direction;
    make_camera_relative(packet);
  });
}

void apply_shadow_settings_requests(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext&) {
  registry.view<const ShadowSettingsRequest, ShadowSettings>().each(
      [&](ecs::Entity light, const ShadowSettingsRequest& request, ShadowSettings& settings) {
        Status fits = check_shadow_setting_ranges(request.wanted);
        if (const auto* check = registry.try_get<const ShadowSettingsCheck>(light); fits && check && check->fits)
          fits = check->fits(request.wanted);
        commands.remove<ShadowSettingsRequest>(light);
        if (fits) {
          settings = request.wanted;
          return;
        }
        PENUMBRA_WARN("shadow settings refused: %s", fits.error().message.c_str());
        if (auto* refusal = registry.try_get<ShadowSettingsRefusal>(light))
          refusal->reason = fits.error().message;
        else
          commands.add(light, ShadowSettingsRefusal{fits.error().message});
      });
}

void fit_light_views(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext&) {
  registry.view<FramePacket>().each([](ecs::Entity, FramePacket& packet) {
    if (packet.area_light) fit_views(packet, packet.area.views);
  });
}

void register_render_systems(ecs::Schedule& schedule) {
  schedule.add_system({.name = "apply_shadow_settings_requests",
                       .phase = ecs::Phase::Input,
                       .reads = ecs::components<ShadowSettingsRequest, ShadowSettingsCheck>(),
                       .writes = ecs::components<ShadowSettings, ShadowSettingsRefusal>(),
                       .run = &apply_shadow_settings_requests});
  schedule.add_system({.name = "spin_entities",
                       .phase = ecs::Phase::Simulate,
                       .reads = ecs::components<Spin>(),
                       .writes = ecs::components<Transform>(),
                       .run = &spin_entities});
  schedule.add_system({.name = "update_world_matrices",
                       .phase = ecs::Phase::Hierarchy,
                       .reads = ecs::components<Transform>(),
                       .writes = ecs::components<WorldMatrix>(),
                       .run = &update_world_matrices});
  schedule.add_system({.name = "sample_area_lights",
                       .phase = ecs::Phase::LightSampling,
                       .reads = ecs::components<AreaLight, ShadowSettings>(),
                       .writes = ecs::components<LightSamples>(),
                       .run = &sample_area_lights});
  schedule.add_system({.name = "extract_frame_packet",
                       .phase = ecs::Phase::Extract,
                       .reads = ecs::components<WorldMatrix, MeshInstance, anim::AssetInstance, AssetDraws, anim::SkinPalettes,
                                                   Camera, DirectionalLight, AreaLight, ShadowSettings, LightSamples>(),
                       .writes = ecs::components<FramePacket>(),
                       .run = &extract_frame_packet});
  schedule.add_system({.name = "cull_hidden_characters",
                       .phase = ecs::Phase::Extract,
                       .writes = ecs::components<FramePacket, GpuSkinnedInstance>(),
                       .after = {"extract_frame_packet"},
                       .run = &cull_hidden_characters});
  schedule.add_system({.name = "fit_light_views",
                       .phase = ecs::Phase::Extract,
                       .writes = ecs::components<FramePacket>(),
                       .after = {"cull_hidden_characters"},
                       .run = &fit_light_views});
}

}  // namespace penumbra::render
