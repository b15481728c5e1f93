#include "render/mesh_shapes.h"

#include <cmath>
#include <numbers>

namespace penumbra::render {

MeshData make_plane(float size) {
  const float h = size * 0.5f;
  const glm::vec3 up{0.0f, 1.0f, 0.0f};
  MeshData mesh;
  mesh.vertices = {{{-h, 0.0f, -h}, up}, {{h, 0.0f, -h}, up}, {{h, 0.0f, h}, up}, {{-h, 0.0f, h}, up}};
  // Counter-clockwise seen from above (+Y).
  mesh.indices = {0, 2, 1, 0, 3, 2};
  return mesh;
}

MeshData make_cube() {
  MeshData mesh;
  // One face per axis direction; each face gets its own four vertices so the
  // normals stay flat.
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    // Two tangents spanning the face, chosen so (u, v, n) is right-handed.
    const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
    const glm::vec3 v = glm::cross(n, u);
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    const glm::vec3 c = n * 0.5f;
    mesh.vertices.push_back({c - 0.5f * u - 0.5f * v, n});
    mesh.vertices.push_back({c + 0.5f * u - 0.5f * v, n});
    mesh.vertices.push_back({c + 0.5f * u + 0.5f * v, n});
    mesh.vertices.push_back({c - 0.5f * u + 0.5f * v, n});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

MeshData make_sphere(uint32_t rings, uint32_t segments) {
  MeshData mesh;
  constexpr float pi = std::numbers::pi_v<float>;
  for (uint32_t r = 0; r <= rings; ++r) {
    const float theta = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (uint32_t s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
      mesh.vertices.push_back({n, n});
    }
  }
  const uint32_t row = segments + 1;
  for (uint32_t r = 0; r < rings; ++r) {
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = r * row + s, b = a + row;
      // Counter-clockwise seen from outside.
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
  return mesh;
}

Bounds mesh_bounds(const MeshData& mesh) {
  Bounds bounds;
  if (mesh.vertices.empty()) return bounds;
  bounds.min = bounds.max = mesh.vertices.front().position;
  for (const Vertex& v : mesh.vertices) {
    bounds.min = glm::min(bounds.min, v.position);
    bounds.max = glm::max(bounds.max, v.position);
  }
  return bounds;
}

}  // namespace penumbra::render
