// Catmull-Clark refinement of the cage with OpenSubdiv Far: positions and the
// dense joint weights are refined as primvars, then each vertex keeps its four
// largest influences (renormalized) and the quads are split into triangles.
#pragma once

#include "cage.h"
#include "mesh.h"

namespace penumbra::contentgen {

// Quads after `level` uniform refinements of a cage with `cage_quads` quads.
inline size_t refined_triangle_count(size_t cage_quads, int level) {
  return cage_quads * (size_t{1} << (2 * level)) * 2;
}

MeshData subdivide_cage(const Cage& cage, int level);

// Catmull-Clark refinement of a closed static quad mesh (positions only; smooth normals).
MeshData subdivide_quads(const std::vector<glm::vec3>& positions, const std::vector<std::array<int, 4>>& quads,
                         int level);

}  // namespace penumbra::contentgen
