// The body of the compute splat (vir_splat.comp, vir_splat_buffer.comp): the
// including file includes shared/point_types.h, declares the push constants
// (push) and the maps at binding 3 on, and how to read and atomically lower one
// texel of them: MAP_LOAD(ivec3 texel) and MAP_MIN(ivec3 texel, uint bits).
#include "shared/shadow_types.h"

layout(local_size_x = PENUMBRA_SPLAT_GROUP_SIZE) in;
// Read a texel before its atomic min, which then runs only where the point is
// nearer; false: every texel a point passes goes to the atomic min. The same
// maps either way (engine/points/splat_pipelines.h says which is faster where).
layout(constant_id = 0) const bool kReadFirst = true;
// A uniform buffer: lavapipe reads it with scalar loads (resolve_common.glsl).
layout(set = 0, binding = 0, std140) uniform Views { ShadowView views[PENUMBRA_MAX_LIGHT_VIEWS]; };
layout(set = 0, binding = 1, std430) readonly buffer Counters { uint counters[]; };
layout(set = 0, binding = 2, std430) readonly buffer Points { uvec4 points[]; };

#include "splat_common.glsl"

void main() {
  uint level = push.source.x;
  uint count = counters[PENUMBRA_COUNTER_SPLAT_DISPATCH + 4u * level + 3u];
  uint first_view = push.views.x, view_count = push.views.y;
  int first_layer = int(push.source.z);
  uint stride = gl_NumWorkGroups.x * PENUMBRA_SPLAT_GROUP_SIZE;
  bool footprints = push.views.w != 0u;
  vec3 frame_right = views[first_view].frame_right.xyz;  // the same in every view
  vec3 frame_up = views[first_view].frame_up.xyz;
  vec3 frame_axis = views[first_view].axis.xyz;
  for (uint index = gl_GlobalInvocationID.x; index < count; index += stride) {
    uvec4 point = points[index];
    vec3 p = uintBitsToFloat(point.xyz) + push.offset.xyz;
    if (!footprints) {  // one texel per view: the common case, kept lean
      // The light frame all views share: q once per point, then per view a
      // third of the 4x4 product's arithmetic and loads.
      float r = float(push.views.z);
      vec3 q = to_light_frame(p, frame_right, frame_up, frame_axis);
      for (uint v = first_view; v < first_view + view_count; ++v) {
        vec2 xy;
        float depth;
        if (!project_to_view(q, views[v].frame_eye, views[v].tangent_map, views[v].frame_right.w, r, xy, depth))
          continue;
        if (!near_texel_centre(xy)) continue;
        uint bits = floatBitsToUint(depth);
        ivec3 texel = ivec3(ivec2(xy), first_layer + int(v - first_view));
        if (kReadFirst && MAP_LOAD(texel) <= bits) continue;
        MAP_MIN(texel, bits);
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
          if (kReadFirst && MAP_LOAD(texel) <= target.depth_bits) continue;
          MAP_MIN(texel, target.depth_bits);
        }
    }
  }
}
