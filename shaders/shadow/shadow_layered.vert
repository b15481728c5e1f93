#version 460
// Layered MVR: each mesh is drawn with one instance per view; the geometry
// shader sends instance v's triangles to layer v with view v's projection.
#extension GL_GOOGLE_include_directive : require
#include "shared/shadow_types.h"

layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_position;
layout(location = 0) out vec4 out_world;
layout(location = 1) flat out uint out_view;

void main() {
  out_world = draw.model * vec4(in_position, 1.0);
  out_view = uint(gl_InstanceIndex);
}
