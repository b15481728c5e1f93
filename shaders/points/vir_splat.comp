#version 460
// Splatting points into depth buffers, compute (the dissertation's method 9
// when one traversal covers all V views; serial and partially parallel runs
// cover one or K views per dispatch). One invocation per point, a loop over
// the traversal's views: nearest texel, depth as float bits (non-negative
// floats order like their bits), a read first to skip hopeless updates, then
// an atomic min. Where the perspective footprint (the point's spacing seen by
// the view, from its normal) exceeds one texel, a k x k block is written, so
// points generated for the light's centre still close every texel.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"
#include "shared/shadow_types.h"

layout(local_size_x = PENUMBRA_SPLAT_GROUP_SIZE) in;
layout(set = 0, binding = 0, std430) readonly buffer Views { ShadowView views[]; };
layout(set = 0, binding = 1, std430) readonly buffer Counters { uint counters[]; };
layout(set = 0, binding = 2, std430) readonly buffer Points { uvec4 points[]; };
layout(set = 0, binding = 3, r32ui) uniform coherent uimage2DArray maps;
layout(push_constant, std430) uniform Push { SplatPush push; };

#include "splat_common.glsl"

void main() {
  uint level = uint(push.source.x);
  uint count = counters[PENUMBRA_COUNTER_SPLAT_DISPATCH + 4u * level + 3u];
  uint first_view = uint(push.views.x), view_count = uint(push.views.y);
  int first_layer = int(push.source.z);
  uint stride = gl_NumWorkGroups.x * PENUMBRA_SPLAT_GROUP_SIZE;
  bool footprints = push.views.w > 0.5;
  vec3 frame_right = views[first_view].frame_right.xyz;  // the same in every view
  vec3 frame_up = views[first_view].frame_up.xyz;
  vec3 frame_axis = views[first_view].axis.xyz;
  for (uint index = gl_GlobalInvocationID.x; index < count; index += stride) {
    uvec4 point = points[index];
    vec3 p = uintBitsToFloat(point.xyz) + push.offset.xyz;
    if (!footprints) {  // one texel per view: the common case, kept lean
      // The light frame all views share: q once per point, then per view a
      // third of the 4x4 product's arithmetic and loads.
      float r = push.views.z;
      vec3 q = to_light_frame(p, frame_right, frame_up, frame_axis);
      for (uint v = first_view; v < first_view + view_count; ++v) {
        vec2 xy;
        float depth;
        if (!project_to_view(q, views[v].frame_eye, views[v].tangent_map, views[v].frame_right.w, r, xy, depth))
          continue;
        if (!near_texel_centre(xy)) continue;
        uint bits = floatBitsToUint(depth);
        ivec3 texel = ivec3(ivec2(xy), first_layer + int(v - first_view));
        if (imageLoad(maps, texel).r <= bits) continue;
        imageAtomicMin(maps, texel, bits);
      }
      continue;
    }
    for (uint v = first_view; v < first_view + view_count; ++v) {
      SplatTarget target;
      if (!splat_target(p, point.w, views[v], true, target))
        continue;
      int layer = first_layer + int(v - first_view);
      for (int y = 0; y < target.size; ++y)
        for (int x = 0; x < target.size; ++x) {
          ivec3 texel = ivec3(target.corner + ivec2(x, y), layer);
          if (any(greaterThanEqual(texel.xy, ivec2(target.resolution))) || any(lessThan(texel.xy, ivec2(0)))) continue;
          if (imageLoad(maps, texel).r <= target.depth_bits) continue;
          imageAtomicMin(maps, texel, target.depth_bits);
        }
    }
  }
}
