#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/shared_types.h"

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_world_normal;

void main() {
  precise vec4 world = draw.model * vec4(in_position, 1.0);  // as in depth.vert, bit for bit
  out_world_position = world.xyz;
  // The inverse transpose keeps normals perpendicular under non-uniform scale
  // (imported nodes may have any); per vertex, which is cheap beside shading.
  out_world_normal = transpose(inverse(mat3(draw.model))) * in_normal;
  precise vec4 clip = frame.camera_view_proj * world;
  gl_Position = clip;
}
