#include "dump_skinned.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "anim/clip.h"
#include "anim/hierarchy.h"
#include "anim/skinning.h"

namespace penumbra::tools {

Result<std::string> dump_skinned_json(const scene::Asset& asset, const DumpSkinnedOptions& options) {
  const bool animated = !asset.animations.empty();
  if (animated && (options.animation < 0 || options.animation >= static_cast<int>(asset.animations.size())))
    return Error{asset.source_name + ": --anim " + std::to_string(options.animation) + ": the file has " +
                 std::to_string(asset.animations.size()) + " animations"};
  const anim::HierarchyOrder order = anim::make_hierarchy_order(asset);

  nlohmann::json primitives = nlohmann::json::array();
  struct Instance { int node; int mesh; int primitive; };
  std::vector<Instance> instances;
  for (int n = 0; n < static_cast<int>(asset.nodes.size()); ++n) {
    const int mesh = asset.nodes[n].mesh;
    if (mesh == scene::kNone) continue;
    for (int p = 0; p < static_cast<int>(asset.meshes[mesh].primitives.size()); ++p) instances.push_back({n, mesh, p});
  }
  std::vector<nlohmann::json> by_time(instances.size(), nlohmann::json::array());

  nlohmann::json times = nlohmann::json::array();
  std::vector<anim::NodePose> poses;
  std::vector<glm::mat4> world;
  std::vector<glm::vec3> positions;
  for (float requested : options.times) {
    float t = requested;
    if (animated) {
      const scene::Animation& clip = asset.animations[options.animation];
      t = std::clamp(requested, clip.start_time, clip.end_time);
      anim::sample_animation(asset, options.animation, t, poses);
    } else {
      anim::reset_poses(asset, poses);
    }
    times.push_back(t);
    anim::compute_world_matrices(order, poses, world);
    for (size_t i = 0; i < instances.size(); ++i) {
      anim::world_positions_of_primitive(asset, instances[i].node, instances[i].primitive, poses, world, positions);
      const scene::Primitive& prim = asset.meshes[instances[i].mesh].primitives[instances[i].primitive];
      // Back to the POSITION accessor's order where flat normals un-shared vertices.
      std::vector<glm::vec3> ordered = positions;
      if (!prim.source_vertex.empty()) {
        ordered.assign(prim.source_vertex_count, glm::vec3(0.0f));
        for (size_t v = 0; v < prim.source_vertex.size(); ++v) ordered[prim.source_vertex[v]] = positions[v];
      }
      nlohmann::json flat = nlohmann::json::array();
      for (const glm::vec3& p : ordered) flat.insert(flat.end(), {p.x, p.y, p.z});
      by_time[i].push_back(std::move(flat));
    }
  }
  for (size_t i = 0; i < instances.size(); ++i) {
    const scene::Node& node = asset.nodes[instances[i].node];
    primitives.push_back({{"node", instances[i].node},
                          {"mesh", instances[i].mesh},
                          {"primitive", instances[i].primitive},
                          {"skinned", node.skin != scene::kNone},
                          {"positions_by_time", std::move(by_time[i])}});
  }
  nlohmann::json out = {{"times", times}, {"primitives", primitives}};
  return out.dump();
}

}  // namespace penumbra::tools
