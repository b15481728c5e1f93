#version 460
// Debug view: one of VIR's V splatted maps (depth as float bits in r32ui).
// With `push.layer.y` = 1 it is the point cloud as the splat wrote it: every
// written texel is where a point landed, coloured by depth on black, so
// holes and the points' density show; 0 shows depth as the rasterized maps.
#extension GL_GOOGLE_include_directive : require
#include "debug_view_common.glsl"
layout(set = 0, binding = 1) uniform usampler2DArray maps;

void main() {
  if (!inside_frame()) return;
  ivec2 texel;
  vec4 colour = kOutside;
  if (source_texel(texel)) {
    float depth = uintBitsToFloat(texelFetch(maps, ivec3(texel, push.layer.x), 0).r);
    bool written = depth <= 1.0;  // cleared to +inf
    if (push.layer.y == 1) {
      vec3 near = vec3(1.0, 0.85, 0.3), far = vec3(0.2, 0.4, 1.0);
      colour = written ? vec4(mix(near, far, linear_depth(depth)), 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
    } else {
      colour = written ? vec4(vec3(1.0 - 0.85 * linear_depth(depth)), 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
    }
  }
  imageStore(frame, ivec2(gl_GlobalInvocationID.xy), colour);
}
