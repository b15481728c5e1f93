// Sampling one triangle or part of one, and splitting steep big ones, shared
// by vir_generate.comp (whole triangles) and vir_split.comp (the parts).
// Include after vir_common.glsl, vir_triangle.glsl and vir_lattice.glsl.
//
// A big triangle whose depth from the light varies a lot (a wall running up
// to the light) needs the near end's rate only near that end: it is split in
// four at its edge midpoints, each part with its own rate, up to
// PENUMBRA_SPLIT_DEPTH times. Floors (one depth) are never split, so both
// generators agree there. The parts go breadth first through two queues, one
// vir_split.comp dispatch per level, so that no invocation runs long: lavapipe
// ends every invocation's loops after 65,535 iterations in all (gallivm's
// LP_MAX_TGSI_LOOP_ITERATIONS), and a depth-first walk over a wall's parts in
// one invocation lost whole subtrees of them.
const float kSplitSamples = 4096.0;

// Queue q's parts: three vec4 (xyz: a vertex) each, from q * capacity.
layout(set = 0, binding = 12, std430) buffer Pieces { vec4 pieces[]; };

uint piece_capacity() { return uint(params.view_right.w); }

// Triangles the fast pass (vir_generate.comp) leaves to vir_generate_full.comp:
// three vec4 (xyz: a vertex in the set's space) each.
layout(set = 0, binding = 13, std430) buffer Deferred { vec4 deferred[]; };
uint deferred_capacity() { return uint(params.deferral.x); }

// Part `k` (0-2: the corner at vertex k, 3: the middle) of a triangle split
// at its edge midpoints.
void split_part(inout vec3 p[3], uint k) {
  vec3 m01 = 0.5 * (p[0] + p[1]), m12 = 0.5 * (p[1] + p[2]), m20 = 0.5 * (p[2] + p[0]);
  if (k == 0u) p = vec3[3](p[0], m01, m20);
  else if (k == 1u) p = vec3[3](m01, p[1], m12);
  else if (k == 2u) p = vec3[3](m20, m12, p[2]);
  else p = vec3[3](m01, m12, m20);
}

void write_piece(uint queue, uint index, vec3 p[3]) {
  uint at = (queue * piece_capacity() + index) * 3u;
  pieces[at] = vec4(p[0], 0.0);
  pieces[at + 1u] = vec4(p[1], 0.0);
  pieces[at + 2u] = vec4(p[2], 0.0);
}

vec3[3] read_piece(uint queue, uint index) {
  uint at = (queue * piece_capacity() + index) * 3u;
  return vec3[3](pieces[at].xyz, pieces[at + 1u].xyz, pieces[at + 2u].xyz);
}

// Queues the four parts for the next level; false when they do not fit (the
// caller samples the whole triangle instead, and the count asked makes the
// queues grow for the next generation). Slots reserved past the capacity's
// edge are filled with NaN parts, which make no points.
bool queue_parts(vec3 p[3], uint queue) {
  uint first = atomicAdd(counters[PENUMBRA_COUNTER_QUEUE + queue], 4u);
  bool fits = first + 4u <= piece_capacity();
  for (uint k = 0u; k < 4u; ++k) {
    if (first + k >= piece_capacity()) break;
    vec3 part[3] = p;
    split_part(part, k);
    if (!fits) part = vec3[3](vec3(uintBitsToFloat(0x7FC00000u)), vec3(0.0), vec3(0.0));
    write_piece(queue, first + k, part);
  }
  return fits;
}

void sample_triangle(vec3 p[3], VirTriangle plane);

// One triangle (depth 0) or part (depth > 0): split into `queue` when steep
// and big, else sampled.
void process_piece(vec3 p[3], uint depth, uint queue) {
  VirTriangle plane;
  if (!triangle_plane(p, plane, depth == 0u)) return;
  bool steep_and_big = plane.area_samples > kSplitSamples && plane.zmax > 1.5 * plane.zmin;
  // The host runs as many split levels as the last generation needed (none
  // for most scenes); a part that would split past them is counted, and the
  // set is made again with every level.
  uint split_levels = uint(params.view_up.w);
  if (steep_and_big && depth >= split_levels && split_levels < uint(PENUMBRA_SPLIT_DEPTH))
    atomicAdd(counters[PENUMBRA_COUNTER_SPLIT_CAPPED], 1u);
  if (depth < split_levels && steep_and_big && queue_parts(p, queue)) {
    atomicMax(counters[PENUMBRA_COUNTER_SPLIT_DEEPEST], depth + 1u);
    return;
  }
  sample_triangle(p, plane);
}

