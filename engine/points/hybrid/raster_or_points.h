#pragma once
// VIR's hybrid (docs/ARCHITECTURE.md, "Raster or points"): each mesh is
// either rasterized into the V maps or turned into points and splatted,
// whichever a cost model says is cheaper for this light's views.
//
// Rasterizing costs every triangle once per view, plus every texel it
// covers. Points cost every triangle once (generation) and then every point
// once per view; a mesh's points follow the texels it covers, not its
// triangles. So a few big triangles (a wall, the ground drawn as its
// outline) rasterize for almost nothing, and a dense mesh of sub-texel
// triangles is cheaper as points as soon as there are several views.
//
// The constants are per device: HybridCosts' defaults are lavapipe's, from
// penumbra-bench's pass times (docs/BENCHMARKS.md, "Raster or points");
// another device fits its own with `penumbra-bench --fit-costs FILE` and
// loads them with `--vir-costs FILE` (points/hybrid/hybrid_costs.h).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace penumbra::points {

// Nanoseconds per unit of work on one device.
struct HybridCosts {
  double raster_triangle_view = 60.0;  // one triangle through one view's vertex stage and setup
  // One covered texel of one view: 12-22 ns by atomic min, 4-8 ns depth-tested
  // (VirSettings::raster_depth_maps, the default). Kept at 13: at 8 the model
  // chose the same split on every shape-dense ladder configuration.
  double raster_texel = 13.0;
  double point_view = 15.0;            // one point splatted into one view (the fully parallel splat)
  // One triangle through point generation: measured 1.5-1.8 us before the
  // fast pass and 0.21-0.53 us with it (docs/BENCHMARKS.md). Kept at the old
  // price: at the true one the model sends meshes to points at low R, where
  // their conservative rim costs accuracy (RMSE 1.15x MVR's at 8 views, 256^2,
  // the bench's quick scene); the model prices time, not error (issue #17).
  double generate_triangle = 1500.0;
  double generate_point = 150.0;       // one point appended (and culled) by generation
  double points_per_texel = 2.6;       // points one covered texel costs at density 1.5 (VirLatticeTest: 2.4-2.5)
};

// A mesh's raster outlines, finest first (render/mesh_outline.h): each
// level's triangles and its largest distance from the mesh (object units).
inline constexpr size_t kOutlineLevels = 6;
struct OutlineLevels {
  uint32_t count = 1;  // levels made (1: the finest only)
  std::array<uint32_t, kOutlineLevels> triangles{};
  std::array<float, kOutlineLevels> error{};
};

// What the model knows of one draw.
struct MeshFootprint {
  uint64_t triangles = 0;          // as points (every triangle is sampled)
  uint64_t raster_triangles = 0;   // as rasterized: the mesh's outline (render/mesh_outline.h)
  glm::vec3 axis_areas{0.0f};      // object-space Σ area·|n| per axis (render/mesh_outline.h)
  glm::mat4 model{1.0f};
  glm::vec3 centre{0.0f};          // of its bounds, in the views' space
};

// How far a rasterized outline may lie from the mesh by default
// (VirSettings::outline_texels), in texels at the mesh's nearest depth. Half
// a texel moves a map's edge by no more than the rasterizer's own coverage
// rule does (a texel is in or out by its centre) and its depth by half the
// receivers' normal offset (a texel). On the shape-dense 2 M scene at V = 128
// it halved VIR's time against a quarter texel with the RMSE the same to
// four digits (docs/BENCHMARKS.md, "The outlines' tolerance").
inline constexpr float kOutlineTexels = 0.5f;

// What the model knows of the views: one view stands for all V (the views
// of one area light look the same way from nearby points).
struct HybridViews {
  glm::vec3 eye{0.0f};     // in the same space as MeshFootprint::centre
  glm::vec3 axis{0.0f, 0.0f, -1.0f};
  float texel_per_depth = 0.0f;  // ShadowView::eye.w: world size of a texel per unit of depth
  float near = 0.0f;
  uint32_t resolution = 0;
  uint32_t count = 0;      // V
  float outline_texels = kOutlineTexels;  // how far an outline may lie from its mesh
};

struct MeshPrice {
  double texels = 0.0;     // covered per view, both faces (an estimate, at most R²)
  double raster_ns = 0.0;
  double points_ns = 0.0;
  bool raster() const { return raster_ns <= points_ns; }
};

MeshPrice price_mesh(const MeshFootprint& mesh, const HybridViews& views, const HybridCosts& costs);

// The coarsest outline level whose error, scaled by the model matrix, stays
// within views.outline_texels of the texel at the nearest depth of the
// draw's world box (centre, half extent) from the views' eye.
uint32_t choose_outline(const OutlineLevels& levels, const glm::mat4& model, glm::vec3 centre, glm::vec3 half_extent,
                        const HybridViews& views);

// One choice per mesh: true where it is rasterized.
std::vector<uint8_t> choose_raster(std::span<const MeshFootprint> meshes, const HybridViews& views,
                                   const HybridCosts& costs);

}  // namespace penumbra::points
