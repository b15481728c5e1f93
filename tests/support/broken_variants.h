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

// VIR's hybrid draws its raster meshes into nothing: the maps hold only the
// points (system broken_hybrid_draws_nothing, between shadow_points and
// shadow_maps, wraps the casters' draw so that a call for a subset of the
// draws, which only the hybrid's raster meshes make, records nothing).
void hybrid_raster_meshes_draw_nothing(render::FrameLoop& loop);

// Raster outlines are drawn at their coarsest level whatever the texel (the
// same wrap hands the draw outline views that allow any error; with
// VirSettings::outline_levels off there are none and nothing changes).
void coarsest_outlines(render::FrameLoop& loop);

// VIR's kept static maps get the frame's maps, the hybrid's raster meshes
// drawn in: the moving meshes leave trails in later frames (system
// broken_overwrite_kept_maps, between shadow_maps and shadow_resolve, copies
// them into the image named vir_static_maps).
void raster_meshes_into_kept_maps(render::FrameLoop& loop);

}  // namespace penumbra::test_support
