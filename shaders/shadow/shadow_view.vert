#version 460
// One light-sample view of MVR: the depth-only pass draws every mesh once per
// view; draw_params.y names the view in the storage buffer.
#extension GL_GOOGLE_include_directive : require
#include "shared/shadow_types.h"

layout(set = 0, binding = 2, std430) readonly buffer Views { ShadowView views[]; };
layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_position;

void main() {
  uint view = draw.draw_params.y;
  gl_Position = views[view].view_proj * (draw.model * vec4(in_position, 1.0));
}
