#version 460
// VIR point generation, the fast pass: one invocation per triangle of one
// draw. Most triangles of a dense mesh are small and wholly inside what the
// views see: this pass samples those (a centroid on the triangle's own grid,
// or the few light-plane lattice samples it owns, vir_lattice.glsl), drops
// those no view sees, and defers every other one (clipped, degenerate,
// grid-sampled, big or steep) to vir_generate_full.comp, the general path.
// Why two passes: a SIMD compiler such as lavapipe's runs every branch of a
// shader under a mask, so the general path's clipping, anisotropy, grids,
// records and splits cost every triangle; here they cost only the ones that
// need them. Both passes compute the rate with the same functions
// (vertex_stretch, lattice_choose), so a triangle gets the same points
// whichever pass samples it.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"
#include "vir_lattice.glsl"
#include "vir_split.glsl"

layout(local_size_x = PENUMBRA_VIR_GROUP_SIZE) in;
layout(set = 0, binding = 7, std430) readonly buffer Vertices { float vertices[]; };
layout(set = 0, binding = 8, std430) readonly buffer Indices { uint indices[]; };
layout(push_constant, std430) uniform Push { VirDrawPush draw; };

// Small triangles on the lattice: at most this many samples' cells touch
// their bounding box (a 4 x 4 block: a heightfield's cells of one or two
// samples each fit; 3 x 3 left a third of such a terrain to the full path).
const uint kFastLatticeSamples = 16u;

vec3 vertex(uint n) {
  uint index = indices[draw.range.x + n];
  uint base = (draw.range.z + index) * (PENUMBRA_VERTEX_STRIDE / 4u);
  return (draw.model * vec4(vertices[base], vertices[base + 1u], vertices[base + 2u], 1.0)).xyz;
}

void defer(vec3 p[3]) {
  uint index = atomicAdd(counters[PENUMBRA_COUNTER_DEFERRED], 1u);
  if (index >= deferred_capacity()) return;  // counted: reported as overflow, and the queue grows
  deferred[3u * index] = vec4(p[0], 0.0);
  deferred[3u * index + 1u] = vec4(p[1], 0.0);
  deferred[3u * index + 2u] = vec4(p[2], 0.0);
}

// triangle_plane's worst_stretch for a triangle no plane clips (its visible
// polygon is itself), without the polygon's array.
vec3 triangle_stretch(vec3 lf[3], vec3 t, vec3 b) {
  vec3 hull = max(max(vertex_stretch(lf[0], t, b, false), vertex_stretch(lf[1], t, b, false)),
                  vertex_stretch(lf[2], t, b, false));
  return min(hull, frustum_stretch(t, b, false));
}

// 0: no plane of visible_side clips the triangle; 1: some does (the full
// path clips it); 2: all three vertices lie beyond one plane (no view sees it).
uint visibility(vec3 lf[3]) {
  vec4 extent = rectangle_extent();
  bool clipped = false;
  for (int plane = 0; plane < 5; ++plane) {
    vec3 sides = vec3(visible_side(lf[0], plane, extent), visible_side(lf[1], plane, extent),
                      visible_side(lf[2], plane, extent));
    if (all(lessThan(sides, vec3(0.0)))) return 2u;  // as visible_polygon's all_out
    clipped = clipped || !all(greaterThanEqual(sides, vec3(0.0)));
  }
  return clipped ? 1u : 0u;
}

