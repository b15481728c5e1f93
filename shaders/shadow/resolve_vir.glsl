// VIR resolve: MVR's resolve (resolve_mvr.comp) over splatted maps. The maps
// hold depth as float bits in r32ui texels (+inf where no point landed, which
// is lit), so the 2x2 PCF is done by hand: one gather of four texels, each a
// binary test, weighted bilinearly like the hardware's comparison filter.
//
// Two shaders include this: resolve_vir.comp reads the points' maps alone,
// resolve_vir_raster.comp (PENUMBRA_RASTER_DEPTH) also the hybrid's raster
// depth maps (a define, not a constant: the other never names binding 5).
// Three forms, by specialization constant (render/area_shadows.h):
//   kTrace: the V tests at every kStride-th pixel in x and y (every pixel
//     at stride 1), into `visibility`;
//   kFill: one invocation per kStride x kStride cell of traced corners: each
//     other pixel of the cell takes the bilinear blend of the four corners
//     when the five lie on one plane and the four agree within
//     push.blend_spread; the rest are listed in `edges`;
//   kEdges: the listed pixels traced (an indirect dispatch of their count).
// The edges get a pass of their own because lavapipe runs both sides of a
// branch for a SIMD chunk of 8 invocations whenever any lane takes it: tracing
// them inside the fill made the fill cost two and a half times as much.
#define PENUMBRA_SPLATTED_MAPS
#define PENUMBRA_VISIBILITY_READ_WRITE
#include "resolve_common.glsl"

#define GROUP_INVOCATIONS uint(PENUMBRA_RESOLVE_GROUP_SIZE * PENUMBRA_RESOLVE_GROUP_SIZE)
#define FORM_TRACE 0u
#define FORM_FILL 1u
#define FORM_EDGES 2u
layout(constant_id = 0) const uint kForm = FORM_TRACE;
// Traced pixels are those whose x and y are multiples of it. A constant, so
// that the fill's loops over a cell unroll: a third of its cost on lavapipe.
layout(constant_id = 1) const int kStride = 2;
// x: workgroups of the kEdges dispatch (one per GROUP_INVOCATIONS pixels,
// at most 65535), y, z: 1, w: pixels listed.
layout(set = 0, binding = 6, std430) buffer EdgeCount { uvec4 edge_count; };
layout(set = 0, binding = 7, std430) buffer Edges { uint edges[]; };  // x | y << 16
layout(push_constant, std430) uniform Push {
  float blend_spread;   // the most the four corners may differ by to be blended
  float same_surface;   // relative tolerance of the one-plane test (fill_cell)
} push;

// What the per-view loop reads of `u`, read once per pixel: on lavapipe each
// read of a storage buffer is a loop over the SIMD lanes, and the compiler
// does not hoist them out of the loop (a fifth of the trace).
struct TraceConstants {
  vec4 bias;         // u.bias
  vec4 raster_rect;  // u.raster_rect
  int resolution;    // u.counts.y
};

TraceConstants trace_constants() { return TraceConstants(u.bias, u.raster_rect, int(u.counts.y)); }

float splatted_test(vec2 uv, int layer, float reference, TraceConstants c) {
  int resolution = c.resolution;
  if (c.bias.z < 0.5) {
    ivec3 texel = ivec3(clamp(ivec2(uv * float(resolution)), ivec2(0), ivec2(resolution - 1)), layer);
    float nearest = uintBitsToFloat(texelFetch(shadow_maps, texel, 0).r);
#ifdef PENUMBRA_RASTER_DEPTH
    if (all(greaterThanEqual(uv, c.raster_rect.xy)) && all(lessThanEqual(uv, c.raster_rect.zw)))
      nearest = min(nearest, texelFetch(shadow_depths, texel, 0).r);
#endif
    return reference <= nearest ? 1.0 : 0.0;
  }
  // One gather of the 2 x 2 texels (w: lower left, z: lower right, x: upper
  // left, y: upper right), clamped at the edges by the sampler: on lavapipe a
  // quarter of the cost of four fetches.
  vec2 weight = fract(uv * float(resolution) - 0.5);
  vec4 nearest = uintBitsToFloat(textureGather(shadow_maps, vec3(uv, float(layer)), 0));
#ifdef PENUMBRA_RASTER_DEPTH
  // The hybrid's raster meshes in a depth map of their own (D32, bound as
  // shadow_depths; VirSettings::raster_depth_maps): the nearer of the two
  // maps' depths, as if both had been drawn into one. Only where a raster
  // mesh may be: the second gather nearly doubles the resolve, and the
  // demo's raster meshes (its characters) cover a corner of the maps.
  if (all(greaterThanEqual(uv, c.raster_rect.xy)) && all(lessThanEqual(uv, c.raster_rect.zw)))
    nearest = min(nearest, textureGather(shadow_depths, vec3(uv, float(layer)), 0));
#endif
  vec4 lit = vec4(lessThanEqual(vec4(reference), nearest));
  return mix(mix(lit.w, lit.z, weight.x), mix(lit.x, lit.y, weight.x), weight.y);
}

