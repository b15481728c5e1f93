// The light-plane lattice (docs/ARCHITECTURE.md, "VIR points"): triangles
// that face the light are sampled on one lattice shared by the whole set,
// (i, j) * h in the light frame's x and y, instead of a grid of their own.
// Neighbours on one surface then share samples, and a half-open ownership
// rule gives each sample inside the surface to exactly one triangle: no
// duplicated vertices and edges, and no cliff where triangles shrink below a
// sample (a small triangle owns the few samples it holds, or none). Samples
// whose cell (h wide, centred on the sample) touches a triangle without being
// owned by it become candidates, clamped onto it, and vir_cull.comp keeps
// one of them only where no triangle owns the sample (silhouettes, seams
// between spacings). Spacings come from a ladder of 2^(1/16) steps,
// lattice_spacing(step), so neighbours at one depth pick the same lattice.
// Include after vir_common.glsl and vir_triangle.glsl.

// light_frame without contraction into fused multiply-adds, which a
// compiler may do differently in each shader.
vec3 lattice_frame(vec3 p) {
  precise vec3 d = p - params.light_center.xyz;
  precise float x = dot(d, params.view_right.xyz);
  precise float y = dot(d, params.view_up.xyz);
  precise float z = dot(d, params.light_normal.xyz);
  return vec3(x, y, z);
}

struct LatticeTriangle {
  vec2 v[3];          // the triangle in the light frame's x, y
  float z0;           // depth at v[0]
  vec2 g;             // depth gradient: z = z0 + dot(g, xy - v[0])
  float orientation;  // 1: counter-clockwise in x, y; -1 clockwise (facing away)
  float h;            // the lattice spacing
  int step;           // lattice_spacing(step) == h
};

// The projection; `step` from VirTriangle::lattice_step. Both the generation
// and the tile pass make it from the same vertex bits with `precise`
// arithmetic, so shared edges are bit-identical in every shader.
LatticeTriangle lattice_triangle(vec3 p[3], int step) {
  LatticeTriangle lt;
  vec3 a = lattice_frame(p[0]), b = lattice_frame(p[1]), c = lattice_frame(p[2]);
  lt.v = vec2[3](a.xy, b.xy, c.xy);
  vec3 e1 = b - a, e2 = c - a;
  float det = e1.x * e2.y - e1.y * e2.x;
  lt.orientation = det > 0.0 ? 1.0 : -1.0;
  lt.g = vec2(e1.z * e2.y - e2.z * e1.y, e1.x * e2.z - e2.x * e1.z) / det;
  lt.z0 = a.z;
  lt.step = step;
  lt.h = lattice_spacing(step);
  return lt;
}

// The side of edge a -> b that s lies on, +1 left. The edge is evaluated from
// its lexicographically smaller end, so the two triangles sharing it get
// exactly opposite answers; a tie (s on the edge) counts as left of the
// canonical direction, which is where s nudged by (-d, +e), d << e, lies: one
// consistent perturbation for every edge, so a sample on a shared vertex has
// exactly one owner too.
float edge_side(vec2 a, vec2 b, vec2 s) {
  bool swapped = b.x < a.x || (b.x == a.x && b.y < a.y);
  vec2 lo = swapped ? b : a, hi = swapped ? a : b;
  precise float e = (hi.x - lo.x) * (s.y - lo.y) - (hi.y - lo.y) * (s.x - lo.x);
  float side = e >= 0.0 ? 1.0 : -1.0;
  return swapped ? -side : side;
}

bool lattice_owns(LatticeTriangle lt, vec2 s) {
  return edge_side(lt.v[0], lt.v[1], s) * lt.orientation > 0.0 && edge_side(lt.v[1], lt.v[2], s) * lt.orientation > 0.0 &&
         edge_side(lt.v[2], lt.v[0], s) * lt.orientation > 0.0;
}

// True when the sample's whole cell lies inside the triangle (with a margin):
// no other triangle of the surface can touch the cell, so the sample needs no
// culling.
bool lattice_cell_inside(LatticeTriangle lt, vec2 s) {
  for (int k = 0; k < 3; ++k) {
    vec2 a = lt.v[k], b = lt.v[k == 2 ? 0 : k + 1];
    float e = lt.orientation * edge_function(a, b, s);
    if (e <= (abs(b.x - a.x) + abs(b.y - a.y)) * lt.h * 0.5005 + 1e-12) return false;
  }
  return true;
}

// The triangle's point above xy, back in the set's space.
vec3 lattice_point(LatticeTriangle lt, vec2 xy) {
  float z = lt.z0 + dot(lt.g, xy - lt.v[0]);
  return params.light_center.xyz + xy.x * params.view_right.xyz + xy.y * params.view_up.xyz + z * params.light_normal.xyz;
}

// w of a lattice candidate: the spacing's sign bit marks the lattice, its
// lowest mantissa bit an owner, bit 30 a triangle facing away (so the two
// faces of a thin plate never cull each other); vir_cull.comp clears them.
uint lattice_candidate_bits(LatticeTriangle lt, uint normal_bits, bool owner) {
  uint packed = pack_point(lt.h, normal_bits, 0u);
  return (packed & ~1u) | 0x8000u | (owner ? 1u : 0u) | (lt.orientation < 0.0 ? (1u << 30) : 0u);
}

// Lattice sample (i, j) of a triangle: its owner's point, or a clamped
// candidate where the sample's cell touches the triangle.
void lattice_sample(LatticeTriangle lt, int i, int j, uint normal_bits) {
  vec2 s = vec2(float(i), float(j)) * lt.h;
  if (lattice_owns(lt, s)) {
    vec3 p = lattice_point(lt, s);
    if (lattice_cell_inside(lt, s))
      append_point(0u, p, pack_point(lt.h, normal_bits, 0u));
    else
      append_candidate(0u, p, lattice_candidate_bits(lt, normal_bits, true));
    return;
  }
  if (!conservative_sampling()) return;
  vec2 q = closest_on_triangle(s - lt.v[0], lt.v[1] - lt.v[0], lt.v[2] - lt.v[0]) + lt.v[0];
  if (any(greaterThan(abs(q - s), vec2(0.5 * lt.h)))) return;
  append_candidate(0u, lattice_point(lt, q), lattice_candidate_bits(lt, normal_bits, false));
}

// The samples whose cells touch the triangle's bounding box: first index and
// the counts along x and y less one.
void lattice_range(LatticeTriangle lt, out ivec2 first, out uvec2 extent) {
  vec2 lo = min(lt.v[0], min(lt.v[1], lt.v[2])), hi = max(lt.v[0], max(lt.v[1], lt.v[2]));
  first = ivec2(ceil(lo / lt.h - 0.5));
  ivec2 last = ivec2(floor(hi / lt.h + 0.5));
  extent = uvec2(max(last - first, ivec2(0)));
}
