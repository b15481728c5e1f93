#version 460
// VIR's hybrid: the meshes the cost model rasterizes (points/raster_or_points.h)
// go into the same V maps the points splat into. Instance v draws into view v.
#extension GL_GOOGLE_include_directive : require
#include "shared/shadow_types.h"

layout(set = 0, binding = 2, std430) readonly buffer Views { ShadowView views[]; };
layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_position;
layout(location = 0) flat out uint out_view;

void main() {
  out_view = uint(gl_InstanceIndex);
  gl_Position = views[gl_InstanceIndex].view_proj * (draw.model * vec4(in_position, 1.0));
}