// The fraction of the V samples that see receiver p (normal n), both
// camera-relative. Worked in the light frame every view shares (ShadowView's
// factored projection, as the splat writes the maps): p and n are turned into
// it once, and each view then costs a subtraction, a division and a few
// multiply-adds instead of a 4x4 product; on lavapipe that took a third off
// the resolve.
float vir_visibility(vec3 p, vec3 n) {
  vec3 right = views[0].frame_right.xyz, up = views[0].frame_up.xyz, axis = views[0].axis.xyz;
  vec3 frame_p = vec3(dot(p, right), dot(p, up), dot(p, axis));
  vec3 frame_n = vec3(dot(n, right), dot(n, up), dot(n, axis));
  uint count = uint(u.counts.x);
  const TraceConstants c = trace_constants();
  float lit = 0.0;
  for (uint v = 0u; v < count; ++v) {
    vec4 eye = views[v].frame_eye;  // w: f / (f - n)
    vec3 d = frame_p - eye.xyz;     // from the sample to the receiver; z is the view depth
    if (dot(frame_n, d) >= 0.0) continue;  // the sample is below the receiver's tangent plane
    float texel = views[v].eye.w;   // world size of a texel per unit depth
    float near = views[v].range.x;
    // Normal offset: bias.x texels of this view at the receiver's depth.
    vec3 q = d + frame_n * (c.bias.x * texel * max(d.z, near));
    // Slope-scaled bias on the receiver's side: splatted depth is exact at
    // each point but constant over the texel it lands in, so a surface the
    // sample sees at angle theta is off by up to a texel times tan(theta);
    // the receiver moves that far towards the sample (bias.w texels).
    vec3 to_eye = q * (-1.0 / length(q));
    float cos_theta = clamp(dot(frame_n, to_eye), 0.05, 1.0);
    float tan_theta = min(sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 10.0);
    q += to_eye * (c.bias.w * texel * max(q.z, near) * tan_theta);
    // The view's projection (project_to_view in splat_common.glsl); outside
    // the view nothing it saw can shadow q.
    vec4 map = views[v].tangent_map;
    float inverse_depth = 1.0 / q.z;
    vec2 uv = vec2(q.x * inverse_depth * map.x + map.y, q.y * inverse_depth * map.z + map.w);
    float depth = eye.w - views[v].frame_right.w * inverse_depth;
    if (!(q.z > 0.0 && uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0 && depth <= 1.0)) {
      lit += 1.0;
      continue;
    }
    lit += splatted_test(uv, int(v), depth - c.bias.y, c);
  }
  return lit / float(count);
}

float traced_visibility(ivec2 px) {
  vec3 p, n;
  return receiver(px, p, n) ? vir_visibility(p, n) : 1.0;
}

