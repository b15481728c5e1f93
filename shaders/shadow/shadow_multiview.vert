#version 460
// Multiview MVR: one render pass writes every layer at once; the driver runs
// this shader once per view (gl_ViewIndex), up to maxMultiviewViewCount views.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "shared/shadow_types.h"

layout(set = 0, binding = 2, std430) readonly buffer Views { ShadowView views[]; };
layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_position;

void main() {
  gl_Position = views[gl_ViewIndex].view_proj * (draw.model * vec4(in_position, 1.0));
}
