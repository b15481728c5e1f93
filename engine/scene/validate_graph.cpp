// Nodes and scenes: transforms (a matrix is decomposed into TRS and kept),
// references, and the shape of the graph. The node graph must be a forest:
// one parent at most, no cycles, and every scene node a root.
#include <cmath>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

std::string node_name(size_t i) { return "nodes[" + std::to_string(i) + "]"; }

template <size_t N>
std::array<float, N> finite_array(const ImportContext& ctx, const std::vector<double>& v, const std::string& where) {
  if (v.size() != N) ctx.fail(where, "has " + std::to_string(v.size()) + " numbers, expected " + std::to_string(N));
  std::array<float, N> out{};
  for (size_t i = 0; i < N; ++i) {
    out[i] = static_cast<float>(v[i]);
    if (!std::isfinite(out[i])) ctx.fail(where, "element " + std::to_string(i) + " is not finite");
  }
  return out;
}

void check_index(const ImportContext& ctx, int index, size_t size, const std::string& where, const char* what) {
  if (index != -1 && (index < 0 || size_t(index) >= size))
    ctx.fail(where, std::string(what) + " " + std::to_string(index) + " does not exist");
}

// TRS of a column-major matrix whose last row is (0, 0, 0, 1). Shear, if
// any, is lost; `matrix` keeps the exact original.
void decompose(const glm::mat4& m, Node& node) {
  node.translation = glm::vec3(m[3]);
  glm::mat3 basis(m);
  glm::vec3 scale(glm::length(basis[0]), glm::length(basis[1]), glm::length(basis[2]));
  if (glm::determinant(basis) < 0.0f) scale.x = -scale.x;
  node.scale = scale;
  if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f) return;  // rotation undefined: keep identity
  basis[0] /= scale.x;
  basis[1] /= scale.y;
  basis[2] /= scale.z;
  node.rotation = glm::normalize(glm::quat_cast(basis));
}

void read_transform(const ImportContext& ctx, const tinygltf::Node& src, Node& node, const std::string& where) {
  if (!src.matrix.empty()) {
    const auto v = finite_array<16>(ctx, src.matrix, where + ".matrix");
    glm::mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = v[size_t(c * 4 + r)];
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
      ctx.fail(where + ".matrix", "is not affine (last row must be 0, 0, 0, 1)");
    node.matrix = m;
    decompose(m, node);
    return;
  }
  if (!src.translation.empty()) {
    const auto t = finite_array<3>(ctx, src.translation, where + ".translation");
    node.translation = {t[0], t[1], t[2]};
  }
  if (!src.rotation.empty()) {
    const auto r = finite_array<4>(ctx, src.rotation, where + ".rotation");
    glm::quat q(r[3], r[0], r[1], r[2]);  // glTF stores x, y, z, w
    const float len = glm::length(q);
    // The Khronos validator's tolerance for a unit quaternion (its
    // ROTATION_NON_UNIT, an error); within it, normalized without a word.
    constexpr float kUnitTolerance = 0.00769f;
    if (std::fabs(len - 1.0f) > kUnitTolerance)
      ctx.fail(where + ".rotation", "is not a unit quaternion (length " + std::to_string(len) + ")");
    node.rotation = q / len;
  }
  if (!src.scale.empty()) {
    const auto s = finite_array<3>(ctx, src.scale, where + ".scale");
    node.scale = {s[0], s[1], s[2]};
  }
}

int light_reference(const ImportContext& ctx, const tinygltf::Node& src, const std::string& where) {
  const auto ext = src.extensions.find("KHR_lights_punctual");
  if (ext == src.extensions.end()) return kNone;
  const tinygltf::Value& light = ext->second.Get("light");
  if (!light.IsInt()) ctx.fail(where + ".extensions.KHR_lights_punctual.light", "missing or not an integer");
  const int index = light.Get<int>();
  check_index(ctx, index, ctx.model.lights.size(), where + ".extensions.KHR_lights_punctual.light", "light");
  if (index < 0) ctx.fail(where + ".extensions.KHR_lights_punctual.light", "light " + std::to_string(index) + " does not exist");
  return index;
}

}  // namespace

