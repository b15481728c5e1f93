// The coarse control cage of the humanoid: closed quad boxes for the torso,
// head, upper/lower arms and legs, in the bind pose (metres, Y up, facing +Z),
// with a dense skin weight per joint on every cage vertex.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "skeleton.h"

namespace penumbra::contentgen {

using JointWeights = std::array<float, kJointCount>;

struct Cage {
  std::vector<glm::vec3> positions;
  std::vector<JointWeights> weights;   // per vertex, sums to 1
  std::vector<std::array<int, 4>> quads;  // counter-clockwise seen from outside
};

Cage make_humanoid_cage();

}  // namespace penumbra::contentgen
