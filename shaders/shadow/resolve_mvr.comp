#version 460
// MVR resolve: visibility(p) = mean over the V light-sample views of the
// shadow test (bilinear PCF per map when the sampler filters linearly).
#extension GL_GOOGLE_include_directive : require
#include "resolve_common.glsl"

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
    // A sample below the receiver's tangent plane is hidden by the receiver
    // itself (as the ray-traced reference sees it); depth bias would let it
    // through on surfaces the light grazes.
    if (dot(n, relative_eye(views[v]) - p) <= 0.0) continue;
    vec3 coords;
    if (!project(offset_receiver(p, n, views[v]), views[v], coords)) {
      lit += 1.0;
      continue;
    }
    lit += texture(shadow_maps, vec4(coords.xy, float(v), coords.z - u.bias.y));
  }
  imageStore(visibility, px, vec4(lit / float(count)));
}
