#version 460
// The raster generator's per-triangle setup: what vir_generate.comp does for
// one triangle (vir_triangle.glsl), except that the level-0 grid is not
// looped over here: a screen-aligned quad covering pixels [0, nu + 1) x
// [0, nv + 1) of the G x G viewport lets the rasterizer enumerate it, pixel
// (i, j) being sample (i, j) (vir_raster.frag). The grid must fit the
// viewport, so triangles wider than G samples are sampled coarser (counted
// as clamped).
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"

layout(constant_id = 0) const uint kGridSize = 16384u;  // G: the viewport's width and height

layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
layout(location = 0) in vec3 in_position[];

layout(location = 0) flat out vec3 out_p0;
layout(location = 1) flat out vec3 out_t;
layout(location = 2) flat out vec3 out_b;
layout(location = 3) flat out vec4 out_shape;  // x: p1x, yz: p2, w: h0
layout(location = 4) flat out uvec2 out_bits;  // x: normal bits, y: grid levels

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

  // Pixel edges at 0 and n + 1; NDC -1 is pixel edge 0.
  vec2 far_edge = vec2(float(tri.nu + 1u), float(tri.nv + 1u)) / float(kGridSize) * 2.0 - 1.0;
  for (int k = 0; k < 4; ++k) {
    out_p0 = tri.p0;
    out_t = tri.t;
    out_b = tri.b;
    out_shape = vec4(tri.p1x, tri.p2, tri.h0);
    out_bits = uvec2(tri.normal_bits, tri.grid_levels);
    gl_Position = vec4((k & 1) != 0 ? far_edge.x : -1.0, (k & 2) != 0 ? far_edge.y : -1.0, 0.0, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
