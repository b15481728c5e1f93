// Layouts of the area-light shadow passes, shared by C++ and GLSL (see
// shared_types.h for why only mat4 and vec4 members).
#ifndef PENUMBRA_SHADOW_TYPES_H
#define PENUMBRA_SHADOW_TYPES_H

#include "shared/shared_types.h"

#ifdef __cplusplus
namespace penumbra::shader {
#endif

// One light-sample view (one per view): a uniform buffer for the resolves and
// the splats (resolve_common.glsl says why), a storage buffer for the raster passes.
PENUMBRA_STRUCT(ShadowView) {
  mat4 view_proj;
  vec4 eye;    // xyz: the sample position; w: world size of one texel per unit of view depth
  vec4 axis;   // xyz: the direction the view looks (unit); w: near plane
  vec4 range;  // x: near, y: far, z: frustum width per unit depth (tan_max - tan_min, x), w: the same along y
  vec4 tangents;  // xy: tan_min, zw: tan_max, in the view's right/up axes (lights::light_view_axes)
  // The same projection factored through the light frame (right, up, axis),
  // which every view of one light shares: a splat turns a point into the
  // frame once and then needs only a subtraction, a division and three
  // multiply-adds per view instead of a 4x4 product (render/systems.cpp).
  vec4 frame_right;  // xyz: the frame's right axis; w: f n / (f - n); NDC depth = frame_eye.w - frame_right.w / d
  vec4 frame_up;     // xyz: the frame's up axis; w: unused
  vec4 frame_eye;    // xyz: the eye in the frame (dot with right, up, axis); w: f / (f - n)
  vec4 tangent_map;  // image u = (x / d) * x + y, v = (y / d) * z + w, both in [0, 1) inside the view
};

// The resolve pass's parameters (uniform buffer).
PENUMBRA_STRUCT(ResolveUniforms) {
  mat4 inverse_camera_view_proj;  // of the camera at the origin: clip to world-minus-camera
  vec4 camera_position;  // xyz
  vec4 counts;           // x: views, y: shadow-map resolution, z: visibility width, w: visibility height
  vec4 bias;             // x: normal offset in texels, y: constant depth bias (NDC depth), z: 1 when PCF is on, w: VIR's slope bias in texels
  vec4 pcss;             // x: blocker samples, y: filter samples, z: light radius (world), w: unused
  // VIR's hybrid: where in the maps (uv, xy to zw) any view may see a raster
  // mesh; the resolve reads the raster depth maps only inside it.
  vec4 raster_rect;
  vec4 poisson[64];      // xy: the blocker-search disk, zw: the filter disk (unit disk)
};

#ifdef __cplusplus
static_assert(sizeof(ShadowView) == 192, "ShadowView: one mat4 and eight vec4");
static_assert(sizeof(ResolveUniforms) == 64 + 5 * 16 + 64 * 16, "ResolveUniforms: std140 without padding");
}  // namespace penumbra::shader
#endif

#define PENUMBRA_RESOLVE_GROUP_SIZE 8
// The most light-sample views a frame has: the resolves and the splats read
// them from a uniform-buffer array of this size (AreaShadows::check_settings).
#define PENUMBRA_MAX_LIGHT_VIEWS 256
#define PENUMBRA_MAX_POISSON_SAMPLES 64

#endif
