#version 460
// Debug view: an RGBA8 image as it is (VIR's sampling-rate view of view 0).
#extension GL_GOOGLE_include_directive : require
#include "debug_view_common.glsl"
layout(set = 0, binding = 1) uniform sampler2D source;

void main() {
  if (!inside_frame()) return;
  ivec2 texel;
  vec4 colour = kOutside;
  if (source_texel(texel)) colour = vec4(texelFetch(source, texel, 0).rgb, 1.0);
  imageStore(frame, ivec2(gl_GlobalInvocationID.xy), colour);
}
