// Shared by the VIR point passes (vir_generate, vir_tiles, vir_cull, vir_args):
// the bindings of one point set, the sampling rate, the per-sample test and
// the appends. docs/ARCHITECTURE.md, "VIR points", explains the design.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(set = 0, binding = 0, std430) readonly buffer Params { VirParams params; };
layout(set = 0, binding = 1, std430) buffer Counters { uint counters[]; };
// One binding per LoD level, each a range of the set's point buffer, so that
// every level may fill maxStorageBufferRange. xyz: position bits (relative
// to the set's origin), w: pack_point. Levels past `levels` alias level 0's
// range and are never written.
layout(set = 0, binding = 2, std430) writeonly buffer Points0 { uvec4 points0[]; };
layout(set = 0, binding = 9, std430) writeonly buffer Points1 { uvec4 points1[]; };
layout(set = 0, binding = 10, std430) writeonly buffer Points2 { uvec4 points2[]; };
layout(set = 0, binding = 11, std430) writeonly buffer Points3 { uvec4 points3[]; };
layout(set = 0, binding = 3, std430) buffer Candidates { uvec4 candidates[]; };
// Four uvec4 per big triangle, as bits: (p0, h0), (t, nu), (b, nv), (P1.x,
// P2.x, P2.y, normal bits | grid levels << 16). Bits, not floats: an integer
// in a float's bits is a denormal, which a driver may flush to zero.
layout(set = 0, binding = 4, std430) buffer Records { uvec4 records[]; };
layout(set = 0, binding = 5, std430) buffer Tiles { uvec2 tiles[]; };
// Spatial-coherence hash: [0, T) cell keys, [T, 2T) the smallest candidate key per cell.
layout(set = 0, binding = 6, std430) buffer Hash { uint hash_table[]; };

uint level_count() { return uint(params.sampling.z); }
uint point_capacity() { return uint(params.capacity.x); }
uint candidate_capacity() { return uint(params.capacity.y); }

// Octahedral unit vector in 7 + 7 bits (the splat needs the normal only to
// size a footprint, so a few degrees do not matter).
uint pack_normal(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 o = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  uvec2 q = uvec2(clamp(round((o * 0.5 + 0.5) * 127.0), 0.0, 127.0));
  return q.x | (q.y << 7);
}

// w of a point: bits 0-15 the sample spacing (half float, world units),
// 16-29 the normal, 30-31 the level (candidates only).
uint pack_point(float spacing, uint normal_bits, uint level) {
  return (packHalf2x16(vec2(spacing, 0.0)) & 0xFFFFu) | (normal_bits << 16) | (level << 30);
}

void append_point(uint level, vec3 p, uint packed) {
  uint index = atomicAdd(counters[PENUMBRA_COUNTER_APPENDED + level], 1u);
  if (index >= point_capacity()) return;  // counted: the overflow is reported
  uvec4 point = uvec4(floatBitsToUint(p), packed);
  // A branch, not an array of bindings: level need not be uniform.
  if (level == 0u) points0[index] = point;
  else if (level == 1u) points1[index] = point;
  else if (level == 2u) points2[index] = point;
  else points3[index] = point;
}

void append_candidate(uint level, vec3 p, uint packed) {
  uint index = atomicAdd(counters[PENUMBRA_COUNTER_CANDIDATES], 1u);
  if (index < candidate_capacity()) candidates[index] = uvec4(floatBitsToUint(p), packed | (level << 30));
}

// Largest singular value of the map from the triangle's plane (unit basis t,
// b) to a view's image plane at unit depth, for a point whose image-plane
// tangent (offset over depth) is q: each in-plane direction d moves the image
// by (d.right, d.up) - q (d.f) per unit of view depth.
float plane_stretch(vec3 t, vec3 b, vec2 q) {
  vec3 r = params.view_right.xyz, u = params.view_up.xyz, f = params.light_normal.xyz;
  vec2 m1 = vec2(dot(t, r), dot(t, u)) - q * dot(t, f);
  vec2 m2 = vec2(dot(b, r), dot(b, u)) - q * dot(b, f);
  float trace = dot(m1, m1) + dot(m2, m2);
  float det = m1.x * m2.y - m1.y * m2.x;
  return sqrt(0.5 * (trace + sqrt(max(trace * trace - 4.0 * det * det, 0.0))));
}

