#version 460
// PCSS (Fernando 2005; ../shared/reference/algorithms.md 5.2) from one map at
// the light's centre. With a perspective light view of width tanW per unit
// depth, a light of radius L, receiver depth z_r and near plane n:
//   blocker search radius (UV, on the near plane) = L (z_r - n) / (z_r n tanW), never below one texel
//   penumbra radius (UV, at the receiver)         = L (z_r - z_b) / (z_b z_r tanW)
// which are the sample's lightSizeUV formulas with lightSizeUV = L / (n tanW).
#extension GL_GOOGLE_include_directive : require
#include "resolve_common.glsl"

// Sample counts as specialization constants: fixed loop bounds let the
// compiler unroll both loops (on lavapipe the resolve takes about half the
// time it takes with counts read from a buffer).
layout(constant_id = 0) const uint kBlockerSamples = 16u;
layout(constant_id = 1) const uint kFilterSamples = 16u;

float view_depth(float ndc_depth, ShadowView view) {
  float n = view.range.x, f = view.range.y;
  return n * f / (f - ndc_depth * (f - n));
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, image_size()))) return;
  vec3 p, n;
  vec3 coords;
  ShadowView view = views[0];
  if (!receiver(px, p, n)) {
    imageStore(visibility, px, vec4(1.0));
    return;
  }
  // Before the view test: a receiver behind the light's plane is outside the
  // view, yet one that faces away from the light (the top of a box the light
  // is shut in) is dark, not lit.
  if (dot(n, relative_eye(view) - p) <= 0.0) {  // the light's centre is below the receiver's tangent plane
    imageStore(visibility, px, vec4(0.0));
    return;
  }
  if (!project(offset_receiver(p, n, view), view, coords)) {
    imageStore(visibility, px, vec4(1.0));
    return;
  }
  float reference = coords.z - u.bias.y;
  float z_r = view_depth(coords.z, view);
  float near_plane = view.range.x, width_per_depth = view.range.z, light_radius = u.pcss.z;
  float texel = 1.0 / u.counts.y;

  float search = max(light_radius * (z_r - near_plane) / (z_r * near_plane * width_per_depth), texel);
  float blockers = 0.0, blocker_depth = 0.0;
  for (uint i = 0u; i < kBlockerSamples; ++i) {
    float d = texture(shadow_depths, vec3(coords.xy + u.poisson[i].xy * search, 0.0)).r;
    if (d < reference) {
      blocker_depth += view_depth(d, view);
      blockers += 1.0;
    }
  }
  if (blockers == 0.0) {
    imageStore(visibility, px, vec4(1.0));
    return;
  }
  float z_b = blocker_depth / blockers;
  float radius = max(light_radius * (z_r - z_b) / (z_b * z_r * width_per_depth), 0.5 * texel);
  float lit = 0.0;
  for (uint i = 0u; i < kFilterSamples; ++i)
    lit += texture(shadow_maps, vec4(coords.xy + u.poisson[i].zw * radius, 0.0, reference));
  imageStore(visibility, px, vec4(lit / float(kFilterSamples)));
}
