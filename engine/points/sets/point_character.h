#pragma once
// A character (render::SkinnedCharacter: one skin, or one morphed node) as
// VIR's point sets see it. Each character's skinned draws make a point set of
// their own, "dynamic_<name>", made again only when its pose changed: a
// paused character keeps its points while another walks, and one that left
// the frame (off-screen) costs nothing, with the reason in the plan.
#include <cstdint>
#include <span>
#include <string>

namespace penumbra::points {

struct PointCharacter {
  std::string name;    // unique in the scene
  std::string hidden;  // why its draws left this frame (its set is kept, not read); empty: drawn
};

// The point set a draw's triangles go to: "static" (its vertices do not
// move), "dynamic_<name>" (a skinned draw of character `character`) or
// "dynamic" (a skinned draw no character claims).
inline std::string point_set_name(bool skinned, int32_t character, std::span<const PointCharacter> characters) {
  if (!skinned) return "static";
  if (character < 0 || static_cast<size_t>(character) >= characters.size()) return "dynamic";
  return "dynamic_" + characters[static_cast<size_t>(character)].name;
}

}  // namespace penumbra::points
