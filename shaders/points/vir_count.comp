#version 460
// The sampling-rate view's first half (the dissertation's Fig. 5.4): how many
// points land in each texel of one view (push.views.x), by an atomic add.
// vir_sampling_view.comp colours the counts against the rasterized coverage.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"
#include "shared/shadow_types.h"

layout(local_size_x = PENUMBRA_SPLAT_GROUP_SIZE) in;
// A uniform buffer: lavapipe reads it with scalar loads (resolve_common.glsl).
layout(set = 0, binding = 0, std140) uniform Views { ShadowView views[PENUMBRA_MAX_LIGHT_VIEWS]; };
layout(set = 0, binding = 1, std430) readonly buffer Counters { uint counters[]; };
layout(set = 0, binding = 2, std430) readonly buffer Points { uvec4 points[]; };
layout(set = 0, binding = 3, r32ui) uniform uimage2DArray counts;
layout(push_constant, std430) uniform Push { SplatPush push; };

void main() {
  uint level = push.source.x;
  uint count = counters[PENUMBRA_COUNTER_SPLAT_DISPATCH + 4u * level + 3u];
  uint stride = gl_NumWorkGroups.x * PENUMBRA_SPLAT_GROUP_SIZE;
  float r = float(push.views.z);
  for (uint index = gl_GlobalInvocationID.x; index < count; index += stride) {
    vec3 p = uintBitsToFloat(points[index].xyz) + push.offset.xyz;
    vec4 clip = views[push.views.x].view_proj * vec4(p, 1.0);
    if (!(clip.w > 0.0)) continue;
    vec3 ndc = clip.xyz / clip.w;
    vec2 xy = (ndc.xy * 0.5 + 0.5) * r;
    if (!(xy.x >= 0.0 && xy.x < r && xy.y >= 0.0 && xy.y < r && ndc.z >= 0.0 && ndc.z <= 1.0)) continue;
    imageAtomicAdd(counts, ivec3(ivec2(xy), 0), 1u);
  }
}
