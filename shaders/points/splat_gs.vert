#version 460
// Geometry-shader splat (the dissertation's method 10): one vertex per point
// of one level, drawn as a point list with the count vir_args.comp wrote
// (vkCmdDrawIndirect). The point goes to the geometry shader as its bits so
// that the position sum happens there, exactly as in vir_splat.comp.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(set = 0, binding = 2, std430) readonly buffer Points { uvec4 points[]; };
layout(push_constant, std430) uniform Push { SplatPush push; };

layout(location = 0) flat out uvec4 out_point;

void main() {
  out_point = points[gl_VertexIndex];
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);  // the geometry shader places the fragments
}
