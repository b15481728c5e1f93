#pragma once
// A character (render::SkinnedCharacter: one skin, or one morphed node) as
// VIR's point sets see it. The characters that moved this frame share one
// set, "dynamic" (one generation however many walk); one that holds still
// gets a set of its own, "dynamic_<name>", made once when it stops and kept
// while it stays still, so a paused character costs nothing while others
// walk; one that left the frame (off-screen) costs nothing either, with the
// reason in the plan (VirPoints::set_inputs).
#include <cstdint>
#include <span>
#include <string>

namespace penumbra::points {

struct PointCharacter {
  std::string name;    // unique in the scene
  std::string hidden;  // why its draws left this frame (its set is kept, not read); empty: drawn
};

// The set a draw's triangles go to while its character holds still:
// "static" (its vertices do not move), "dynamic_<name>" (a skinned draw of
// character `character`) or "dynamic" (a skinned draw no character claims;
// also the set of every character that moved this frame).
inline std::string point_set_name(bool skinned, int32_t character, std::span<const PointCharacter> characters) {
  if (!skinned) return "static";
  if (character < 0 || static_cast<size_t>(character) >= characters.size()) return "dynamic";
  return "dynamic_" + characters[static_cast<size_t>(character)].name;
}

}  // namespace penumbra::points
