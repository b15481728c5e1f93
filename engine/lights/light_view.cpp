#include "lights/light_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/assert.h"

namespace penumbra::lights {
namespace {

std::array<glm::vec3, 8> corners_of(const Aabb& box) {
  std::array<glm::vec3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[i] = {(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z};
  }
  return corners;
}

// Vulkan's framebuffer y points down; negate clip y (the whole row, since an
// off-axis frustum also has a y term in the z column).
glm::mat4 flip_clip_y(glm::mat4 projection) {
  for (int column = 0; column < 4; ++column) projection[column][1] = -projection[column][1];
  return projection;
}

LightView make_view(const glm::mat4& view, glm::vec2 tan_min, glm::vec2 tan_max, float near_plane,
                    float far_plane) {
  LightView out;
  out.view = view;
  out.proj = flip_clip_y(glm::frustumRH_ZO(tan_min.x * near_plane, tan_max.x * near_plane, tan_min.y * near_plane,
                                           tan_max.y * near_plane, near_plane, far_plane));
  out.view_proj = out.proj * out.view;
  out.near_plane = near_plane;
  out.far_plane = far_plane;
  out.tan_half_min = tan_min;
  out.tan_half_max = tan_max;
  return out;
}

}  // namespace

ViewAxes light_view_axes(glm::vec3 direction) {
  const glm::vec3 dir = glm::normalize(direction);
  // Any up vector not parallel to the light direction will do (as view_math).
  const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  ViewAxes axes;
  axes.right = glm::normalize(glm::cross(dir, up));  // as glm::lookAtRH
  axes.up = glm::cross(axes.right, dir);
  return axes;
}

LightView fit_light_view(glm::vec3 eye, glm::vec3 light_direction, const Aabb& receivers, float near_min) {
  PENUMBRA_ASSERT(near_min > 0.0f, "fit_light_view: near_min must be positive");
  PENUMBRA_ASSERT(glm::length(light_direction) > 0.0f, "fit_light_view: zero light direction");
  const glm::vec3 dir = glm::normalize(light_direction);
  // Any up vector not parallel to the light direction will do (as view_math).
  const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::mat4 view = glm::lookAtRH(eye, eye + dir, up);

  // View space looks down -z: depth = -z.
  std::array<glm::vec3, 8> corners = corners_of(receivers);
  float min_depth = std::numeric_limits<float>::max();
  float max_depth = std::numeric_limits<float>::lowest();
  for (glm::vec3& corner : corners) {
    corner = glm::vec3(view * glm::vec4(corner, 1.0f));
    min_depth = std::min(min_depth, -corner.z);
    max_depth = std::max(max_depth, -corner.z);
  }
  if (max_depth <= near_min) {
    LightView empty = make_view(view, glm::vec2(-1.0f), glm::vec2(1.0f), near_min, 2.0f * near_min);
    empty.covers_receivers = false;
    return empty;
  }
  const float near_plane = std::max(near_min, 0.9f * min_depth);
  const float far_plane = 1.01f * max_depth;

  // The visible part of the box: corners in front of the near plane plus the
  // points where edges cross it. Its tangents bound the whole clipped box.
  std::vector<glm::vec3> points;
  for (int i = 0; i < 8; ++i) {
    if (-corners[i].z >= near_plane) points.push_back(corners[i]);
    for (int axis_bit : {1, 2, 4}) {
      const int j = i | axis_bit;
      if (j == i) continue;  // each edge once, from its lower-index end
      const float di = -corners[i].z - near_plane;
      const float dj = -corners[j].z - near_plane;
      if ((di < 0.0f) != (dj < 0.0f)) points.push_back(glm::mix(corners[i], corners[j], di / (di - dj)));
    }
  }
  glm::vec2 tan_min{std::numeric_limits<float>::max()};
  glm::vec2 tan_max{std::numeric_limits<float>::lowest()};
  for (const glm::vec3& p : points) {
    const glm::vec2 t = glm::vec2(p.x, p.y) / std::max(-p.z, near_plane);
    tan_min = glm::min(tan_min, t);
    tan_max = glm::max(tan_max, t);
  }
  // Receivers beside the eye (a box around or behind the light: corners
  // behind the near plane, edges crossing it at x / near_min) would stretch
  // the frustum to thousands of tangent units, and then R texels cover the
  // whole receiver box with a handful (a light shut in a 1 m box over a 10 m
  // floor: 2.7 tangent units per texel at R = 256, and the floor lit through
  // the walls). Past 85 degrees off the axis a map resolves little anyway,
  // and those receivers get under cos(85) = 0.09 of the light; they fall
  // outside the view instead.
  constexpr float kMaxTangent = 11.43f;  // tan(85 degrees)
  tan_min = glm::clamp(tan_min, glm::vec2(-kMaxTangent), glm::vec2(kMaxTangent));
  tan_max = glm::clamp(tan_max, glm::vec2(-kMaxTangent), glm::vec2(kMaxTangent));
  // A flat box seen edge-on would give a zero-width frustum; keep it invertible.
  const glm::vec2 pad = glm::max(glm::vec2(1e-6f), 1e-6f * (tan_max - tan_min));
  for (int axis = 0; axis < 2; ++axis) {
    if (tan_max[axis] - tan_min[axis] < pad[axis]) {
      tan_min[axis] -= pad[axis];
      tan_max[axis] += pad[axis];
    }
  }
  return make_view(view, tan_min, tan_max, near_plane, far_plane);
}

glm::mat4 sample_view_projection(glm::vec3 eye, glm::vec3 light_direction, const Aabb& receivers, float near_min) {
  return fit_light_view(eye, light_direction, receivers, near_min).view_proj;
}

FactoredProjection factor_projection(glm::vec3 eye, glm::vec3 direction, glm::vec2 tan_half_min,
                                     glm::vec2 tan_half_max, float near_plane, float far_plane) {
  // No check that far > near: a scene with NaN bounds gives NaN planes, and
  // then NaN entries, which every splat bounds test rejects, as the matrix's.
  const glm::vec3 axis = glm::normalize(direction);
  FactoredProjection out;
  out.axes = light_view_axes(axis);
  out.eye = {glm::dot(eye, out.axes.right), glm::dot(eye, out.axes.up), glm::dot(eye, axis)};
  // glm::frustumRH_ZO: NDC depth = f / (f - n) - f n / ((f - n) d); in double,
  // as the matrix's own entries are rounded once.
  const double n = near_plane, f = far_plane;
  out.depth_scale = static_cast<float>(f / (f - n));
  out.depth_offset = static_cast<float>(f * n / (f - n));
  // u = (x / d - tan_min.x) / width; v = (tan_max.y - y / d) / height, since
  // make_view flips clip y.
  const glm::vec2 size = tan_half_max - tan_half_min;
  out.tangent_map = {1.0f / size.x, -tan_half_min.x / size.x, -1.0f / size.y, tan_half_max.y / size.y};
  return out;
}

glm::vec2 texel_world_size(const LightView& view, float depth, uint32_t resolution) {
  PENUMBRA_ASSERT(resolution > 0, "texel_world_size: zero resolution");
  return depth * (view.tan_half_max - view.tan_half_min) / static_cast<float>(resolution);
}

}  // namespace penumbra::lights
