// Where a point lands in one view, shared by the compute splat and the
// geometry-shader splat so that both write the same texels.

// Unit octahedral normal of pack_normal (vir_common.glsl).
vec3 unpack_normal(uint bits) {
  vec2 o = vec2(float(bits & 127u), float((bits >> 7) & 127u)) / 127.0 * 2.0 - 1.0;
  vec3 n = vec3(o, 1.0 - abs(o.x) - abs(o.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return normalize(n);
}

// A texel is the rasterizer's when its centre lies on the surface. Points are
// at most 1/density texels apart in any view, so a surface covering a texel
// centre has a point within sqrt(1/2)/density texels of it: points farther
// from every texel centre than that add coverage the rasterizer would not
// (shadows a texel fatter at silhouettes) and are left out of that view.
bool near_texel_centre(vec2 xy) {
  vec2 d = fract(xy) - 0.5;
  return dot(d, d) * push.offset.w * push.offset.w <= 0.5;
}

struct SplatTarget {
  ivec2 corner;     // first texel of the block
  int size;         // k: the block is k x k texels
  int resolution;
  uint depth_bits;
};

// Texels per world unit the view has at p on a surface with normal n: the
// largest stretch of the plane-to-image map (plane_stretch in vir_common)
// over the view's texel at unit depth.
float texels_per_unit(vec3 p, vec3 n, ShadowView view, float depth) {
  vec3 f = view.axis.xyz;
  vec3 e1 = normalize(abs(f.x) < 0.9 ? cross(f, vec3(1.0, 0.0, 0.0)) : cross(f, vec3(0.0, 1.0, 0.0)));
  vec3 e2 = cross(f, e1);
  vec3 t = normalize(abs(n.x) < 0.9 ? cross(n, vec3(1.0, 0.0, 0.0)) : cross(n, vec3(0.0, 1.0, 0.0)));
  vec3 b = cross(n, t);
  vec3 d = p - view.eye.xyz;
  vec2 q = vec2(dot(d, e1), dot(d, e2)) / depth;
  vec2 m1 = vec2(dot(t, e1), dot(t, e2)) - q * dot(t, f);
  vec2 m2 = vec2(dot(b, e1), dot(b, e2)) - q * dot(b, f);
  float trace = dot(m1, m1) + dot(m2, m2);
  float det = m1.x * m2.y - m1.y * m2.x;
  float stretch = sqrt(0.5 * (trace + sqrt(max(trace * trace - 4.0 * det * det, 0.0))));
  float texel = min(view.range.z, view.range.w) / float(push.views.z);  // world size per unit depth
  return stretch / (depth * texel);
}

// A camera-relative position in the light frame every view of the light
// shares (ShadowView's factored projection).
vec3 to_light_frame(vec3 p, vec3 right, vec3 up, vec3 axis) {
  return vec3(dot(p, right), dot(p, up), dot(p, axis));
}

// The texel position xy (in [0, r)^2) and NDC depth of the point whose light
// frame position is q, in the view whose factored projection is eye, map and
// depth_offset (ShadowView's frame_eye, tangent_map and frame_right.w): what
// view_proj gives, with a third of its arithmetic. False outside the view;
// written so that a NaN anywhere fails.
bool project_to_view(vec3 q, vec4 eye, vec4 map, float depth_offset, float r, out vec2 xy, out float depth) {
  vec3 e = q - eye.xyz;
  float inverse_depth = 1.0 / e.z;
  xy = vec2(e.x * inverse_depth * map.x + map.y, e.y * inverse_depth * map.z + map.w) * r;
  depth = eye.w - depth_offset * inverse_depth;
  return e.z > 0.0 && xy.x >= 0.0 && xy.x < r && xy.y >= 0.0 && xy.y < r && depth >= 0.0 && depth <= 1.0;
}

// False when p falls outside the view.
bool splat_target(vec3 p, uint packed, ShadowView view, bool footprints, out SplatTarget target) {
  target.resolution = int(push.views.z);
  target.size = 1;
  target.corner = ivec2(0);
  target.depth_bits = 0u;
  float r = float(push.views.z);
  vec2 xy;
  float ndc_depth;
  vec3 q = to_light_frame(p, view.frame_right.xyz, view.frame_up.xyz, view.axis.xyz);
  if (!project_to_view(q, view.frame_eye, view.tangent_map, view.frame_right.w, r, xy, ndc_depth)) return false;
  target.depth_bits = floatBitsToUint(ndc_depth);
  target.corner = ivec2(xy);
  if (!footprints && !near_texel_centre(xy)) return false;
  if (footprints) {
    float spacing = unpackHalf2x16(packed & 0xFFFFu).x;
    float depth = dot(p - view.eye.xyz, view.axis.xyz);
    float texels = spacing * texels_per_unit(p, unpack_normal((packed >> 16) & 0x3FFFu), view, depth);
    // Points are dense enough when their spacing is at most 1/density of a
    // texel; a wider spacing is made up by a wider block.
    int k = int(ceil(texels * push.offset.w - 1e-3));
    if (k > 1) {
      target.size = min(k, 4);
      target.corner = ivec2(floor(xy - 0.5 * float(target.size - 1)));
    }
  }
  return true;
}
