#pragma once
// Projection helpers for Vulkan's clip space: depth in [0, 1] and y pointing
// down in the framebuffer, so the GL-style y axis is flipped in the projection.
#include <glm/glm.hpp>

#include "render/mesh_shapes.h"

namespace penumbra::render {

glm::mat4 camera_view_projection(const glm::vec3& eye, const glm::vec3& target, float vertical_fov_radians,
                                 float aspect, float near_plane, float far_plane);

// Orthographic view-projection looking along -direction_to_light that just
// covers the world-space bounds (a hard shadow map fitted to the receivers).
glm::mat4 directional_light_view_projection(const glm::vec3& direction_to_light, const Bounds& scene_bounds);

Bounds transform_bounds(const Bounds& bounds, const glm::mat4& matrix);
Bounds merge_bounds(const Bounds& a, const Bounds& b);

}  // namespace penumbra::render
