// The per-triangle half of VIR point generation, shared by vir_generate.comp
// and the raster generator's geometry shader (vir_raster.geom) so that both
// lay the same level-0 grid over a triangle: the view-independent transform
// into the triangle's own plane, the sampling rate every light-sample view
// needs (plane_stretch), the LoD classification and the sub-pixel centroids.
// Include after vir_common.glsl.

struct VirTriangle {
  vec3 p0, t, b;      // origin and unit basis of the triangle's plane (counter-clockwise about its normal)
  vec2 p1, p2;        // P1, P2 in that basis (P0 is the origin)
  float twice_area;
  float zmin, zmax;   // light depth range of the part some view sees
  vec2 h0;            // level-0 spacing along t and b (world units)
  float area_samples; // level-0 samples inside the triangle
  uint normal_bits;
  uint grid_levels;   // levels sampled on the grid; the rest get the centroid
  uint nu, nv;        // the grid is (nu + 1) x (nv + 1) samples (grid_levels > 0 only)
  int lattice_step;      // the light-plane lattice's spacing (vir_lattice.glsl) ...
  float lattice_samples; // ... and about how many samples it puts inside; 0 when the lattice is off or unfit
};

bool finite(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

// The light-plane lattice's spacing for a triangle facing the light (its
// depth gradient in the light frame at most kLatticeSlope): the map from
// light-frame x, y to a view's image takes (1, 0) to (1, 0) - q g.x and
// (0, 1) to (0, 1) - q g.y per unit of depth, i.e. plane_stretch of the
// (non-unit) directions right + g.x f and up + g.y f, worst over the views as
// for the triangle's own grid. The spacing is the ladder's step at or below
// what that asks.
const float kLatticeSlope = 2.0;
// The depth gradient g, when the triangle faces the light closely enough for the lattice.
bool lattice_gradient(vec3 lf[3], out vec2 g, out float det) {
  vec3 e1 = lf[1] - lf[0], e2 = lf[2] - lf[0];
  det = e1.x * e2.y - e1.y * e2.x;
  g = vec2(0.0);
  float edge = max(dot(e1.xy, e1.xy), dot(e2.xy, e2.xy));
  if (!(abs(det) > 1e-6 * edge)) return false;  // seen edge-on from the light
  g = vec2(e1.z * e2.y - e2.z * e1.y, e1.x * e2.z - e2.x * e1.z) / det;
  return dot(g, g) <= kLatticeSlope * kLatticeSlope;
}
// The lattice step for `sigma`, the worst stretch of the directions right +
// g.x f and up + g.y f.
void lattice_choose(float sigma, float unit, float det, inout VirTriangle tri) {
  float wanted = unit / sigma;
  if (!(wanted > 0.0) || isinf(wanted)) return;
  int step = int(floor(PENUMBRA_LATTICE_STEPS * log2(wanted / lattice_base())));
  if (lattice_spacing(step) > wanted) --step;  // log2's rounding
  float h = lattice_spacing(step);
  tri.lattice_step = step;
  tri.lattice_samples = 0.5 * abs(det) / (h * h);
}
void lattice_rate(vec3 lf[3], vec3 visible[PENUMBRA_VISIBLE_VERTICES], uint visible_count, float unit,
                  inout VirTriangle tri) {
  vec2 g;
  float det;
  if (!lattice_gradient(lf, g, det)) return;
  vec3 f = params.light_normal.xyz;
  lattice_choose(worst_stretch(visible, visible_count, params.view_right.xyz + g.x * f, params.view_up.xyz + g.y * f,
                               false).x, unit, det, tri);
}

// The triangle in its plane and its unclamped spacing. False, counted as
// degenerate or behind, when it has no samples.
// Parts of a split triangle pass count = false.
bool triangle_plane(vec3 p[3], out VirTriangle tri, bool count) {
  tri = VirTriangle(vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), 0.0, 0.0, 0.0, vec2(0.0), 0.0, 0u, 0u, 0u, 0u, 0, 0.0);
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
  vec3 f = params.light_normal.xyz;
  vec3 lf[3] = vec3[3](light_frame(p[0]), light_frame(p[1]), light_frame(p[2]));
  vec3 visible[PENUMBRA_VISIBLE_VERTICES];
  // Before every view's near plane, or beside every frustum: no points.
  uint visible_count = visible_polygon(lf, visible);
  if (visible_count == 0u) {
    if (count) atomicAdd(counters[PENUMBRA_COUNTER_BEHIND], 1u);
    return false;
  }
  float zmin = 3.4e38, zmax_visible = 0.0;
  for (uint i = 0u; i < visible_count; ++i) {
    zmin = min(zmin, visible[i].z);
    zmax_visible = max(zmax_visible, visible[i].z);
  }
  zmin = max(zmin, near);  // clipping rounds
  tri.zmin = zmin;
  tri.zmax = zmax_visible;

  vec3 n = cross_product / twice_area;
  // Spacing: points must lie close enough that every texel centre of every
  // view has one within sqrt(1/2)/density texels (splat_common.glsl). The
  // image of a grid cell (h_t t, h_b b) at depth z is spanned by the two
  // columns of the plane-to-image map; half its longer diagonal bounds the
  // distance to the nearest point. Isotropic: h = texel z / (density sigma),
  // sigma the map's largest stretch, on a grid along the first edge (whose
  // samples then lie exactly on it, which the seams need). Anisotropic, for a
  // triangle sloping away from the light: t along its lines of constant
  // depth and b down its slope, h_t col_t = h_b col_b = sqrt(1/2) texel z /
  // density, so the diagonal is at most the sum of the two columns; on a wall
  // seen at grazing angles (col_b ~ 16, col_t ~ 1) that is 8 times fewer
  // points. Whichever needs fewer samples is used (isotropic in rate mode 1,
  // whose footprints assume it).
  float unit = zmin * params.sampling.x / params.sampling.y;  // texel / density at the nearest depth
  vec3 t = normalize(e1);
  vec3 b = cross(n, t);
  vec3 worst = worst_stretch(visible, visible_count, t, b, false);  // x: sigma, basis-free
  if (lattice_sampling() && !(params.sampling.w > 0.5)) lattice_rate(lf, visible, visible_count, unit, tri);
  tri.p1 = vec2(length(e1), 0.0);
  tri.h0 = vec2(unit / worst.x);
  vec3 level_line = cross(n, f);
  bool centre_only = params.sampling.w > 0.5;
  // The level line's column is 1 (it has no depth), so anisotropy can only
  // win where sigma > 2; sub-pixel triangles make their centroid either way.
  bool worth_trying = worst.x > 2.0 && 0.5 * twice_area >= tri.h0.x * tri.h0.y;
  if (worth_trying && dot(level_line, level_line) > 1e-6 && !centre_only) {
    vec3 ta = normalize(level_line), ba = cross(n, ta);
    vec3 columns = worst_stretch(visible, visible_count, ta, ba, true);
    if (2.0 * columns.y * columns.z < worst.x * worst.x) {
      t = ta;
      b = ba;
      tri.p1 = vec2(dot(e1, t), dot(e1, b));
      tri.h0 = sqrt(0.5) * unit / max(columns.yz, vec2(1e-4 * worst.x));
    }
  }
  tri.p0 = p[0];
  tri.t = t;
  tri.b = b;
  tri.p2 = vec2(dot(e2, t), dot(e2, b));
  tri.twice_area = twice_area;
  tri.normal_bits = pack_normal(n);
  tri.area_samples = 0.5 * twice_area / (tri.h0.x * tri.h0.y);
  return true;
}

