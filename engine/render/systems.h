#pragma once
// The first frame's CPU systems, registered on a schedule by
// register_render_systems(): spin (Simulate) → world matrices (Hierarchy) →
// extract the frame packet (Extract). The Render phase (adding frame-graph
// passes) runs from the Renderer, which owns the GPU objects.
#include "ecs/ecs.h"

namespace penumbra::render {

void spin_entities(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
void update_world_matrices(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
// LightSampling: each area light's V sample positions (PCSS: its centre).
void sample_area_lights(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
void extract_frame_packet(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);

void register_render_systems(ecs::Schedule& schedule);

}  // namespace penumbra::render
