// The shape-dense ladder (`--ladder shape`, files scene_<size>_shape.glb).
//
// The synthetic ladder reaches its triangle counts by gridding flat faces, so
// most of its triangles are planar and any planar-outline trick wins on them.
// This scene gets its density from shape instead: a crowd of skinned
// characters at several subdivision levels, OpenSubdiv rocks and a cliff with
// displacement, a heightfield terrain with relief at every scale down to a few
// centimetres, and grass blades and bent cards. Everything is deterministic
// (integer-hash noise and the caller's seeded generator; no std distributions).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "occluders.h"
#include "scene_writer.h"

namespace penumbra::contentgen {

inline constexpr int kCrowdSize = 6;

// Where a target's triangles go. Every field follows from the target and the cage.
struct ShapeBudget {
  int crowd_level = 1;          // the finest body level; the crowd uses it, one and two below (at least 1)
  std::vector<int> rock_levels; // per rock, in layout order (the cliff first)
  int cards = 0;                // bent foliage cards
  int blades = 0;               // grass blades
  int terrain_cells = 2;        // per side of the 40 m heightfield
  size_t crowd = 0, rocks = 0, grass = 0, terrain = 0;
  size_t total() const { return crowd + rocks + grass + terrain; }
};

// The body level of crowd member i (0-based) for a finest level L.
int crowd_member_level(int finest, int member);

// Crowd about 35 %, rocks 30 %, grass 12 %, the terrain the rest (its grid makes the total fine-grained).
ShapeBudget plan_shape_scene(size_t target, size_t cage_quads);

// The terrain's height at (x, z) in metres: what the characters, rocks and grass stand on.
float terrain_height(float x, float z);

// The terrain (first, material 0), the rocks and the cliff (material 2), the grass and the cards (material 3).
std::vector<StaticObject> make_shape_statics(const ShapeBudget& budget, uint32_t seed);

// The crowd: kCrowdSize characters standing on the terrain; `body` indexes the levels
// crowd_level, crowd_level - 1, ... (distinct levels only, finest first).
std::vector<Character> make_crowd(const ShapeBudget& budget, uint32_t seed, std::vector<int>& body_levels);

}  // namespace penumbra::contentgen
