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
// PENUMBRA_RECORD_VEC4S uvec4 per big triangle, as bits: (p0, nu), (t, nv),
// (b, normal bits | grid levels << 16), (P1, P2), (h0.xy, 0, 0). Bits, not
// floats: an integer in a float's bits is a denormal, which a driver may
// flush to zero.
layout(set = 0, binding = 4, std430) buffer Records { uvec4 records[]; };
layout(set = 0, binding = 5, std430) buffer Tiles { uvec2 tiles[]; };
// Spatial-coherence hash, T slots of two words: the cell's key (0: empty) and
// the smallest candidate key in it, inverted (so that the one clear to 0
// means none yet, and atomicMax keeps the smallest). Side by side, a probe
// touches one cache line.
layout(set = 0, binding = 6, std430) buffer Hash { uint hash_table[]; };

uint level_count() { return uint(params.sampling.z); }
// light_normal.w: 1 conservative sampling, + 2 the light-plane lattice (vir_lattice.glsl).
bool conservative_sampling() { return mod(params.light_normal.w, 2.0) > 0.5; }
bool lattice_sampling() { return params.light_normal.w > 1.5; }
// The lattice's spacings, steps of 2^(1/PENUMBRA_LATTICE_STEPS) from the spacing the nearest view
// plane asks for: every shader computes the same bits for one step.
float lattice_base() { return params.light_center.w * params.sampling.x / params.sampling.y; }
float lattice_spacing(int step) { return lattice_base() * exp2(float(step) / PENUMBRA_LATTICE_STEPS); }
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

// How far one in-plane direction d moves the image per unit of view depth,
// at image-plane tangent q (one column of plane_stretch's map).
float column_stretch(vec3 d, vec2 q) {
  return length(vec2(dot(d, params.view_right.xyz), dot(d, params.view_up.xyz)) - q * dot(d, params.light_normal.xyz));
}

// A point in the light's frame: x along view_right and y along view_up from
// the light's centre, z its depth along the light's normal. The visibility
// tests and the rate work in it (each vertex is transformed once).
vec3 light_frame(vec3 p) {
  vec3 d = p - params.light_center.xyz;
  return vec3(dot(d, params.view_right.xyz), dot(d, params.view_up.xyz), dot(d, params.light_normal.xyz));
}

// The worst stretch at one vertex (light frame) over the view centres (or the
// light's centre alone in rate mode 1), and over the corners of the views'
// tangent box: worst_stretch's two halves, shared with the three-vertex form
// of the fast pass (vir_generate.comp) so that both compute the same bits.
vec3 vertex_stretch(vec3 v, vec3 t, vec3 b, bool columns) {
  bool centre_only = params.sampling.w > 0.5;
  vec3 worst = vec3(0.0);
  for (int k = 0; k < (centre_only ? 1 : 4); ++k) {
    vec2 corner = centre_only ? vec2(0.0) : vec2(params.corners_x[k], params.corners_y[k]);
    vec2 q = (v.xy - corner) / v.z;  // z >= near: the polygon is clipped there
    worst.x = max(worst.x, plane_stretch(t, b, q));
    if (columns) worst.yz = max(worst.yz, vec2(column_stretch(t, q), column_stretch(b, q)));
  }
  return worst;
}
vec3 frustum_stretch(vec3 t, vec3 b, bool columns) {
  vec4 box = params.tangents;
  vec3 frustum = vec3(0.0);
  for (int k = 0; k < 4; ++k) {
    vec2 q = vec2((k & 1) != 0 ? box.z : box.x, (k & 2) != 0 ? box.w : box.y);
    frustum.x = max(frustum.x, plane_stretch(t, b, q));
    if (columns) frustum.yz = max(frustum.yz, vec2(column_stretch(t, q), column_stretch(b, q)));
  }
  return frustum;
}

// The worst stretch over a convex polygon (the visible part of a triangle,
// see visible_polygon, in the light's frame) and every view centre on the
// light: the stretch is convex in q, and for each view centre q maps the
// polygon to a polygon, so the maximum is at a vertex-corner pair (exact). No
// view sees past the union of the views' tangent ranges, and the stretch over
// that box peaks at its corners, so the smaller of the two bounds holds. Rate
// mode 1 evaluates the light's centre only and leaves the rest to the splat's
// perspective footprint. worst.x is the stretch; with `columns`, yz are the
// same for the two columns of the map along the plane basis t, b (each convex
// in q too), else 0.
vec3 worst_stretch(vec3 poly[PENUMBRA_VISIBLE_VERTICES], uint count, vec3 t, vec3 b, bool columns) {
  vec3 hull = vec3(0.0);
  for (uint i = 0u; i < count; ++i) hull = max(hull, vertex_stretch(poly[i], t, b, columns));
  return min(hull, frustum_stretch(t, b, columns));
}

// The light rectangle's extent in the light's frame: xy its smallest corner, zw its largest.
vec4 rectangle_extent() {
  return vec4(min(min(params.corners_x.x, params.corners_x.y), min(params.corners_x.z, params.corners_x.w)),
              min(min(params.corners_y.x, params.corners_y.y), min(params.corners_y.z, params.corners_y.w)),
              max(max(params.corners_x.x, params.corners_x.y), max(params.corners_x.z, params.corners_x.w)),
              max(max(params.corners_y.x, params.corners_y.y), max(params.corners_y.z, params.corners_y.w)));
}

