#version 460
// Depth-only pass, used for the camera depth prepass and the hard shadow map:
// draw_params.x picks the view-projection from the frame uniforms.
#extension GL_GOOGLE_include_directive : require
#include "shared/shared_types.h"

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_position;

void main() {
  mat4 view_proj = draw.draw_params.x != 0u ? frame.light_view_proj : frame.camera_view_proj;
  // Bit-identical to shade.vert (the shading pass tests against this depth):
  // the same expression, and `precise` forbids either from fusing differently.
  precise vec4 world = draw.model * vec4(in_position, 1.0);
  precise vec4 clip = view_proj * world;
  gl_Position = clip;
}