// 1 / (view depth) of pixel px at NDC depth `depth`, up to a constant: the w
// row of the inverse view-projection alone. It is affine in the pixel
// position across any plane, so the blend of four pixels' values predicts a
// fifth pixel's exactly when all five lie on one plane.
// The row is passed in (w_row() once per cell): on lavapipe each read of a
// storage buffer is a loop over the SIMD lanes.
vec4 w_row() {
  mat4 m = camera_relative_inverse();
  vec2 size = vec2(image_size());
  // ndc = (px + 0.5) / size * 2 - 1, folded into the row: w = row . (px, depth, 1).
  vec2 per_px = vec2(m[0][3], m[1][3]) * 2.0 / size;
  return vec4(per_px, m[2][3], m[3][3] - m[0][3] - m[1][3] + dot(per_px, vec2(0.5)));
}
float inverse_view_depth(vec4 row, ivec2 px, float depth) { return dot(row, vec4(vec2(px), depth, 1.0)); }

void list_edge(ivec2 px) {
  uint slot = atomicAdd(edge_count.w, 1u);
  edges[slot] = uint(px.x) | (uint(px.y) << 16);
  // The workgroup count grows only at each GROUP_INVOCATIONS-th slot.
  if (slot % GROUP_INVOCATIONS == 0u)
    atomicMax(edge_count.x, min(slot / GROUP_INVOCATIONS + 1u, 65535u));  // the least maxComputeWorkGroupCount
}

// The cell whose first corner is traced pixel cell * kStride: its other
// pixels blended or listed. A corner that is sky or beyond the image lists
// every receiver of the cell. (Blending only the corners on a pixel's own
// surface where the five are not on one plane halved the edges at stride 4
// but put 20 times as many pixels more than 0.2 off: the contact shadows.)
void fill_cell(ivec2 cell) {
  const int s = kStride;
  ivec2 size = image_size();
  bool corners = all(lessThan((cell + 1) * s, size));
  vec4 values = vec4(0.0), inverse_depths = vec4(0.0);
  const vec4 row = w_row();
  for (int i = 0; i < 4 && corners; ++i) {
    ivec2 corner = (cell + ivec2(i & 1, i >> 1)) * s;
    float depth = texelFetch(camera_depth, corner, 0).r;
    corners = depth < 1.0;
    inverse_depths[i] = inverse_view_depth(row, corner, depth);
    values[i] = imageLoad(visibility, corner).r;
  }
  float spread = max(max(values.x, values.y), max(values.z, values.w)) - min(min(values.x, values.y), min(values.z, values.w));
  bool agree = corners && spread <= push.blend_spread;
  for (int y = 0; y < s; ++y)
    for (int x = 0; x < s; ++x) {
      ivec2 px = cell * s + ivec2(x, y);
      if ((x == 0 && y == 0) || any(greaterThanEqual(px, size))) continue;
      float depth = texelFetch(camera_depth, px, 0).r;
      if (depth >= 1.0) {
        imageStore(visibility, px, vec4(1.0));  // sky
        continue;
      }
      vec2 f = vec2(x, y) / float(s);
      vec4 weights = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
      float own = inverse_view_depth(row, px, depth);
      if (agree && abs(dot(weights, inverse_depths) - own) <= push.same_surface * abs(own))
        imageStore(visibility, px, vec4(dot(weights, values)));
      else
        list_edge(px);
    }
}

void main() {
  if (kForm == FORM_FILL) {
    ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
    if (all(lessThan(cell * kStride, image_size()))) fill_cell(cell);
    return;
  }
  if (kForm == FORM_EDGES) {
    // Which invocation traces which pixel depends on the race for list
    // slots, but each pixel's value does not: the image is the same every run.
    uint count = edge_count.w, step = gl_NumWorkGroups.x * GROUP_INVOCATIONS;
    for (uint i = gl_WorkGroupID.x * GROUP_INVOCATIONS + gl_LocalInvocationIndex; i < count; i += step) {
      ivec2 px = ivec2(edges[i] & 0xFFFFu, edges[i] >> 16);
      imageStore(visibility, px, vec4(traced_visibility(px)));
    }
    return;
  }
  ivec2 px = ivec2(gl_GlobalInvocationID.xy) * kStride;
  if (gl_GlobalInvocationID.xy == uvec2(0u) && kStride > 1) edge_count = uvec4(0u, 1u, 1u, 0u);
  if (any(greaterThanEqual(px, image_size()))) return;
  imageStore(visibility, px, vec4(traced_visibility(px)));
}
