// Layouts of VIR point generation and splatting (docs/ARCHITECTURE.md,
// "VIR points"), shared by C++ and GLSL. Only mat4 and vec4 members in the
// structs (shared_types.h), uvec4 for counts and indices; counters are a flat uint array indexed by the
// PENUMBRA_COUNTER_* names below.
#ifndef PENUMBRA_POINT_TYPES_H
#define PENUMBRA_POINT_TYPES_H

#include "shared/shared_types.h"

#ifdef __cplusplus
namespace penumbra::shader {
#endif

// Generation parameters of one point set (storage buffer, so lavapipe does
// not recompile for changed values; see resolve_common.glsl). Positions are
// relative to the set's origin (the camera position when it was generated).
PENUMBRA_STRUCT(VirParams) {
  vec4 light_center;  // xyz: the light's centre; w: the nearest view's near plane
  vec4 light_normal;  // xyz: the direction the light shines (every view's axis); w: 1 for conservative sampling
  // x: finest view texel per unit depth (min over views and axes), y: density
  // (samples per texel footprint), z: LoD levels, w: rate mode (0 worst case
  // over the rectangle, 1 the light's centre only: the splat widens footprints)
  vec4 sampling;
  // x: point capacity per level, y: candidate capacity, z: big-triangle
  // record capacity, w: hash table size (a power of two)
  vec4 capacity;
  // x: 1 to cull coherent points, y: cell size in point spacings, z: tile
  // capacity, w: hash probes
  vec4 culling;
  // The views' frame (lights::light_view_axes): every view's tangents are
  // measured along these, from its own eye on the rectangle.
  vec4 view_right;  // xyz; w: parts per split queue (capacity)
  vec4 view_up;     // xyz; w: split levels this generation runs (<= PENUMBRA_SPLIT_DEPTH)
  vec4 corners_x;   // the rectangle's four corners along view_right, relative to its centre
  vec4 corners_y;   // ... along view_up
  vec4 tangents;    // the union of the views' tangent ranges: xy min, zw max
  vec4 deferral;    // x: room for the triangles the fast pass defers (vir_generate_full.comp); yzw: unused
};

// Per-draw push constants of the generation pass (96 bytes).
PENUMBRA_STRUCT(VirDrawPush) {
  mat4 model;    // object to the set's origin-relative space
  uvec4 range;   // x: first index, y: index count, z: vertex offset (int bits), w: unused
  vec4 flags;    // x: 1 when the fast pass defers every triangle (VirSettings::fast_pass off)
};

// Push constants of the splat (64 bytes).
PENUMBRA_STRUCT(SplatPush) {
  vec4 offset;  // xyz: set origin minus this frame's camera (added to every point); w: unused
  uvec4 views;   // x: first view, y: view count of this traversal, z: resolution, w: 1 for perspective footprints
  uvec4 source;  // x: level (its points are bound from index 0), y: unused, z: first layer of the target image,
                 // w: layers per binding of the storage-buffer maps (vir_splat_buffer.comp)
  vec4 unused;
};

#ifdef __cplusplus
static_assert(sizeof(VirParams) == 11 * 16, "VirParams: eleven vec4");
static_assert(sizeof(VirDrawPush) == 96, "VirDrawPush: one mat4, a uvec4 and a vec4");
static_assert(sizeof(SplatPush) == 64, "SplatPush: four 16-byte members");
}  // namespace penumbra::shader
#endif

