// Shared by the resolve passes: the receiver point and normal of a camera
// pixel, rebuilt from the depth buffer alone, and the normal offset.
#extension GL_GOOGLE_include_directive : require
#include "shared/shadow_types.h"

layout(local_size_x = PENUMBRA_RESOLVE_GROUP_SIZE, local_size_y = PENUMBRA_RESOLVE_GROUP_SIZE) in;

layout(set = 0, binding = 0) uniform sampler2D camera_depth;
#ifdef PENUMBRA_SPLATTED_MAPS
// VIR's maps: depth as float bits in r32ui texels (no comparison sampler
// can read them; resolve_vir.glsl filters by hand).
layout(set = 0, binding = 1) uniform usampler2DArray shadow_maps;
#else
layout(set = 0, binding = 1) uniform sampler2DArrayShadow shadow_maps;  // compare; linear filter = 2x2 PCF
#endif
// A uniform buffer: lavapipe reads a uniform buffer at a uniform offset with
// one scalar load, and a storage buffer with a loop over the SIMD lanes; the
// per-view loop reads a view's fields at each step (the VIR trace a quarter
// faster, MVR's resolve 1.6x). ShadowView is all vec4 and mat4, so std140 is
// the storage buffer's layout. Nothing read here steers a branch on its own,
// so lavapipe's uniform inlining (below) never recompiles for new views.
layout(set = 0, binding = 2, std140) uniform Views { ShadowView views[PENUMBRA_MAX_LIGHT_VIEWS]; };
// A storage buffer, not a uniform buffer: lavapipe (Mesa 22.3) inlines
// uniform-buffer values that steer control flow and recompiles the shader when
// they change, which here meant a JIT compile every frame (RSS growing by
// 430 KB a frame, 15.9 ms frames against 11.4 at 320x180). Storage buffers
// are never inlined.
layout(set = 0, binding = 3, std430) readonly buffer Resolve { ResolveUniforms u; };
#ifdef PENUMBRA_VISIBILITY_READ_WRITE
// VIR's fill-in reads the traced pixels back from the image it completes.
layout(set = 0, binding = 4, r32f) uniform coherent image2D visibility;
#else
layout(set = 0, binding = 4, r32f) uniform writeonly image2D visibility;
#endif
layout(set = 0, binding = 5) uniform sampler2DArray shadow_depths;      // raw depths (PCSS blocker search)

ivec2 image_size() { return ivec2(u.counts.zw); }

// Positions here are relative to the camera (world minus camera position),
// like everything the CPU hands over (FramePacket): the inverse view-
// projection is that of the camera standing at the origin, inverted in
// double, and the views' matrices and eyes are relative too. A scene far from
// the origin then loses no precision here.
mat4 camera_relative_inverse() { return u.inverse_camera_view_proj; }

vec3 relative_at(ivec2 px, float depth) {
  vec2 ndc = (vec2(px) + 0.5) / vec2(image_size()) * 2.0 - 1.0;
  vec4 p = camera_relative_inverse() * vec4(ndc, depth, 1.0);
  return p.xyz / p.w;
}

// The difference to the neighbour along `step` on the side whose depth is
// closer, so the tangent does not cross a silhouette. Null when neither
// neighbour is a receiver inside the image.
vec3 tangent(ivec2 px, ivec2 step, float depth, vec3 p) {
  ivec2 size = image_size();
  ivec2 a = px + step, b = px - step;
  bool a_ok = all(greaterThanEqual(a, ivec2(0))) && all(lessThan(a, size));
  bool b_ok = all(greaterThanEqual(b, ivec2(0))) && all(lessThan(b, size));
  float da = a_ok ? texelFetch(camera_depth, a, 0).r : 1.0;
  float db = b_ok ? texelFetch(camera_depth, b, 0).r : 1.0;
  a_ok = a_ok && da < 1.0;
  b_ok = b_ok && db < 1.0;
  if (a_ok && (!b_ok || abs(da - depth) <= abs(db - depth))) return relative_at(a, da) - p;
  if (b_ok) return p - relative_at(b, db);
  return vec3(0.0);
}

// False for sky (nothing drawn at that pixel). p is relative to the camera.
bool receiver(ivec2 px, out vec3 p, out vec3 n) {
  float depth = texelFetch(camera_depth, px, 0).r;
  p = vec3(0.0);
  n = vec3(0.0, 1.0, 0.0);
  if (depth >= 1.0) return false;
  p = relative_at(px, depth);
  vec3 c = cross(tangent(px, ivec2(1, 0), depth, p), tangent(px, ivec2(0, 1), depth, p));
  if (dot(c, c) > 0.0) n = normalize(c);
  if (dot(n, -p) < 0.0) n = -n;  // towards the camera, which is the origin here
  return true;
}

// The view's eye, relative to the camera like everything else.
vec3 relative_eye(ShadowView view) { return view.eye.xyz; }

// The receiver moved along its normal by bias.x texels of `view` at its depth
// (normal-offset biasing: the texel's world size grows with depth).
vec3 offset_receiver(vec3 p, vec3 n, ShadowView view) {
  float depth = max(dot(p - relative_eye(view), view.axis.xyz), view.range.x);
  return p + n * (u.bias.x * view.eye.w * depth);
}

// Shadow-map coordinates of q (camera-relative) in `view`: xy in [0,1], z the
// NDC depth. False when q lies outside the view, where nothing the view saw
// can shadow it.
bool project(vec3 q, ShadowView view, out vec3 coords) {
  vec4 clip = view.view_proj * vec4(q, 1.0);
  coords = vec3(0.0);
  if (!(clip.w > 0.0)) return false;
  vec3 ndc = clip.xyz / clip.w;
  coords = vec3(ndc.xy * 0.5 + 0.5, ndc.z);
  return all(greaterThanEqual(coords.xy, vec2(0.0))) && all(lessThanEqual(coords.xy, vec2(1.0))) && coords.z <= 1.0;
}