// Signed distances of a point (light frame) to the five planes that bound
// what any view can see: the near plane and the four sides of the union of
// the views' frusta (each view looks from a point of the rectangle within its
// tangent range, so a visible point at depth z has x - z tan_max <= the
// rectangle's largest x, and so on). Inside where all are >= 0.
float visible_side(vec3 q, int plane, vec4 extent) {
  vec4 box = params.tangents;
  if (plane == 0) return q.z - params.light_center.w;
  if (plane == 1) return extent.z + q.z * box.z - q.x;
  if (plane == 2) return q.x - extent.x - q.z * box.x;
  if (plane == 3) return extent.w + q.z * box.w - q.y;
  return q.y - extent.y - q.z * box.y;
}

// The part of a triangle (light frame) some view can see: the triangle
// clipped by the five planes of visible_side (Sutherland-Hodgman), as a
// convex polygon of up to 8 vertices; returns their count (0: nothing
// visible, also when all three vertices lie beyond one plane). A wall that
// runs up to the light's plane is then rated by the depth where the views
// start to see it, not by the near plane, which would ask for millions of
// points no view can see.
uint visible_polygon(vec3 p[3], out vec3 poly[PENUMBRA_VISIBLE_VERTICES]) {
  vec4 extent = rectangle_extent();
  poly[0] = p[0];
  poly[1] = p[1];
  poly[2] = p[2];
  for (int i = 3; i < PENUMBRA_VISIBLE_VERTICES; ++i) poly[i] = vec3(0.0);
  uint count = 3u;
  for (int plane = 0; plane < 5; ++plane) {
    float sides[PENUMBRA_VISIBLE_VERTICES];
    bool all_in = true, all_out = true;
    for (uint i = 0u; i < count; ++i) {
      sides[i] = visible_side(poly[i], plane, extent);
      all_in = all_in && sides[i] >= 0.0;
      all_out = all_out && sides[i] < 0.0;
    }
    if (all_in) continue;  // the common case: nothing to clip
    if (all_out) return 0u;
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

// 2D closest point of the triangle (0, 0), p1, p2 to s.
vec2 closest_on_segment(vec2 s, vec2 a, vec2 b) {
  vec2 ab = b - a;
  float t = clamp(dot(s - a, ab) / max(dot(ab, ab), 1e-30), 0.0, 1.0);
  return a + t * ab;
}
float edge_function(vec2 a, vec2 b, vec2 s) { return (b.x - a.x) * (s.y - a.y) - (b.y - a.y) * (s.x - a.x); }
// The counter-clockwise triangle (0, 0), p1, p2.
bool inside_triangle(vec2 s, vec2 p1, vec2 p2) {
  return edge_function(vec2(0.0), p1, s) >= 0.0 && edge_function(p1, p2, s) >= 0.0 &&
         edge_function(p2, vec2(0.0), s) >= 0.0;
}
vec2 closest_on_triangle(vec2 s, vec2 p1, vec2 p2) {
  vec2 a = closest_on_segment(s, vec2(0.0), p1);
  vec2 b = closest_on_segment(s, p1, p2);
  vec2 c = closest_on_segment(s, p2, vec2(0.0));
  vec2 best = a;
  if (dot(b - s, b - s) < dot(best - s, best - s)) best = b;
  if (dot(c - s, c - s) < dot(best - s, best - s)) best = c;
  return best;
}

// Sample (i, j) of a triangle's level-0 grid (spacing h0 along t and b, from
// the corner of the triangle's bounding box in the plane basis t, b at p0),
// at every level whose coarser grid holds it. Conservative rasterization,
// emulated: a sample counts when its cell (h_l wide, centred on it) overlaps
// the triangle, and the point is the sample clamped onto the triangle.
// Samples inside are the triangle's own; clamped ones duplicate the
// neighbour's edge and go to culling. Levels from grid_levels on see the
// triangle as sub-pixel and get its centroid instead.
void process_sample(vec3 p0, vec3 t, vec3 b, vec2 p1, vec2 p2, vec2 h0, uint i, uint j, uint normal_bits,
                    uint grid_levels) {
  vec2 corner = min(vec2(0.0), min(p1, p2));
  vec2 s = corner + vec2(float(i), float(j)) * h0;
  bool inside = inside_triangle(s, p1, p2);
  // Nearest in units of the cell, so that the test below sees an
  // anisotropic cell as the square it is in grid units.
  vec2 q = inside ? s : closest_on_triangle(s / h0, p1 / h0, p2 / h0) * h0;
  vec2 gap = abs(q - s);
  vec3 p = p0 + t * q.x + b * q.y;
  for (uint level = 0u; level < grid_levels; ++level) {
    uint step = 1u << level;
    if ((i % step) != 0u || (j % step) != 0u) break;  // coarser levels hold fewer samples
    vec2 h = h0 * float(step);
    if (any(greaterThan(gap, 0.5 * h))) continue;
    if (!inside && !conservative_sampling()) continue;  // conservative sampling off: the triangle's own samples only
    // The finer spacing: culling bins by it (vir_cull.comp). Footprints
    // (rate mode 1) read it too, and that mode samples isotropically.
    uint packed = pack_point(min(h.x, h.y), normal_bits, 0u);
    if (inside)
      append_point(level, p, packed);
    else
      append_candidate(level, p, packed);
  }
}
