// Plain geometry containers shared by the content generator's stages.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace penumbra::contentgen {

// An indexed triangle mesh; the skinning arrays are empty for static meshes.
struct MeshData {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::array<uint8_t, 4>> joints;  // JOINTS_0, indices into the skin's joint list
  std::vector<glm::vec4> weights;              // WEIGHTS_0, sum to 1
  std::vector<uint32_t> indices;               // triangles, counter-clockwise from outside

  size_t triangle_count() const { return indices.size() / 3; }
};

// Area-weighted smooth vertex normals from the triangles (unit length; +Y where degenerate).
void compute_smooth_normals(MeshData& mesh);

}  // namespace penumbra::contentgen
