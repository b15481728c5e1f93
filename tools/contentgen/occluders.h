// Static geometry: the ground receiver and the occluders (thin ones: a fence
// and a blade; closed ones: boxes and pillars), tessellated by one factor so
// that the scene's triangle count can be dialled in.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh.h"

namespace penumbra::contentgen {

struct StaticObject {
  MeshData mesh;          // in the node's local frame
  glm::vec3 translation;  // the node's placement
  float yaw = 0.0f;       // rotation about +Y, radians
  int material = 0;       // 0 ground, 1 occluder
};

// Triangles of the occluders at tessellation factor k (>= 1), without building them.
size_t occluder_triangle_count(int k);
// Triangles of the ground at g x g cells.
inline size_t ground_triangle_count(int g) { return 2 * static_cast<size_t>(g) * static_cast<size_t>(g); }

// The ground (first) and the occluders; exactly the counts above.
std::vector<StaticObject> make_static_objects(int k, int ground_cells);

}  // namespace penumbra::contentgen
