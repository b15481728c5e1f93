#include "render/mesh_outline.h"

#include <cmath>
#include <iterator>

#include <meshoptimizer.h>

namespace penumbra::render {

namespace {

// `from` (indices into the mesh's vertices) simplified to within
// relative_error; `from` itself when that saves nothing.
MeshOutline simplify(const MeshData& mesh, const std::vector<uint32_t>& from, float relative_error) {
  MeshOutline outline;
  outline.indices = from;
  if (mesh.vertices.empty() || from.size() < 6) return outline;
  std::vector<uint32_t> simplified(from.size());
  float error = 0.0f;
  // Target 0 triangles: as far as the error allows. meshoptimizer welds
  // vertices that share a position (seams of split normals), so a box whose
  // faces have their own vertices still collapses along its edges.
  const size_t count = meshopt_simplify(simplified.data(), from.data(), from.size(), &mesh.vertices[0].position.x,
                                        mesh.vertices.size(), sizeof(Vertex), 0, relative_error, 0, &error);
  if (count == 0 || count >= from.size()) return outline;
  simplified.resize(count);
  outline.indices = std::move(simplified);
  // meshoptimizer's error is a quadric estimate: on a relief it fell up to
  // 1.37x short of the vertices' true distance (OutlineLevels test), so the
  // stated error carries a margin of 1.5.
  constexpr float kEstimateMargin = 1.5f;
  outline.error = kEstimateMargin * error *
                  meshopt_simplifyScale(&mesh.vertices[0].position.x, mesh.vertices.size(), sizeof(Vertex));
  return outline;
}

}  // namespace

MeshOutline mesh_outline(const MeshData& mesh, float relative_error) {
  return simplify(mesh, mesh.indices, relative_error);
}

std::vector<MeshOutline> mesh_outlines(const MeshData& mesh) {
  std::vector<MeshOutline> levels{mesh_outline(mesh, kOutlineErrors[0])};
  for (size_t k = 1; k < std::size(kOutlineErrors); ++k) {
    MeshOutline next = simplify(mesh, levels.back().indices, kOutlineErrors[k]);
    if (10 * next.indices.size() > 9 * levels.back().indices.size()) continue;  // not worth a level
    next.error += levels.back().error;  // each step's error is measured from the level before
    levels.push_back(std::move(next));
  }
  // The simplifier leaves its triangles in no useful order; ordered for the
  // post-transform vertex cache, the raster pass ran 5-25 % faster on
  // lavapipe (the shape-dense 2 M scene, 512², V = 128, one run).
  for (MeshOutline& level : levels)
    if (level.indices.size() < mesh.indices.size())
      meshopt_optimizeVertexCache(level.indices.data(), level.indices.data(), level.indices.size(), mesh.vertices.size());
  return levels;
}

glm::vec3 axis_projected_areas(const MeshData& mesh) {
  glm::dvec3 sum(0.0);
  if (mesh.vertices.empty()) return glm::vec3(0.0f);
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const glm::dvec3 a = mesh.vertices.at(mesh.indices[i]).position;
    const glm::dvec3 b = mesh.vertices.at(mesh.indices[i + 1]).position;
    const glm::dvec3 c = mesh.vertices.at(mesh.indices[i + 2]).position;
    sum += 0.5 * glm::abs(glm::cross(b - a, c - a));  // area × |n| per axis
  }
  return glm::vec3(sum);
}

}  // namespace penumbra::render
