#include "render/view_math.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra::render {

glm::mat4 camera_view_projection(const glm::vec3& eye, const glm::vec3& target, float vertical_fov_radians,
                                 float aspect, float near_plane, float far_plane, const glm::vec3& up) {
  glm::mat4 projection = glm::perspectiveRH_ZO(vertical_fov_radians, aspect, near_plane, far_plane);
  projection[1][1] *= -1.0f;
  const glm::vec3 forward = glm::normalize(target - eye);
  glm::vec3 usable_up = up;
  if (glm::length(glm::cross(forward, glm::normalize(up))) < 1e-4f) {
    // Straight along the view: the world axis most across it (straight down
    // or up, -Z: the image's top towards the scene's back).
    usable_up = std::abs(forward.y) > 0.5f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return projection * glm::lookAtRH(eye, target, usable_up);
}

glm::mat4 directional_light_view_projection(const glm::vec3& direction_to_light, const Bounds& scene_bounds) {
  const glm::vec3 centre = 0.5f * (scene_bounds.min + scene_bounds.max);
  const float radius = 0.5f * glm::length(scene_bounds.max - scene_bounds.min);
  const glm::vec3 dir = glm::normalize(direction_to_light);
  // Any up vector not parallel to the light direction will do.
  const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::mat4 view = glm::lookAtRH(centre + dir * (2.0f * radius), centre, up);
  glm::mat4 projection = glm::orthoRH_ZO(-radius, radius, -radius, radius, 0.5f * radius, 3.5f * radius);
  projection[1][1] *= -1.0f;
  return projection * view;
}

Bounds transform_bounds(const Bounds& bounds, const glm::mat4& matrix) {
  Bounds out;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p{(corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z};
    const glm::vec3 q = glm::vec3(matrix * glm::vec4(p, 1.0f));
    if (corner == 0) {
      out.min = out.max = q;
    } else {
      out.min = glm::min(out.min, q);
      out.max = glm::max(out.max, q);
    }
  }
  return out;
}

Bounds merge_bounds(const Bounds& a, const Bounds& b) { return {glm::min(a.min, b.min), glm::max(a.max, b.max)}; }

Bounds shadow_receiver_bounds(const Bounds* still, const Bounds* moving, const Bounds* previous) {
  if (!moving) return still ? *still : Bounds{};
  const Bounds tight = still ? merge_bounds(*still, *moving) : *moving;
  const glm::vec3 size = tight.max - tight.min;
  const float step = std::exp2(std::ceil(std::log2(std::max({size.x, size.y, size.z, 1e-3f}) / 32.0f)));
  if (previous) {
    const bool holds = glm::all(glm::lessThanEqual(previous->min, tight.min)) &&
                       glm::all(glm::greaterThanEqual(previous->max, tight.max));
    const bool snug = glm::all(glm::greaterThanEqual(previous->min, tight.min - 2.0f * step)) &&
                      glm::all(glm::lessThanEqual(previous->max, tight.max + 2.0f * step));
    if (holds && snug) return *previous;
  }
  // Pad only the sides where the moving geometry sticks out: a wider box
  // costs every map resolution.
  const Bounds padded{glm::floor((moving->min - step) / step) * step, glm::ceil((moving->max + step) / step) * step};
  if (!still) return padded;
  Bounds box = *still;
  for (int axis = 0; axis < 3; ++axis) {
    if (moving->min[axis] < still->min[axis]) box.min[axis] = padded.min[axis];
    if (moving->max[axis] > still->max[axis]) box.max[axis] = padded.max[axis];
  }
  return box;
}

}  // namespace penumbra::render
