#version 460
// Debug view: one of the V rasterized depth maps (MVR, PCSS): near white, far
// grey, nothing drawn black.
#extension GL_GOOGLE_include_directive : require
#include "debug_view_common.glsl"
layout(set = 0, binding = 1) uniform sampler2DArray maps;

void main() {
  if (!inside_frame()) return;
  ivec2 texel;
  vec4 colour = kOutside;
  if (source_texel(texel)) {
    float depth = texelFetch(maps, ivec3(texel, push.layer.x), 0).r;
    colour = depth >= 1.0 ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(vec3(1.0 - 0.85 * linear_depth(depth)), 1.0);
  }
  imageStore(frame, ivec2(gl_GlobalInvocationID.xy), colour);
}
