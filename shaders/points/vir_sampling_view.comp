#version 460
// The sampling-rate visualization (the dissertation's Fig. 5.4): per texel of
// one view, the points VIR put there (vir_count.comp) against the texels the
// rasterizer covers (that view's MVR depth). Basic mode (1): black = one point
// (ideal), red = covered but no point (undersampled, a hole), cyan = more than
// one (oversampled), white = empty, yellow = points where the rasterizer sees
// nothing (fatter coverage at silhouettes). Extended mode (2): oversampling as
// a ramp from black (1) through blue, green and yellow to white (16 or more).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32ui) uniform readonly uimage2DArray counts;
layout(set = 0, binding = 1) uniform sampler2D coverage_depth;
layout(set = 0, binding = 2, rgba8) uniform writeonly image2D view;
layout(push_constant, std430) uniform Push { uint mode; };

vec3 ramp(float t) {  // 0..1: black, blue, green, yellow, white
  vec3 stops[5] = vec3[5](vec3(0.0), vec3(0.1, 0.2, 0.9), vec3(0.1, 0.8, 0.3), vec3(1.0, 0.9, 0.1), vec3(1.0));
  float x = clamp(t, 0.0, 1.0) * 4.0;
  int i = min(int(x), 3);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(view);
  if (any(greaterThanEqual(texel, size))) return;
  uint n = imageLoad(counts, ivec3(texel, 0)).r;
  bool covered = texelFetch(coverage_depth, texel, 0).r < 1.0;
  vec3 colour = vec3(1.0);
  if (covered && n == 0u) colour = vec3(0.9, 0.1, 0.1);
  else if (!covered && n > 0u) colour = vec3(1.0, 0.85, 0.2);
  else if (n == 1u) colour = vec3(0.0);
  else if (n > 1u) colour = mode == 2u ? ramp(log2(float(n)) / 4.0) : vec3(0.1, 0.85, 0.9);
  imageStore(view, texel, vec4(colour, 1.0));
}
