#pragma once
// Procedural meshes for the built-in scene: a ground plane and a few shapes.
// Vertices are position + normal (the layout of PENUMBRA_VERTEX_STRIDE).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace penumbra::render {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 24, "Vertex must match PENUMBRA_VERTEX_STRIDE");

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
};

// Square in the XZ plane centred at the origin, normal +Y, side `size`.
MeshData make_plane(float size);
// Axis-aligned cube centred at the origin with flat normals, side 1.
MeshData make_cube();
// UV sphere of radius 1 with smooth normals.
MeshData make_sphere(uint32_t rings, uint32_t segments);

// Axis-aligned bounds of a mesh's positions.
struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};
Bounds mesh_bounds(const MeshData& mesh);
inline glm::vec3 bounds_centre(const Bounds& b) { return 0.5f * (b.min + b.max); }
inline glm::vec3 bounds_half_extent(const Bounds& b) { return 0.5f * (b.max - b.min); }

}  // namespace penumbra::render
