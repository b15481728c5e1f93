#version 460
// Debug view: the area light's visibility buffer (0 black, 1 white), the frame's own size.
#extension GL_GOOGLE_include_directive : require
#include "debug_view_common.glsl"
layout(set = 0, binding = 1) uniform sampler2D visibility;

void main() {
  if (!inside_frame()) return;
  ivec2 texel;
  vec4 colour = kOutside;
  if (source_texel(texel)) colour = vec4(vec3(texelFetch(visibility, texel, 0).r), 1.0);
  imageStore(frame, ivec2(gl_GlobalInvocationID.xy), colour);
}
