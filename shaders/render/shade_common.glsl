// Lambert shading with an optional hard shadow-map test (3x3 PCF). Included by
// shade_shadowed.frag (SHADOWS 1) and shade_unshadowed.frag (SHADOWS 0): two
// pipelines rather than a branch, so the unshadowed one does not reference the
// shadow map at all and the frame graph can cull the shadow pass.
#extension GL_GOOGLE_include_directive : require
#include "shared/shared_types.h"

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
#if SHADOWS
layout(set = 0, binding = 1) uniform sampler2DShadow shadow_map;
#endif
#ifndef VISIBILITY_IMAGE
#define VISIBILITY_IMAGE 0
#endif
#if VISIBILITY_IMAGE
layout(set = 0, binding = 3) uniform sampler2D visibility_image;  // one texel per pixel
#endif
layout(push_constant, std430) uniform Push { DrawPushConstants draw; };

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 0) out vec4 out_color;

float shadow_visibility(vec3 world_position, vec3 normal) {
#if VISIBILITY_IMAGE
  return texelFetch(visibility_image, ivec2(gl_FragCoord.xy), 0).r;
#elif SHADOWS
  // Normal offset: move the lookup point off the surface to avoid acne.
  vec3 offset_position = world_position + normal * frame.shadow_params.z;
  vec4 clip = frame.light_view_proj * vec4(offset_position, 1.0);
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
  float reference = ndc.z - frame.shadow_params.y;
  float texel = frame.shadow_params.x;
  float lit = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) lit += texture(shadow_map, vec3(uv + vec2(x, y) * texel, reference));
  return lit / 9.0;
#else
  return 1.0;
#endif
}

void main() {
  vec3 normal = normalize(in_world_normal);
  // Shade the side the camera sees: thin occluders (a fence, a blade) are
  // single sheets drawn without culling, and glTF double-sided materials ask
  // for exactly this.
  if (dot(normal, frame.camera_position.xyz - in_world_position) < 0.0) normal = -normal;
  // w = 1: an area light at that position (shaded towards its centre); w = 0: a direction.
  vec3 to_light = frame.light_direction.w > 0.5 ? normalize(frame.light_direction.xyz - in_world_position)
                                                : normalize(frame.light_direction.xyz);
  float lambert = max(dot(normal, to_light), 0.0);
  float visibility = shadow_visibility(in_world_position, normal);
  float ambient = frame.light_color.a;
  vec3 color = draw.base_color.rgb * (ambient + (1.0 - ambient) * frame.light_color.rgb * lambert * visibility);
  out_color = vec4(color, 1.0);
}