// Samples the triangle when it is small and wholly visible, as process_piece
// would, and drops it when no view sees it; false leaves it to the full path.
// Small: under a sample on its own grid (its centroid), or on the lattice
// within kFastLatticeSamples (triangle_plane gives such a triangle the same
// isotropic spacing as here unless it is over a sample and stretched past 2).
bool sample_small(vec3 p[3]) {
  vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  vec3 cross_product = cross(e1, e2);
  float twice_area = length(cross_product);
  float edge = max(dot(e1, e1), dot(e2, e2));
  if (!(finite(p[0]) && finite(p[1]) && finite(p[2]) && twice_area > 1e-7 * edge && twice_area > 0.0)) return false;
  vec3 lf[3] = vec3[3](light_frame(p[0]), light_frame(p[1]), light_frame(p[2]));
  uint seen = visibility(lf);
  if (seen == 2u) {
    atomicAdd(counters[PENUMBRA_COUNTER_BEHIND], 1u);
    return true;
  }
  if (seen == 1u) return false;
  VirTriangle tri = VirTriangle(vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), 0.0, 0.0, 0.0, vec2(0.0), 0.0,
                                0u, 0u, 0u, 0u, 0, 0.0);
  float zmin = max(min(lf[0].z, min(lf[1].z, lf[2].z)), params.light_center.w);
  vec3 n = cross_product / twice_area;
  vec3 t = normalize(e1);
  vec3 b = cross(n, t);
  float unit = zmin * params.sampling.x / params.sampling.y;
  float sigma = triangle_stretch(lf, t, b).x;
  tri.h0 = vec2(unit / sigma);
  tri.twice_area = twice_area;
  tri.normal_bits = pack_normal(n);
  tri.area_samples = 0.5 * twice_area / (tri.h0.x * tri.h0.y);
  // Over a sample and stretched past 2, triangle_plane may give it an
  // anisotropic grid, which changes area_samples: the full path decides.
  bool over_a_sample = !(tri.area_samples < 1.0);
  if (over_a_sample && sigma > 2.0) return false;
  vec2 g;
  float det;
  if (lattice_sampling() && !(params.sampling.w > 0.5) && lattice_gradient(lf, g, det)) {
    vec3 f = params.light_normal.xyz;
    lattice_choose(triangle_stretch(lf, params.view_right.xyz + g.x * f, params.view_up.xyz + g.y * f).x, unit, det,
                   tri);
  }
  if (on_lattice(tri)) {
    LatticeTriangle lt = lattice_triangle(p, tri.lattice_step);
    ivec2 first;
    uvec2 range;
    lattice_range(lt, first, range);
    if ((range.x + 1u) * (range.y + 1u) > kFastLatticeSamples) return false;
    count_triangle_class(tri.lattice_samples);
    for (uint j = 0u; j <= range.y; ++j)
      for (uint i = 0u; i <= range.x; ++i) lattice_sample(lt, first.x + int(i), first.y + int(j), tri.normal_bits);
    return true;
  }
  if (over_a_sample) return false;  // a grid of its own
  // triangle_grid clamps a grid of more than 16384 samples a side (a needle):
  // the full path counts it.
  vec2 p2 = vec2(dot(e2, t), dot(e2, b));
  vec2 reach = vec2(max(length(e1), p2.x) - min(0.0, p2.x), abs(p2.y));
  if (!all(lessThanEqual(reach / tri.h0, vec2(16384.0)))) return false;
  triangle_centroids(p, tri);  // sub-pixel: grid_levels 0, its centroid at every level
  return true;
}

void main() {
  uint triangle = gl_GlobalInvocationID.x;
  uint triangles = draw.range.y / 3u;
  // One count per workgroup: how many it reads is known without asking each invocation.
  uint group_first = gl_WorkGroupID.x * PENUMBRA_VIR_GROUP_SIZE;
  if (gl_LocalInvocationID.x == 0u && group_first < triangles)
    atomicAdd(counters[PENUMBRA_COUNTER_TRIANGLES], min(triangles - group_first, uint(PENUMBRA_VIR_GROUP_SIZE)));
  if (triangle >= triangles) return;
  vec3 p[3] = vec3[3](vertex(triangle * 3u), vertex(triangle * 3u + 1u), vertex(triangle * 3u + 2u));
  if (draw.flags.x > 0.5 || !sample_small(p)) defer(p);  // flags.x: VirSettings::fast_pass off
}
