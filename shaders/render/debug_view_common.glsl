// The debug views' shared part: the output, the push constants and where a
// square source image sits in the frame (centred, as large as fits, the rest
// dark grey), so a V x R x R map or the R x R sampling view keeps its aspect.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D frame;
layout(push_constant, std430) uniform Push {
  ivec4 sizes;  // xy: the frame, zw: the source
  ivec4 layer;  // x: the layer of an array source, y: 1 for the point-cloud colouring
  vec4 planes;  // x: near, y: far plane of that layer's view (depth maps)
} push;

// NDC depth (Vulkan, [0, 1], glm::frustumRH_ZO) as 0 at the near plane to 1
// at the far one, linear in view depth: raw NDC crowds everything near 1.
float linear_depth(float ndc) {
  float n = push.planes.x, f = push.planes.y;
  float z = n / max(1.0 - ndc * (f - n) / f, 1e-6);
  return clamp((z - n) / (f - n), 0.0, 1.0);
}

// The source texel under this frame pixel, or false outside the fitted square.
bool source_texel(out ivec2 texel) {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  vec2 frame = vec2(push.sizes.xy), source = vec2(push.sizes.zw);
  float scale = min(frame.x / source.x, frame.y / source.y);
  vec2 corner = 0.5 * (frame - source * scale);
  vec2 at = (vec2(pixel) + 0.5 - corner) / scale;
  texel = ivec2(floor(at));
  return all(greaterThanEqual(at, vec2(0.0))) && all(lessThan(at, source));
}

bool inside_frame() { return all(lessThan(ivec2(gl_GlobalInvocationID.xy), push.sizes.xy)); }

const vec4 kOutside = vec4(0.12, 0.12, 0.12, 1.0);
