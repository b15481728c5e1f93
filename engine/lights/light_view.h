#pragma once
// The perspective shadow view of one light sample, fitted to the receivers.
// Vulkan conventions, as render/view_math.h: right-handed world, clip depth in
// [0, 1], clip y flipped so +y points down the framebuffer.
#include <cstdint>

#include <glm/glm.hpp>

namespace penumbra::lights {

// The view-space x (right) and y (up) axes every shadow view of a light
// looking along `direction` uses (fit_light_view's lookAt frame): the frame
// the views' tangent ranges are measured in.
struct ViewAxes {
  glm::vec3 right{1.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
};
ViewAxes light_view_axes(glm::vec3 direction);

struct Aabb {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

struct LightView {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::mat4 view_proj{1.0f};
  float near_plane = 0.0f;
  float far_plane = 0.0f;
  // The frustum's side planes as tangents in view space (x right, y up, before
  // the clip-space flip): at depth z the frustum spans z * tan_half_min to
  // z * tan_half_max. Asymmetric, since the fit is off-axis.
  glm::vec2 tan_half_min{-1.0f};
  glm::vec2 tan_half_max{1.0f};
  // False when no part of the bounds lies in front of the light: nothing this
  // view renders can shadow the receivers; the matrices are a valid 90-degree
  // frustum from near_min to 2 * near_min so callers need no special case.
  bool covers_receivers = true;
};

// The view from `eye` looking along `light_direction` (the way the light
// shines: AreaLightShape::normal()) with an off-axis frustum fitted tightly to
// the part of `receivers` in front of the near plane. near = max(near_min,
// 0.9 * nearest corner depth), far = 1.01 * farthest corner depth. Corners at
// or behind the near plane (bounds straddling the light's plane) are replaced
// by where the box's edges cross the near plane, so the fit still covers every
// receiver point the view can see.
LightView fit_light_view(glm::vec3 eye, glm::vec3 light_direction, const Aabb& receivers, float near_min);

// fit_light_view(...).view_proj.
glm::mat4 sample_view_projection(glm::vec3 eye, glm::vec3 light_direction, const Aabb& receivers, float near_min);

// A LightView's projection factored through the light frame (right, up, and
// the direction it looks along), which all views of one light share: with q
// = (p.right, p.up, p.direction) and e = q - eye, d = e.z is the view depth,
// the image position in [0, 1)^2 is (e.x / d * tangent_map.x + tangent_map.y,
// e.y / d * tangent_map.z + tangent_map.w) (y down, as Vulkan's framebuffer)
// and the NDC depth depth_scale - depth_offset / d: view_proj's result for a
// third of its arithmetic, once q is known (the VIR splat's inner loop).
struct FactoredProjection {
  ViewAxes axes;
  glm::vec3 eye{0.0f};  // in the frame
  float depth_scale = 1.0f;   // f / (f - n)
  float depth_offset = 0.0f;  // f n / (f - n)
  glm::vec4 tangent_map{1.0f, 0.0f, 1.0f, 0.0f};
};
// `eye` may be in any translated space (camera-relative); q must then be too.
FactoredProjection factor_projection(glm::vec3 eye, glm::vec3 direction, glm::vec2 tan_half_min,
                                     glm::vec2 tan_half_max, float near_plane, float far_plane);

// World-space size of one shadow-map texel (x, y) at view depth `depth` for a
// square map of `resolution` texels: the frustum's width at that depth / R.
glm::vec2 texel_world_size(const LightView& view, float depth, uint32_t resolution);

}  // namespace penumbra::lights
