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
  vec2 position = uv * float(resolution) - 0.5;
  ivec2 base = ivec2(floor(position));
  if (u.bias.z < 0.5) return reference <= splatted_depth(ivec2(uv * float(resolution)), layer, resolution) ? 1.0 : 0.0;
  vec2 weight = position - vec2(base);
  float t00 = reference <= splatted_depth(base, layer, resolution) ? 1.0 : 0.0;
  float t10 = reference <= splatted_depth(base + ivec2(1, 0), layer, resolution) ? 1.0 : 0.0;
  float t01 = reference <= splatted_depth(base + ivec2(0, 1), layer, resolution) ? 1.0 : 0.0;
  float t11 = reference <= splatted_depth(base + ivec2(1, 1), layer, resolution) ? 1.0 : 0.0;
  return mix(mix(t00, t10, weight.x), mix(t01, t11, weight.x), weight.y);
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
    vec3 coords;
    if (!project(offset_receiver(p, n, views[v]), views[v], coords)) {
      lit += 1.0;
      continue;
    }
    lit += splatted_test(coords.xy, int(v), coords.z - u.bias.y);
  }
  imageStore(visibility, px, vec4(lit / float(count)));
}