#define PENUMBRA_MAX_POINT_LEVELS 4
// A triangle clipped by five planes (vir_common.glsl, visible_polygon) has at most 8 vertices.
#define PENUMBRA_VISIBLE_VERTICES 8
// Counters (uint) of one point set, in one storage buffer:
#define PENUMBRA_COUNTER_APPENDED 0      // [level]: points appended (may exceed capacity: overflow)
#define PENUMBRA_COUNTER_CULLED 4        // [level]: candidates removed by spatial-coherence culling
#define PENUMBRA_COUNTER_CANDIDATES 8    // culling candidates appended (may exceed capacity)
#define PENUMBRA_COUNTER_RECORDS 9       // big-triangle records appended
#define PENUMBRA_COUNTER_TILES 10        // tiles appended
#define PENUMBRA_COUNTER_TRIANGLES 11    // triangles read
#define PENUMBRA_COUNTER_SUB 12          // sub-pixel triangles
#define PENUMBRA_COUNTER_PERI 13         // peri-pixel triangles
#define PENUMBRA_COUNTER_SUPRA 14        // supra-pixel triangles
#define PENUMBRA_COUNTER_DEGENERATE 15   // triangles without area or with non-finite vertices: no points
#define PENUMBRA_COUNTER_PROBE_FULL 16   // candidates kept because the hash probes found no slot
#define PENUMBRA_COUNTER_BEHIND 17       // triangles no view sees (before the near plane or beside every frustum): no points
#define PENUMBRA_COUNTER_CLAMPED 18      // triangles sampled coarser than asked (more than 16384 samples a side)
#define PENUMBRA_COUNTER_PIECES 19       // the most parts of split triangles one level asked for (may exceed capacity)
#define PENUMBRA_COUNTER_DISPATCH 20     // [3]: indirect dispatch over candidates
#define PENUMBRA_COUNTER_TILE_DISPATCH 24  // [3]: indirect dispatch over tiles
#define PENUMBRA_COUNTER_SPLAT_DISPATCH 28 // [level][4]: indirect dispatch over each level's points, then the count
#define PENUMBRA_COUNTER_DRAW 44         // [level][4]: vkCmdDrawIndirect (points, 1, 0, 0) for the geometry-shader splat
#define PENUMBRA_COUNTER_QUEUE 60       // [2]: parts in each split queue (vir_split.glsl)
#define PENUMBRA_COUNTER_SPLIT_DISPATCH 64 // [3]: indirect dispatch over the queue vir_split.comp reads
#define PENUMBRA_COUNTER_SPLIT_DEEPEST 68 // the deepest level parts were queued for
#define PENUMBRA_COUNTER_SPLIT_CAPPED 69  // parts that would have split again past this generation's levels
#define PENUMBRA_COUNTER_DEFERRED 70    // triangles the fast pass left to vir_generate_full.comp (may exceed capacity)
#define PENUMBRA_COUNTER_DEFERRED_DISPATCH 72 // [3]: indirect dispatch over them
#define PENUMBRA_COUNTER_COUNT 76
// Steep big triangles are split at most this many times (vir_split.glsl).
#define PENUMBRA_SPLIT_DEPTH 12

// The light-plane lattice's spacings (vir_lattice.glsl) step by 2^(1/this):
// at most 2^(2/this) times the points the exact rate asks for. Half-float
// spacings (11 bits) still tell the steps apart.
#define PENUMBRA_LATTICE_STEPS 16.0
#define PENUMBRA_VIR_GROUP_SIZE 64
#define PENUMBRA_SPLAT_GROUP_SIZE 64
#define PENUMBRA_TILE_SIZE 16            // big triangles are sampled in tiles of 16 x 16 samples
#define PENUMBRA_BIG_TRIANGLE_SAMPLES 1024  // above this many samples a triangle goes to the tile pass
#define PENUMBRA_RECORD_VEC4S 5          // a big triangle's record (vir_common.glsl, Records)
// At most this many level-0 samples per triangle. A wall through the light's
// plane would ask for hundreds of millions (its texels shrink to nothing at
// the near plane) and take every other triangle's room; clamped triangles are
// counted (PENUMBRA_COUNTER_CLAMPED).
#define PENUMBRA_MAX_TRIANGLE_SAMPLES 262144.0
#define PENUMBRA_MAX_DISPATCH_GROUPS 65535
#define PENUMBRA_EMPTY_DEPTH 0x7F800000u  // +inf: no point landed
// The storage-buffer splat (vir_splat_buffer.comp) binds its maps as this many ranges of whole layers.
#define PENUMBRA_SPLAT_BUFFER_CHUNKS 8

#endif
