#version 460
// VIR point generation, graphics form (the dissertation's raster generator):
// vertex pulling from the scene's storage buffers, as vir_generate.comp reads
// them, so both forms see the same positions. No vertex input; one
// non-indexed vkCmdDraw(index count) per draw.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(set = 0, binding = 7, std430) readonly buffer Vertices { float vertices[]; };
layout(set = 0, binding = 8, std430) readonly buffer Indices { uint indices[]; };
layout(push_constant, std430) uniform Push { VirDrawPush draw; };

layout(location = 0) out vec3 out_position;  // relative to the set's origin

void main() {
  uint index = indices[draw.range.x + uint(gl_VertexIndex)];
  uint base = (draw.range.z + index) * (PENUMBRA_VERTEX_STRIDE / 4u);
  out_position = (draw.model * vec4(vertices[base], vertices[base + 1u], vertices[base + 2u], 1.0)).xyz;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);  // the geometry shader places the quad
}