// A big triangle's record and its 16 x 16 tiles for vir_tiles.comp; r[0].w
// and r[1].w are the grid's nu and nv.
void queue_tiles(uvec4 r[PENUMBRA_RECORD_VEC4S]) {
  uint nu = r[0].w, nv = r[1].w;
  uint record = atomicAdd(counters[PENUMBRA_COUNTER_RECORDS], 1u);
  uint tiles_u = (nu + PENUMBRA_TILE_SIZE) / PENUMBRA_TILE_SIZE, tiles_v = (nv + PENUMBRA_TILE_SIZE) / PENUMBRA_TILE_SIZE;
  uint tile_count = tiles_u * tiles_v;
  uint first_tile = atomicAdd(counters[PENUMBRA_COUNTER_TILES], tile_count);
  if (record >= uint(params.capacity.z)) return;  // counted: records past capacity are reported as overflow
  for (uint k = 0u; k < uint(PENUMBRA_RECORD_VEC4S); ++k) records[record * PENUMBRA_RECORD_VEC4S + k] = r[k];
  uint tile_capacity = uint(params.culling.z);
  for (uint k = 0u; k < tile_count && first_tile + k < tile_capacity; ++k) tiles[first_tile + k] = uvec2(record, k);
}

// A triangle facing the light, on the light-plane lattice (vir_lattice.glsl);
// big ones through tiles, whose record says so (bit 15 of r[2].w).
void sample_on_lattice(vec3 p[3], VirTriangle plane) {
  count_triangle_class(plane.lattice_samples);
  LatticeTriangle lt = lattice_triangle(p, plane.lattice_step);
  ivec2 first;
  uvec2 extent;
  lattice_range(lt, first, extent);
  if ((extent.x + 1u) * (extent.y + 1u) <= PENUMBRA_BIG_TRIANGLE_SAMPLES) {
    for (uint j = 0u; j <= extent.y; ++j)
      for (uint i = 0u; i <= extent.x; ++i) lattice_sample(lt, first.x + int(i), first.y + int(j), plane.normal_bits);
    return;
  }
  uvec4 r[PENUMBRA_RECORD_VEC4S];
  r[0] = uvec4(floatBitsToUint(p[0]), extent.x);
  r[1] = uvec4(floatBitsToUint(p[1]), extent.y);
  r[2] = uvec4(floatBitsToUint(p[2]), plane.normal_bits | 0x8000u | (uint(plane.lattice_step + 32768) << 16));
  r[3] = uvec4(uint(first.x), uint(first.y), 0u, 0u);
  r[4] = uvec4(0u);
  queue_tiles(r);
}

// The lattice where it needs at most half as many samples again as the
// triangle's own grid (a facing triangle: about as many; sub-pixel ones: one
// sample or none instead of a centroid per triangle), and within the cap.
bool on_lattice(VirTriangle plane) {
  return plane.lattice_samples > 0.0 && plane.lattice_samples <= 1.5 * max(plane.area_samples, 1.0) &&
         plane.lattice_samples <= PENUMBRA_MAX_TRIANGLE_SAMPLES;
}

void sample_triangle(vec3 p[3], VirTriangle plane) {
  if (on_lattice(plane)) {
    sample_on_lattice(p, plane);
    return;
  }
  bool clamped;
  VirTriangle tri = triangle_grid(plane, 16384.0, clamped);
  if (clamped) atomicAdd(counters[PENUMBRA_COUNTER_CLAMPED], 1u);
  triangle_centroids(p, tri);
  if (tri.grid_levels == 0u) return;

  vec3 t = tri.t, b = tri.b;
  vec2 p1 = tri.p1, p2 = tri.p2, h0 = tri.h0;
  uint nu = tri.nu, nv = tri.nv, normal_bits = tri.normal_bits, grid_levels = tri.grid_levels;
  uint samples = (nu + 1u) * (nv + 1u);
  if (samples <= PENUMBRA_BIG_TRIANGLE_SAMPLES) {
    for (uint j = 0u; j <= nv; ++j)
      for (uint i = 0u; i <= nu; ++i) process_sample(p[0], t, b, p1, p2, h0, i, j, normal_bits, grid_levels);
    return;
  }
  uvec4 r[PENUMBRA_RECORD_VEC4S];
  r[0] = uvec4(floatBitsToUint(p[0]), nu);
  r[1] = uvec4(floatBitsToUint(t), nv);
  r[2] = uvec4(floatBitsToUint(b), normal_bits | (grid_levels << 16));
  r[3] = floatBitsToUint(vec4(p1, p2));
  r[4] = uvec4(floatBitsToUint(h0), 0u, 0u);
  queue_tiles(r);
}