// The worst stretch over a convex polygon (the visible part of a triangle,
// see visible_polygon) and every view centre on the light: the stretch is
// convex in q, and for each view centre q maps the polygon to a polygon, so
// the maximum is at a vertex-corner pair (exact). No view sees past the
// union of the views' tangent ranges, and the stretch over that box peaks at
// its corners, so the smaller of the two bounds holds. Rate mode 1
// evaluates the light's centre only and leaves the rest to the splat's
// perspective footprint.
float worst_stretch(vec3 poly[PENUMBRA_VISIBLE_VERTICES], uint count, vec3 t, vec3 b) {
  vec3 c = params.light_center.xyz;
  bool centre_only = params.sampling.w > 0.5;
  float hull = 0.0;
  for (uint i = 0u; i < count; ++i) {
    vec3 d = poly[i] - c;
    float z = dot(d, params.light_normal.xyz);  // >= near: the polygon is clipped there
    vec2 x = vec2(dot(d, params.view_right.xyz), dot(d, params.view_up.xyz));
    if (centre_only) {
      hull = max(hull, plane_stretch(t, b, x / z));
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      vec2 corner = vec2(params.corners_x[k], params.corners_y[k]);
      hull = max(hull, plane_stretch(t, b, (x - corner) / z));
    }
  }
  vec4 box = params.tangents;
  float frustum = max(max(plane_stretch(t, b, box.xy), plane_stretch(t, b, box.zw)),
                      max(plane_stretch(t, b, box.xw), plane_stretch(t, b, box.zy)));
  return min(hull, frustum);
}

// True when no view can see any part of the triangle: all three vertices lie
// beyond one side of the union of the views' frusta (each view looks from a
// point of the rectangle within its tangent range, so a visible point p at
// depth z has x - z tan_max <= the rectangle's largest x, and so on).
bool outside_every_view(vec3 p[3]) {
  vec3 c = params.light_center.xyz;
  vec4 box = params.tangents;
  vec2 corner_min = vec2(min(min(params.corners_x.x, params.corners_x.y), min(params.corners_x.z, params.corners_x.w)),
                         min(min(params.corners_y.x, params.corners_y.y), min(params.corners_y.z, params.corners_y.w)));
  vec2 corner_max = vec2(max(max(params.corners_x.x, params.corners_x.y), max(params.corners_x.z, params.corners_x.w)),
                         max(max(params.corners_y.x, params.corners_y.y), max(params.corners_y.z, params.corners_y.w)));
  bvec4 all_out = bvec4(true);
  for (int i = 0; i < 3; ++i) {
    vec3 d = p[i] - c;
    float z = dot(d, params.light_normal.xyz);
    vec2 x = vec2(dot(d, params.view_right.xyz), dot(d, params.view_up.xyz));
    bvec4 out_i = bvec4(x.x - z * box.z > corner_max.x, x.y - z * box.w > corner_max.y,
                        x.x - z * box.x < corner_min.x, x.y - z * box.y < corner_min.y);
    all_out = bvec4(all_out.x && out_i.x, all_out.y && out_i.y, all_out.z && out_i.z, all_out.w && out_i.w);
  }
  return any(all_out);
}

// Signed distances of a point to the five planes that bound what any view
// can see: the near plane and the four sides of the union of the views'
// frusta (as in outside_every_view). Inside where all are >= 0.
float visible_side(vec3 q, int plane) {
  vec3 d = q - params.light_center.xyz;
  float z = dot(d, params.light_normal.xyz);
  vec2 x = vec2(dot(d, params.view_right.xyz), dot(d, params.view_up.xyz));
  vec4 box = params.tangents;
  if (plane == 0) return z - params.light_center.w;
  if (plane == 1) return max(max(params.corners_x.x, params.corners_x.y), max(params.corners_x.z, params.corners_x.w)) + z * box.z - x.x;
  if (plane == 2) return x.x - min(min(params.corners_x.x, params.corners_x.y), min(params.corners_x.z, params.corners_x.w)) - z * box.x;
  if (plane == 3) return max(max(params.corners_y.x, params.corners_y.y), max(params.corners_y.z, params.corners_y.w)) + z * box.w - x.y;
  return x.y - min(min(params.corners_y.x, params.corners_y.y), min(params.corners_y.z, params.corners_y.w)) - z * box.y;
}

