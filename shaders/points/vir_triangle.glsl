// The per-triangle half of VIR point generation, shared by vir_generate.comp
// and the raster generator's geometry shader (vir_raster.geom) so that both
// lay the same level-0 grid over a triangle: the view-independent transform
// into the triangle's own plane, the sampling rate every light-sample view
// needs (plane_stretch), the LoD classification and the sub-pixel centroids.
// Include after vir_common.glsl.

struct VirTriangle {
  vec3 p0, t, b;      // origin and unit basis of the triangle's plane
  float p1x;          // P1 = (p1x, 0), P2 = p2 in that basis
  vec2 p2;
  float twice_area;
  float zmin, zmax;   // light depth range of the part some view sees
  float rate;         // samples per world unit
  float h0;           // level-0 spacing
  float area_samples; // level-0 samples inside the triangle
  uint normal_bits;
  uint grid_levels;   // levels sampled on the grid; the rest get the centroid
  uint nu, nv;        // the grid is (nu + 1) x (nv + 1) samples (grid_levels > 0 only)
};

bool finite(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

// The triangle in its plane and its unclamped rate. False, counted as
// degenerate or behind, when it has no samples.
// Parts of a split triangle pass count = false.
bool triangle_plane(vec3 p[3], out VirTriangle tri, bool count) {
  tri = VirTriangle(vec3(0.0), vec3(0.0), vec3(0.0), 0.0, vec2(0.0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0u, 0u, 0u, 0u);
  vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  vec3 cross_product = cross(e1, e2);
  float twice_area = length(cross_product);
  float edge = max(dot(e1, e1), dot(e2, e2));
  // No area (points, lines) or a NaN/Inf vertex: nothing to sample. The test
  // is written so that NaN fails it.
  if (!(finite(p[0]) && finite(p[1]) && finite(p[2]) && twice_area > 1e-7 * edge && twice_area > 0.0)) {
    if (count) atomicAdd(counters[PENUMBRA_COUNTER_DEGENERATE], 1u);
    return false;
  }
  float near = params.light_center.w;
  vec3 f = params.light_normal.xyz, c = params.light_center.xyz;
  float zmax = max(max(dot(p[0] - c, f), dot(p[1] - c, f)), dot(p[2] - c, f));
  vec3 visible[PENUMBRA_VISIBLE_VERTICES];
  uint visible_count = 0u;
  // Before every view's near plane, or beside every frustum (the cheap tests first).
  if (zmax > near && !outside_every_view(p)) visible_count = visible_polygon(p, visible);
  if (visible_count == 0u) {
    if (count) atomicAdd(counters[PENUMBRA_COUNTER_BEHIND], 1u);
    return false;
  }
  float zmin = 3.4e38, zmax_visible = 0.0;
  for (uint i = 0u; i < visible_count; ++i) {
    float z = dot(visible[i] - c, f);
    zmin = min(zmin, z);
    zmax_visible = max(zmax_visible, z);
  }
  zmin = max(zmin, near);  // clipping rounds
  tri.zmin = zmin;
  tri.zmax = zmax_visible;

  vec3 n = cross_product / twice_area;
  float len1 = length(e1);
  vec3 t = e1 / len1;
  vec3 b = cross(n, t);
  tri.p0 = p[0];
  tri.t = t;
  tri.b = b;
  tri.p1x = len1;
  tri.p2 = vec2(dot(e2, t), dot(e2, b));
  tri.twice_area = twice_area;
  tri.normal_bits = pack_normal(n);
  // Samples per world unit: the finest texel any view has on this triangle,
  // times the density (samples per texel).
  tri.rate = params.sampling.y * worst_stretch(visible, visible_count, t, b) / (zmin * params.sampling.x);
  return true;
}

// The grid of `plane` (from triangle_plane) with at most about max_side
// samples a side; `clamped` when that made it coarser than asked.
VirTriangle triangle_grid(VirTriangle plane, float max_side, out bool clamped) {
  VirTriangle tri = plane;
  float rate = tri.rate;
  float h0 = 1.0 / rate;
  float extent = max(max(tri.p1x, tri.p2.x) - min(0.0, tri.p2.x), tri.p2.y);
  clamped = !(extent / h0 <= max_side);  // a triangle at the light's near plane; also catches an infinite rate
  if (clamped) {
    h0 = extent / max_side;
    rate = 1.0 / h0;
  }
  if (!(0.5 * tri.twice_area * rate * rate <= PENUMBRA_MAX_TRIANGLE_SAMPLES)) {
    rate = sqrt(PENUMBRA_MAX_TRIANGLE_SAMPLES / (0.5 * tri.twice_area));
    h0 = 1.0 / rate;
    clamped = true;
  }
  tri.rate = rate;
  tri.h0 = h0;
  tri.area_samples = 0.5 * tri.twice_area * rate * rate;
  uint levels = level_count();
  // The first level at which the triangle covers less than one sample.
  uint grid_levels = 0u;
  while (grid_levels < levels && tri.area_samples / float(1u << (2u * grid_levels)) >= 1.0) ++grid_levels;
  tri.grid_levels = grid_levels;
  if (grid_levels == 0u) return tri;
  // The level-0 grid, its extent rounded up to whole coarsest cells.
  uint round_to = 1u << (grid_levels - 1u);
  float umin = min(0.0, tri.p2.x), umax = max(tri.p1x, tri.p2.x);
  tri.nu = (uint(ceil((umax - umin) / h0)) + round_to - 1u) / round_to * round_to;
  tri.nv = (uint(ceil(tri.p2.y / h0)) + round_to - 1u) / round_to * round_to;
  return tri;
}

// Counts the triangle's class and appends its centroid at every level where
// it is sub-pixel; culling removes those that adjacent small triangles put
// into the same cell.
void triangle_centroids(vec3 p[3], VirTriangle tri) {
  atomicAdd(counters[tri.area_samples < 1.0 ? PENUMBRA_COUNTER_SUB
                     : tri.area_samples < 16.0 ? PENUMBRA_COUNTER_PERI : PENUMBRA_COUNTER_SUPRA], 1u);
  vec3 middle = (p[0] + p[1] + p[2]) / 3.0;
  for (uint level = tri.grid_levels; level < level_count(); ++level)
    append_candidate(level, middle, pack_point(tri.h0 * float(1u << level), tri.normal_bits, 0u));
}
