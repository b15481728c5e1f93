#include "render/mesh_outline.h"

#include <cmath>

#include <meshoptimizer.h>

namespace penumbra::render {

MeshOutline mesh_outline(const MeshData& mesh, float relative_error) {
  MeshOutline outline;
  outline.indices = mesh.indices;
  if (mesh.vertices.empty() || mesh.indices.size() < 6) return outline;
  std::vector<uint32_t> simplified(mesh.indices.size());
  float error = 0.0f;
  // Target 0 triangles: as far as the error allows. meshoptimizer welds
  // vertices that share a position (seams of split normals), so a box whose
  // faces have their own vertices still collapses along its edges.
  const size_t count = meshopt_simplify(simplified.data(), mesh.indices.data(), mesh.indices.size(),
                                        &mesh.vertices[0].position.x, mesh.vertices.size(), sizeof(Vertex), 0,
                                        relative_error, 0, &error);
  if (count == 0 || count >= mesh.indices.size()) return outline;
  simplified.resize(count);
  outline.indices = std::move(simplified);
  outline.error = error * meshopt_simplifyScale(&mesh.vertices[0].position.x, mesh.vertices.size(), sizeof(Vertex));
  return outline;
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
