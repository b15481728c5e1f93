#pragma once
// How VIR makes its points and splats them (docs/ARCHITECTURE.md, "VIR
// points"); on the light entity, inside render::ShadowSettings.
#include <algorithm>
#include <cstdint>

#include "points/hybrid/raster_or_points.h"

namespace penumbra::points {

// How VIR makes its points and splats them.
enum class PointGenerator : uint8_t {
  Compute,  // vir_generate.comp: each triangle sampled in its plane by one invocation (tiles for big ones)
  Raster,   // the dissertation's: geometry shader, rasterizer (emulated conservative), fragments append
};
enum class SplatMethod : uint8_t {
  Parallel,        // method 9: one traversal of the points, every view
  Serial,          // one view per traversal
  Partial,         // K views per traversal
  GeometryShader,  // method 10: a geometry shader copies each point to up to 32 views, fragments write
};
// Whether the compute splats read a texel before its atomic min (points/splat/splat_pipelines.h).
enum class SplatRead : uint8_t {
  Auto,        // read first, except on CPU devices (lavapipe: the large splat a tenth faster without)
  ReadFirst,   // the read spares the atomics of points behind the texel's depth
  AtomicOnly,  // every texel a point passes goes straight to the atomic min
};

// The first size of each working buffer of a point set, in items (0: the
// engine's own, from the triangle count and the point capacity). For tests,
// which force every growth path with them; growth (grow_capacity) then gives
// each the room its counters asked for.
struct InitialCapacities {
  uint64_t candidates = 0, records = 0, tiles = 0, pieces = 0, deferred = 0;
};

struct VirSettings {
  PointGenerator generator = PointGenerator::Compute;
  SplatMethod splat = SplatMethod::Parallel;
  uint32_t views_per_traversal = 8;  // K of SplatMethod::Partial
  // Serial and partial: splat into a K-layer scratch image and copy it into
  // the V-layer array after each traversal (the accumulation-buffer methods).
  bool accumulate = false;
  // The compute splats (not +acc) write a storage buffer, copied into the
  // image array after the splat (points/splat/buffer_splat.h), instead of the image
  // array itself: the other side of the splat-layout A/B. Off: on lavapipe the
  // buffer splat was 1.2-1.3x slower at 2 M triangles and 128 views
  // (docs/BENCHMARKS.md, "The shape-dense 2 M scene ... and the splat layout").
  // Where V layers exceed its bindings it falls back to the image, saying so.
  bool splat_buffer = false;
  SplatRead splat_read = SplatRead::Auto;
  // LoD levels made in one traversal, from `lod` on (lod, lod + 1, ...: R/2^lod,
  // R/2^(lod+1) ...). 1, the default, makes only the level the views splat:
  // 3 levels cost 1.6-2.9 s of generation at 2 M triangles against 0.8 s for
  // one (docs/BENCHMARKS.md), and nothing reads the others.
  uint32_t levels = 1;
  uint32_t lod = 0;         // the level the views splat (0 matches R), 0..PENUMBRA_MAX_POINT_LEVELS - 1
  float density = 1.5f;     // samples per texel along the finest direction
  bool centre_rate = false; // rate from the light's centre only; the splat's footprint covers the rest
  bool footprint = true;    // k x k blocks where a point's spacing exceeds a texel
  // Conservative sampling: also the samples whose cell overlaps the triangle,
  // clamped onto it (closes edges; makes shadows up to a texel fatter).
  bool conservative = true;
  // Triangles facing the light sample one lattice in the light's plane,
  // shared by neighbours, each sample owned by one triangle
  // (shaders/points/vir_lattice.glsl): points in proportion to the surface's
  // coverage, with no cliff where triangles shrink below a sample. The rest
  // (steep triangles) keep their own grids. Compute generator, one level and
  // the worst-case rate only (uses_lattice); off: every triangle its own grid.
  bool lattice = true;
  // Generation in two passes (shaders/points/vir_generate.comp): a fast pass
  // samples the small, wholly visible triangles and defers the rest to the
  // general path. Off: every triangle takes the general path (the A/B of
  // docs/BENCHMARKS.md; the same points either way). Compute generator only.
  bool fast_pass = true;
  // Splitting, tiling and culling as frame-graph passes of their own
  // (vir_split_*, vir_tiles_*, vir_cull_*: the graph's barriers between them,
  // timed apart). Off: all of it inside the generation pass (the A/B of
  // docs/BENCHMARKS.md; the same points either way).
  bool generation_passes = true;
  // Raster or points per mesh (points/hybrid/raster_or_points.h): the meshes that
  // the cost model finds cheaper to rasterize (a wall, the ground as its
  // outline) are drawn into the same maps the other meshes' points splat
  // into; one resolve reads both. Each choice holds until the views change.
  bool hybrid = false;
  // The hybrid's raster meshes drawn depth-tested into a D32 map array of
  // their own, one render pass per view as MVR draws, which the resolve reads
  // beside the points' maps (the nearer of the two); off: drawn into the
  // points' maps by atomic min from the fragment shader (the A/B of
  // docs/BENCHMARKS.md; the same shadows bit for bit either way).
  bool raster_depth_maps = true;
  // ... when the raster meshes cover at least this fraction of a view (the
  // model's estimate, HybridPlan::raster_texels over R²): their fill is 2-3x
  // cheaper depth-tested, but the resolve's second gather costs more than it
  // saves where they cover little (the demo's characters: 20.5 fps by atomic
  // min, 19.2 in depth maps). 0: depth maps whenever raster_depth_maps is on.
  float raster_depth_coverage = 0.1f;
  // The raster meshes (and MVR's with ShadowSettings::mvr_outlines) drawn at
  // the coarsest outline level within half a texel (points::choose_outline);
  // off: always the finest outline (the A/B of docs/BENCHMARKS.md).
  bool outline_levels = true;
  // How far a rasterized outline may lie from its mesh, in texels at the
  // mesh's nearest depth (points::choose_outline).
  float outline_texels = kOutlineTexels;
  HybridCosts costs;  // the model's per-device constants
  bool coherence_culling = true;
  float cull_cell = 1.0f;   // culling cell size in point spacings (rounded down to a power of two)
  uint32_t point_capacity = 1u << 20;  // points per level; grows (next frame) when a frame overflows
  bool grow_capacity = true;
  InitialCapacities initial_capacities;  // tests only
  // The most bytes of vertices one storage binding holds; 0: the device's
  // maxStorageBufferRange. A static mesh past it is rasterized into the
  // maps instead of made points (shadows/hybrid_raster.cpp). Tests lower it.
  uint64_t max_vertex_binding_bytes = 0;
  // With grow_capacity, a set's first generation has room for R^2 views'
  // worth of points (vir_points_detail.h, first_frame_points): a frame that
  // overflows is nondeterministic. Off: point_capacity (the growth test).
  bool first_frame_room = true;
  // Reuse points while geometry and light hold still; off makes them every
  // frame (the benchmark times generation, as if everything moved).
  bool cache_points = true;
  // With cache_points: keep the static points' splatted maps while the static
  // set, the views and the splat settings hold still, and each frame copy them
  // and splat only the dynamic points over the copy (vir_splat_static is then
  // skipped). Off splats every point every frame; the maps are the same bits.
  bool cache_static_maps = true;
  // The sampling-rate view of view 0 (the dissertation's Fig. 5.4): 0 off,
  // 1 basic (ideal / under / over), 2 oversampling as a ramp.
  uint32_t sampling_view = 0;
  float normal_offset_texels = 1.0f;   // replace the MVR biases: splatted depth has no raster bias
  float depth_bias = 0.001f;
  // The receiver moves towards each sample by this many texels x tan(angle).
  // Measured RMSE (docs/BENCHMARKS.md, "Tuning VIR"): 0.5 is best of 0-2 on
  // scene_2m (128 views, 1024^2: 0.0592 against 0.0607 at 1) and on scene_10k
  // (32 views, 1024^2: 0.0542 against 0.0559).
  float slope_bias_texels = 0.5f;
  // The resolve (shaders/shadow/resolve_vir.glsl) traces the V tests at every
  // resolve_stride-th pixel in x and y only (1: every pixel; 0: the image
  // height / 180, see resolve_stride() below). A pixel between
  // takes the bilinear blend of the four traced around it when the five lie
  // on one plane (inverse depths affine within resolve_same_surface,
  // relative) and the four differ by at most resolve_blend_spread, and is
  // traced itself otherwise. Penumbrae vary slowly, so most pixels blend;
  // silhouettes and contact shadows, where neighbours differ, are traced.
  uint32_t resolve_stride = 0;
  float resolve_blend_spread = 0.25f;
  float resolve_same_surface = 0.001f;
};

// Whether the light-plane lattice is used: it lays level 0 only, for the
// worst-case rate, in vir_generate.comp (the raster generator keeps the
// triangles' own grids).
inline bool uses_lattice(const VirSettings& vir) {
  return vir.lattice && vir.levels == 1 && !vir.centre_rate && vir.generator == PointGenerator::Compute;
}

// The stride the resolve traces at for an image `height` pixels high. Auto
// (0): every pixel below 270 rows (the accuracy tests' 320 x 180), every third
// from 270 rows (the bench's 480 x 270 grid, where strides 1-3 gave the same
// RMSE and bad pixels at 100 %, 38 % and 25 % of the resolve's time:
// docs/BENCHMARKS.md, "The VIR resolve's stride"), and one traced pixel per
// 1/180 of the height beyond 540 rows (960 x 540 traces every third, measured
// against every pixel in tests/render/vir_frame_cost_test.cpp), at most 8.
inline uint32_t resolve_stride(const VirSettings& vir, uint32_t height) {
  if (vir.resolve_stride > 0) return vir.resolve_stride;
  return height >= 270 ? std::clamp(height / 180, 3u, 8u) : 1u;
}

}  // namespace penumbra::points
