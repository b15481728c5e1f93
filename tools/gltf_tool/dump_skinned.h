#pragma once
// penumbra-gltf dump-skinned: world-space positions of every mesh primitive
// instance at given times, morph targets and skins applied (engine/anim, the
// CPU twin of the GPU skinning pass), as JSON.
#include <string>
#include <vector>

#include "core/result.h"
#include "scene/asset.h"

namespace penumbra::tools {

struct DumpSkinnedOptions {
  int animation = 0;  // clip index; ignored when the file has none
  std::vector<float> times;
};

// {"times":[...],"primitives":[{"node":n,"mesh":m,"primitive":p,"skinned":bool,
//   "positions_by_time":[[x0,y0,z0,x1,...],...]}]} with vertices in the order of
// the primitive's POSITION accessor and times clamped to the clip's range.
Result<std::string> dump_skinned_json(const scene::Asset& asset, const DumpSkinnedOptions& options);

}  // namespace penumbra::tools