void import_nodes(const ImportContext& ctx, Asset& asset) {
  const auto& m = ctx.model;
  asset.nodes.resize(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const auto& src = m.nodes[i];
    Node& node = asset.nodes[i];
    const std::string where = node_name(i);
    node.name = src.name;
    read_transform(ctx, src, node, where);
    check_index(ctx, src.mesh, m.meshes.size(), where + ".mesh", "mesh");
    check_index(ctx, src.skin, m.skins.size(), where + ".skin", "skin");
    check_index(ctx, src.camera, m.cameras.size(), where + ".camera", "camera");
    node.mesh = src.mesh;
    node.skin = src.skin;
    node.camera = src.camera;
    node.light = light_reference(ctx, src, where);
    if (src.skin >= 0 && src.mesh < 0) ctx.warn(where + ".skin", "a skin on a node without a mesh has no effect");
    for (size_t w = 0; w < src.weights.size(); ++w) {
      node.morph_weights.push_back(static_cast<float>(src.weights[w]));
      if (!std::isfinite(node.morph_weights.back())) ctx.fail(where + ".weights[" + std::to_string(w) + "]", "is not finite");
    }
    for (size_t c = 0; c < src.children.size(); ++c) {
      const int child = src.children[c];
      const std::string cwhere = where + ".children[" + std::to_string(c) + "]";
      if (child < 0 || size_t(child) >= m.nodes.size()) ctx.fail(cwhere, "node " + std::to_string(child) + " does not exist");
      if (size_t(child) == i) ctx.fail(cwhere, "node " + std::to_string(child) + " is its own child");
      Node& target = asset.nodes[size_t(child)];
      if (target.parent != kNone)
        ctx.fail(cwhere, "node " + std::to_string(child) + " already has parent node " + std::to_string(target.parent));
      target.parent = int(i);
      node.children.push_back(child);
    }
  }
  // With one parent each, a cycle is a parent chain longer than the node count.
  for (size_t i = 0; i < asset.nodes.size(); ++i) {
    size_t steps = 0;
    for (int p = asset.nodes[i].parent; p != kNone; p = asset.nodes[size_t(p)].parent)
      if (++steps > asset.nodes.size()) ctx.fail(node_name(i), "is part of a cycle of parent/child links");
  }

  if (m.defaultScene != -1 && (m.defaultScene < 0 || size_t(m.defaultScene) >= m.scenes.size()))
    ctx.fail("scene", "scene " + std::to_string(m.defaultScene) + " does not exist");
  for (size_t s = 0; s < m.scenes.size(); ++s)
    for (size_t k = 0; k < m.scenes[s].nodes.size(); ++k) {
      const int n = m.scenes[s].nodes[k];
      const std::string where = "scenes[" + std::to_string(s) + "].nodes[" + std::to_string(k) + "]";
      if (n < 0 || size_t(n) >= m.nodes.size()) ctx.fail(where, "node " + std::to_string(n) + " does not exist");
      if (asset.nodes[size_t(n)].parent != kNone)
        ctx.fail(where, "node " + std::to_string(n) + " is not a root (its parent is node " + std::to_string(asset.nodes[size_t(n)].parent) + ")");
    }
  const int scene = m.defaultScene >= 0 ? m.defaultScene : (m.scenes.empty() ? -1 : 0);
  if (scene >= 0) {
    asset.scene_roots = m.scenes[size_t(scene)].nodes;
  } else {
    for (size_t i = 0; i < asset.nodes.size(); ++i)
      if (asset.nodes[i].parent == kNone) asset.scene_roots.push_back(int(i));
  }
}

}  // namespace penumbra::scene::detail
