#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/shadow_types.h"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(set = 0, binding = 2, std430) readonly buffer Views { ShadowView views[]; };

layout(location = 0) in vec4 in_world[];
layout(location = 1) flat in uint in_view[];

void main() {
  uint view = in_view[0];
  for (int i = 0; i < 3; ++i) {
    gl_Position = views[view].view_proj * in_world[i];
    gl_Layer = int(view);
    EmitVertex();
  }
  EndPrimitive();
}
