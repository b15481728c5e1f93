#pragma once
// Deliberately broken variants that image tests must catch, made from outside
// the engine: each adds one system to a FrameLoop's schedule that breaks the
// frame the way a regression would, through the same components and frame
// graph the engine's own systems use. The engine carries no test switch for
// these.
#include "frame/frame_loop.h"

namespace penumbra::test_support {

// The skinned meshes are drawn by no pass: their draws leave the frame
// packet after Extract (system broken_drop_skinned_draws, after fit_light_views).
void drop_skinned_draws(render::FrameLoop& loop);

// The directional light's shadow pass writes nothing: shade reads a shadow
// map that was only cleared (system broken_empty_shadow_map, between
// directional_shadow and shade; the real shadow pass is then culled).
void empty_directional_shadow_map(render::FrameLoop& loop);

}  // namespace penumbra::test_support
