#version 460
// The raster generator's per-triangle setup: what vir_generate.comp does for
// one triangle (vir_triangle.glsl), except that the level-0 grid is not
// looped over here: the triangle drawn conservatively into pixels [0, nu + 1)
// x [0, nv + 1) of the G x G viewport lets the rasterizer enumerate the cells
// it touches, pixel (i, j) being sample (i, j) (vir_raster.frag). The grid must fit the
// viewport, so triangles wider than G samples are sampled coarser (counted
// as clamped).
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"

layout(constant_id = 0) const uint kGridSize = 16384u;  // G: the viewport's width and height
layout(constant_id = 1) const bool kHardwareConservative = false;  // the rasterizer overestimates

layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
layout(location = 0) in vec3 in_position[];

layout(location = 0) flat out vec3 out_p0;
layout(location = 1) flat out vec3 out_t;
layout(location = 2) flat out vec3 out_b;
layout(location = 3) flat out vec4 out_shape;  // xy: P1, zw: P2
layout(location = 4) flat out vec2 out_h0;     // level-0 spacing along t and b
layout(location = 5) flat out uvec2 out_bits;  // x: normal bits, y: grid levels

void main() {
  atomicAdd(counters[PENUMBRA_COUNTER_TRIANGLES], 1u);
  vec3 p[3] = vec3[3](in_position[0], in_position[1], in_position[2]);
  VirTriangle plane;
  if (!triangle_plane(p, plane, true)) return;
  bool clamped;
  VirTriangle tri = triangle_grid(plane, 16384.0, clamped);
  if (tri.grid_levels > 0u && max(tri.nu, tri.nv) >= kGridSize) {
    // Few samples fewer than G a side, so that ceil and the rounding up to
    // whole coarsest cells (at most 2^(levels-1) samples) still fit.
    bool again;
    tri = triangle_grid(plane, float(kGridSize - 1u - (1u << (PENUMBRA_MAX_POINT_LEVELS - 1))), again);
    clamped = true;
  }
  if (clamped) atomicAdd(counters[PENUMBRA_COUNTER_CLAMPED], 1u);
  triangle_centroids(p, tri);
  if (tri.grid_levels == 0u || max(tri.nu, tri.nv) >= kGridSize) return;

  // The triangle in the viewport's pixels: sample (i, j) is the centre of
  // pixel (i, j), and its cell is the pixel. Every cell the triangle touches
  // needs a fragment (the fragment shader's test then picks the samples, as
  // vir_generate.comp does): the rasterizer overestimates with
  // VK_EXT_conservative_rasterization; without it each edge moves out by half
  // a pixel along its normal (the pixel's support, |n.x| + |n.y| halves,
  // plus a little for rounding). Where that makes a long spike (a very acute
  // corner), the grid's whole quad is drawn instead.
  vec2 corner = min(vec2(0.0), min(tri.p1, tri.p2));
  vec2 v[3] = vec2[3]((-corner) / tri.h0 + 0.5, (tri.p1 - corner) / tri.h0 + 0.5, (tri.p2 - corner) / tri.h0 + 0.5);
  vec2 grid_end = vec2(float(tri.nu + 1u), float(tri.nv + 1u));
  bool quad = false;
  if (!kHardwareConservative) {
    vec2 normals[3];
    float offsets[3];
    for (int e = 0; e < 3; ++e) {
      vec2 d = v[(e + 1) % 3] - v[e];
      vec2 n = normalize(vec2(d.y, -d.x));  // outward: the triangle is counter-clockwise
      normals[e] = n;
      offsets[e] = dot(n, v[e]) + 0.5 * (abs(n.x) + abs(n.y)) + 1e-3;
    }
    for (int k = 0; k < 3; ++k) {  // vertex k joins edges k - 1 and k
      vec2 n1 = normals[(k + 2) % 3], n2 = normals[k];
      float c1 = offsets[(k + 2) % 3], c2 = offsets[k];
      float det = n1.x * n2.y - n1.y * n2.x;
      v[k] = vec2(c1 * n2.y - c2 * n1.y, n1.x * c2 - n2.x * c1) / det;
      quad = quad || !(all(greaterThanEqual(v[k], vec2(-1.0))) && all(lessThanEqual(v[k], grid_end + 1.0)));
    }
  }
  const vec2 quad_corners[4] = vec2[4](vec2(0.0), vec2(1.0, 0.0), vec2(0.0, 1.0), vec2(1.0));
  for (int k = 0; k < (quad ? 4 : 3); ++k) {
    out_p0 = tri.p0;
    out_t = tri.t;
    out_b = tri.b;
    out_shape = vec4(tri.p1, tri.p2);
    out_h0 = tri.h0;
    out_bits = uvec2(tri.normal_bits, tri.grid_levels);
    vec2 pixel = quad ? quad_corners[k] * grid_end : v[k];  // NDC -1 is pixel edge 0
    gl_Position = vec4(pixel / float(kGridSize) * 2.0 - 1.0, 0.0, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
