#pragma once
// What VIR's hybrid (points/hybrid/raster_or_points.h) needs to know of a mesh to
// price rasterizing it against turning it into points, made once when the
// mesh is uploaded:
//
// - its raster outlines: the same surface in as few triangles as keep it
//   within a tolerance far below any shadow texel (meshoptimizer's
//   simplifier), and coarser levels of it for maps whose texels are bigger.
//   A gridded plane, a box of gridded faces or a wall becomes the handful of
//   triangles that tile its outline; a curved mesh keeps its shape down to
//   the level's error. Rasterizing an outline instead of the mesh costs the
//   same texels and far fewer triangles.
// - its projected areas along the object axes (Σ area·|n_axis|), from which
//   the area it covers seen along any direction is bounded.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/mesh_shapes.h"

namespace penumbra::render {

struct MeshOutline {
  // Indices into the mesh's own vertices; the mesh's indices themselves when
  // simplifying saved nothing.
  std::vector<uint32_t> indices;
  float error = 0.0f;  // the largest distance from the mesh's surface, in its units (meshoptimizer's estimate x 1.5)
};

// Simplifies to within `relative_error` of the mesh's extent (1e-5: 0.5 mm on
// a 50 m ground). Positions only: normals do not change depth.
MeshOutline mesh_outline(const MeshData& mesh, float relative_error = 1e-5f);

// The outline at every relative error of kOutlineErrors, finest first, each
// simplified from the one before (so its error is at most the sum of the
// steps'); a level that would save under a tenth of the triangles of the
// one before is left out. The hybrid draws the coarsest whose error is a
// fraction of a texel at the mesh (points::choose_outline): a curved mesh
// whose relief is finer than the maps resolve rasterizes as the few
// triangles the maps can tell apart.
inline constexpr float kOutlineErrors[] = {1e-5f, 1e-4f, 2.5e-4f, 5e-4f, 1e-3f, 2e-3f};
std::vector<MeshOutline> mesh_outlines(const MeshData& mesh);

// Σ over triangles of area × |normal.x|, |normal.y|, |normal.z| (object space).
// The area seen along a unit direction d is at most dot(result, abs(d)), and
// equal to it for surfaces made of axis-aligned planes.
glm::vec3 axis_projected_areas(const MeshData& mesh);

}  // namespace penumbra::render