// The part of a triangle some view can see: the triangle clipped by the five
// planes of visible_side (Sutherland-Hodgman), as a convex polygon of up to
// 8 vertices; returns their count (0: nothing visible). A wall that runs up
// to the light's plane is then rated by the depth where the views start to
// see it, not by the near plane, which would ask for millions of points no
// view can see.
uint visible_polygon(vec3 p[3], out vec3 poly[PENUMBRA_VISIBLE_VERTICES]) {
  poly[0] = p[0];
  poly[1] = p[1];
  poly[2] = p[2];
  for (int i = 3; i < PENUMBRA_VISIBLE_VERTICES; ++i) poly[i] = vec3(0.0);
  uint count = 3u;
  for (int plane = 0; plane < 5; ++plane) {
    float sides[PENUMBRA_VISIBLE_VERTICES];
    bool all_in = true;
    for (uint i = 0u; i < count; ++i) {
      sides[i] = visible_side(poly[i], plane);
      all_in = all_in && sides[i] >= 0.0;
    }
    if (all_in) continue;  // the common case: nothing to clip
    vec3 clipped[PENUMBRA_VISIBLE_VERTICES];
    uint kept = 0u;
    for (uint i = 0u; i < count; ++i) {
      uint j = i + 1u == count ? 0u : i + 1u;
      bool in_i = sides[i] >= 0.0, in_j = sides[j] >= 0.0;
      if (in_i && kept < uint(PENUMBRA_VISIBLE_VERTICES)) clipped[kept++] = poly[i];
      if (in_i != in_j && kept < uint(PENUMBRA_VISIBLE_VERTICES)) {
        float a = sides[i] / (sides[i] - sides[j]);
        clipped[kept++] = mix(poly[i], poly[j], a);
      }
    }
    count = kept;
    for (uint i = 0u; i < count; ++i) poly[i] = clipped[i];
    if (count == 0u) return 0u;
  }
  return count;
}

// 2D closest point of triangle (0,0), (p1x,0), p2 to s (p2.y > 0).
vec2 closest_on_segment(vec2 s, vec2 a, vec2 b) {
  vec2 ab = b - a;
  float t = clamp(dot(s - a, ab) / max(dot(ab, ab), 1e-30), 0.0, 1.0);
  return a + t * ab;
}
bool inside_triangle(vec2 s, float p1x, vec2 p2) {
  // Edge functions of the counter-clockwise triangle.
  float e0 = s.y;                                                  // edge p0 -> p1
  float e1 = (p2.x - p1x) * (s.y) - (p2.y) * (s.x - p1x);          // p1 -> p2
  float e2 = (0.0 - p2.x) * (s.y - p2.y) - (0.0 - p2.y) * (s.x - p2.x);  // p2 -> p0
  return e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0;
}
vec2 closest_on_triangle(vec2 s, float p1x, vec2 p2) {
  vec2 a = closest_on_segment(s, vec2(0.0), vec2(p1x, 0.0));
  vec2 b = closest_on_segment(s, vec2(p1x, 0.0), p2);
  vec2 c = closest_on_segment(s, p2, vec2(0.0));
  vec2 best = a;
  if (dot(b - s, b - s) < dot(best - s, best - s)) best = b;
  if (dot(c - s, c - s) < dot(best - s, best - s)) best = c;
  return best;
}

// Sample (i, j) of a triangle's level-0 grid (spacing h0, origin (umin, 0) in
// the plane basis t, b at p0), at every level whose coarser grid holds it.
// Conservative rasterization, emulated: a sample counts when its cell (h_l
// wide, centred on it) overlaps the triangle, and the point is the sample
// clamped onto the triangle. Samples inside are the triangle's own; clamped
// ones duplicate the neighbour's edge and go to culling. Levels from
// grid_levels on see the triangle as sub-pixel and get its centroid instead.
void process_sample(vec3 p0, vec3 t, vec3 b, float p1x, vec2 p2, float h0, uint i, uint j, uint normal_bits,
                    uint grid_levels) {
  float umin = min(0.0, p2.x);
  vec2 s = vec2(umin + float(i) * h0, float(j) * h0);
  bool inside = inside_triangle(s, p1x, p2);
  vec2 q = inside ? s : closest_on_triangle(s, p1x, p2);
  vec2 gap = abs(q - s);
  vec3 p = p0 + t * q.x + b * q.y;
  for (uint level = 0u; level < grid_levels; ++level) {
    uint step = 1u << level;
    if ((i % step) != 0u || (j % step) != 0u) break;  // coarser levels hold fewer samples
    float h = h0 * float(step);
    if (max(gap.x, gap.y) > 0.5 * h) continue;
    if (!inside && params.light_normal.w < 0.5) continue;  // conservative sampling off: the triangle's own samples only
    uint packed = pack_point(h, normal_bits, 0u);
    if (inside)
      append_point(level, p, packed);
    else
      append_candidate(level, p, packed);
  }
}
