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

}  // namespace penumbra::contentgen
