#version 460
// Geometry-shader splat: the point against each view of this draw (at most
// 32; the caller draws once per group of 32), one point primitive per view
// that sees it. The primitive only buys one fragment invocation, which writes
// the k x k block (splat_gs.frag), so it is placed on a texel inside the
// viewport even where the block starts outside it.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"
#include "shared/shadow_types.h"

layout(points) in;
layout(points, max_vertices = 32) out;

// A uniform buffer: lavapipe reads it with scalar loads (resolve_common.glsl).
layout(set = 0, binding = 0, std140) uniform Views { ShadowView views[PENUMBRA_MAX_LIGHT_VIEWS]; };
layout(push_constant, std430) uniform Push { SplatPush push; };

#include "splat_common.glsl"

layout(location = 0) flat in uvec4 in_point[];
layout(location = 0) flat out ivec4 out_block;  // xy: corner, z: size, w: layer
layout(location = 1) flat out uint out_depth_bits;

void main() {
  uvec4 point = in_point[0];
  vec3 p = uintBitsToFloat(point.xyz) + push.offset.xyz;
  uint first_view = push.views.x, view_count = min(push.views.y, 32u);
  int first_layer = int(push.source.z);
  float r = float(push.views.z);
  for (uint v = first_view; v < first_view + view_count; ++v) {
    SplatTarget target;
    if (!splat_target(p, point.w, views[v], push.views.w != 0u, target)) continue;
    out_block = ivec4(target.corner, target.size, first_layer + int(v - first_view));
    out_depth_bits = target.depth_bits;
    vec2 texel = vec2(clamp(target.corner, ivec2(0), ivec2(target.resolution - 1))) + 0.5;
    gl_Position = vec4(texel / r * 2.0 - 1.0, 0.0, 1.0);
    EmitVertex();
    EndPrimitive();
  }
}
