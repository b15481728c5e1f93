// JSON nesting depth, measured before any parser runs: tinygltf's and
// nlohmann's parsers recurse per level, so deep `extras` overflow the stack.
#include "scene/import_passes.h"

namespace penumbra::scene::detail {

uint32_t json_depth(std::span<const uint8_t> json, uint32_t limit) {
  // A scan, not a parse: it only has to know when a bracket is inside a string.
  uint32_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (uint8_t c : json) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
      if (deepest > limit) return deepest;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

}  // namespace penumbra::scene::detail
