#version 460
// VIR resolve: MVR's resolve (resolve_mvr.comp) over splatted maps. The maps
// hold depth as float bits in r32ui texels (+inf where no point landed, which
// is lit), so the 2x2 PCF is done by hand: four texel fetches, each a binary
// test, weighted bilinearly like the hardware's comparison filter.
#define PENUMBRA_SPLATTED_MAPS
#extension GL_GOOGLE_include_directive : require
#include "resolve_common.glsl"

float splatted_depth(ivec2 texel, int layer, int resolution) {
  texel = clamp(texel, ivec2(0), ivec2(resolution - 1));
  return uintBitsToFloat(texelFetch(shadow_maps, ivec3(texel, layer), 0).r);
}

float splatted_test(vec2 uv, int layer, float reference) {
  int resolution = int(u.counts.y);
  if (u.bias.z < 0.5) return reference <= splatted_depth(ivec2(uv * float(resolution)), layer, resolution) ? 1.0 : 0.0;
  // One gather of the 2 x 2 texels (w: lower left, z: lower right, x: upper
  // left, y: upper right), clamped at the edges by the sampler: on lavapipe a
  // quarter of the cost of four fetches.
  vec2 weight = fract(uv * float(resolution) - 0.5);
  uvec4 texels = textureGather(shadow_maps, vec3(uv, float(layer)), 0);
  vec4 lit = vec4(lessThanEqual(vec4(reference), uintBitsToFloat(texels)));
  return mix(mix(lit.w, lit.z, weight.x), mix(lit.x, lit.y, weight.x), weight.y);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, image_size()))) return;
  vec3 p, n;
  if (!receiver(px, p, n)) {
    imageStore(visibility, px, vec4(1.0));
    return;
  }
  uint count = uint(u.counts.x);
  float lit = 0.0;
  for (uint v = 0u; v < count; ++v) {
    if (dot(n, relative_eye(views[v]) - p) <= 0.0) continue;  // below the receiver's tangent plane
    // Slope-scaled bias on the receiver's side: splatted depth is exact at
    // each point but constant over the texel it lands in, so a surface the
    // sample sees at angle theta is off by up to a texel times tan(theta);
    // the receiver moves that far towards the sample (bias.w texels).
    vec3 q = offset_receiver(p, n, views[v]);
    vec3 to_eye = relative_eye(views[v]) - q;
    float distance_to_eye = length(to_eye);
    float cos_theta = clamp(dot(n, to_eye) / distance_to_eye, 0.05, 1.0);
    float tan_theta = min(sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 10.0);
    float depth = max(dot(q - relative_eye(views[v]), views[v].axis.xyz), views[v].range.x);
    q += to_eye / distance_to_eye * (u.bias.w * views[v].eye.w * depth * tan_theta);
    vec3 coords;
    if (!project(q, views[v], coords)) {
      lit += 1.0;
      continue;
    }
    lit += splatted_test(coords.xy, int(v), coords.z - u.bias.y);
  }
  imageStore(visibility, px, vec4(lit / float(count)));
}