// The grid of `plane` (from triangle_plane) with at most about max_side
// samples a side; `clamped` when that made it coarser than asked.
VirTriangle triangle_grid(VirTriangle plane, float max_side, out bool clamped) {
  VirTriangle tri = plane;
  vec2 corner = min(vec2(0.0), min(tri.p1, tri.p2));
  vec2 extent = max(vec2(0.0), max(tri.p1, tri.p2)) - corner;
  vec2 h0 = tri.h0;
  // A triangle at the light's near plane; also catches an infinite rate (h0 0).
  clamped = !(extent.x / h0.x <= max_side && extent.y / h0.y <= max_side);
  if (clamped) h0 = max(h0, extent / max_side);
  float samples = 0.5 * tri.twice_area / (h0.x * h0.y);
  if (!(samples <= PENUMBRA_MAX_TRIANGLE_SAMPLES)) {
    h0 *= sqrt(samples / PENUMBRA_MAX_TRIANGLE_SAMPLES);
    clamped = true;
  }
  tri.h0 = h0;
  tri.area_samples = 0.5 * tri.twice_area / (h0.x * h0.y);
  uint levels = level_count();
  // The first level at which the triangle covers less than one sample.
  uint grid_levels = 0u;
  while (grid_levels < levels && tri.area_samples / float(1u << (2u * grid_levels)) >= 1.0) ++grid_levels;
  tri.grid_levels = grid_levels;
  if (grid_levels == 0u) return tri;
  // The level-0 grid, its extent rounded up to whole coarsest cells.
  uint round_to = 1u << (grid_levels - 1u);
  tri.nu = (uint(ceil(extent.x / h0.x)) + round_to - 1u) / round_to * round_to;
  tri.nv = (uint(ceil(extent.y / h0.y)) + round_to - 1u) / round_to * round_to;
  return tri;
}

// Counts the triangle's class and appends its centroid at every level where
// it is sub-pixel; culling removes those that adjacent small triangles put
// into the same cell.
void count_triangle_class(float area_samples) {
  atomicAdd(counters[area_samples < 1.0 ? PENUMBRA_COUNTER_SUB
                     : area_samples < 16.0 ? PENUMBRA_COUNTER_PERI : PENUMBRA_COUNTER_SUPRA], 1u);
}

void triangle_centroids(vec3 p[3], VirTriangle tri) {
  count_triangle_class(tri.area_samples);
  vec3 middle = (p[0] + p[1] + p[2]) / 3.0;
  for (uint level = tri.grid_levels; level < level_count(); ++level)
    append_candidate(level, middle, pack_point(min(tri.h0.x, tri.h0.y) * float(1u << level), tri.normal_bits, 0u));
}
