#pragma once
// Projection helpers for Vulkan's clip space: depth in [0, 1] and y pointing
// down in the framebuffer, so the GL-style y axis is flipped in the projection.
#include <glm/glm.hpp>

#include "render/mesh_shapes.h"

namespace penumbra::render {

// `up`: the camera's own up (a glTF camera's local +Y: its roll). Where it
// is (nearly) along the view direction, a world axis across the view takes
// its place, so a camera looking straight down is not degenerate.
glm::mat4 camera_view_projection(const glm::vec3& eye, const glm::vec3& target, float vertical_fov_radians,
                                 float aspect, float near_plane, float far_plane,
                                 const glm::vec3& up = glm::vec3(0.0f, 1.0f, 0.0f));

// Orthographic view-projection looking along -direction_to_light that just
// covers the world-space bounds (a hard shadow map fitted to the receivers).
glm::mat4 directional_light_view_projection(const glm::vec3& direction_to_light, const Bounds& scene_bounds);

Bounds transform_bounds(const Bounds& bounds, const glm::mat4& matrix);
Bounds merge_bounds(const Bounds& a, const Bounds& b);

// The box the shadow views are fitted to: the still geometry's bounds and
// where the moving geometry sticks out of them, its bounds padded by a grid
// step (a power of two near 1/32 of the scene) and rounded out to the grid. `previous` (last frame's box)
// is kept while it still holds everything and is at most two steps too big on
// any side: characters walking about do not refit the views every frame, so
// VIR's kept static maps (splatted for these views) stay valid. Without
// moving geometry the box is the still bounds exactly. Any may be null.
Bounds shadow_receiver_bounds(const Bounds* still, const Bounds* moving, const Bounds* previous);

}  // namespace penumbra::render
