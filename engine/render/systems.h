#pragma once
// The scene's CPU systems, registered on a schedule by
// register_render_systems(): settings requests (Input) → spin (Simulate) →
// world matrices (Hierarchy) → light samples (LightSampling) → the frame
// packet, then the light views fitted to its bounds (Extract). The Render phase's systems, which add the frame-graph
// passes, are frame/render_systems.h's.
#include "ecs/ecs.h"

namespace penumbra::render {

// Input: each light's ShadowSettingsRequest applied or refused (components.h).
void apply_shadow_settings_requests(ecs::Registry& registry, ecs::CommandBuffer& commands,
                                    const ecs::FrameContext& frame);
void spin_entities(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
void update_world_matrices(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
// LightSampling: each area light's V sample positions (PCSS: its centre).
void sample_area_lights(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
void extract_frame_packet(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
// Extract, after the packet: one view per light sample, fitted to the
// packet's scene bounds (lights::fit_light_view), camera-relative.
void fit_light_views(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);

void register_render_systems(ecs::Schedule& schedule);

}  // namespace penumbra::render
