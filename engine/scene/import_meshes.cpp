// Meshes: attributes decoded into the Primitive arrays, indices widened,
// morph targets, skin weights renormalized where an exporter got them
// slightly wrong, and flat normals generated where the file has none.
#include <cmath>

#include "scene/accessor_decode.h"
#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

template <class V>
std::vector<V> to_vectors(const std::vector<float>& f) {
  constexpr size_t n = sizeof(V) / sizeof(float);
  std::vector<V> out(f.size() / n);
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t c = 0; c < n; ++c) out[i][int(c)] = f[i * n + c];
  return out;
}

// Integer texcoords, colours and weights must be normalized (glTF 2.0, 3.7.2.1).
void expect_normalized_ints(const ImportContext& ctx, int index, const std::string& where) {
  const auto& a = ctx.model.accessors[size_t(index)];
  if (a.componentType != kFloat && !a.normalized) ctx.fail(where, "accessor " + std::to_string(index) + " must be normalized");
}

Topology topology_of(const ImportContext& ctx, int mode, const std::string& where) {
  if (mode < 0 || mode > 6) ctx.fail(where + ".mode", std::to_string(mode) + " is not a glTF primitive mode");
  return static_cast<Topology>(mode);
}

void read_influences(const ImportContext& ctx, const std::map<std::string, int>& attrs, Primitive& p, const std::string& where) {
  for (uint32_t set = 0; set < 2; ++set) {
    const std::string j = "JOINTS_" + std::to_string(set), w = "WEIGHTS_" + std::to_string(set);
    const auto ji = attrs.find(j), wi = attrs.find(w);
    if (ji == attrs.end() && wi == attrs.end()) break;
    if (ji == attrs.end() || wi == attrs.end()) ctx.fail(where + ".attributes", j + " and " + w + " must come together");
    expect_accessor(ctx, ji->second, where + ".attributes." + j, TINYGLTF_TYPE_VEC4, {kUByte, kUShort});
    expect_accessor(ctx, wi->second, where + ".attributes." + w, TINYGLTF_TYPE_VEC4, {kFloat, kUByte, kUShort});
    expect_normalized_ints(ctx, wi->second, where + ".attributes." + w);
    const auto joints = read_uints(ctx, ji->second, where + ".attributes." + j);
    const auto weights = read_floats(ctx, wi->second, where + ".attributes." + w);
    p.joints.resize(p.positions.size());
    p.weights.resize(p.positions.size());
    for (size_t v = 0; v < p.positions.size(); ++v)
      for (size_t c = 0; c < 4; ++c) {
        p.joints[v][set * 4 + c] = static_cast<uint16_t>(joints[v * 4 + c]);
        p.weights[v][set * 4 + c] = weights[v * 4 + c];
        if (weights[v * 4 + c] < 0.0f) ctx.fail(where + ".attributes." + w, "vertex " + std::to_string(v) + " has a negative weight");
      }
    p.influence_count = (set + 1) * 4;
  }
  size_t renormalized = 0;
  for (auto& w : p.weights) {
    float sum = 0.0f;
    for (float x : w) sum += x;
    if (std::fabs(sum - 1.0f) <= 1e-3f) continue;
    if (sum <= 0.0f) ctx.fail(where + ".attributes.WEIGHTS_0", "a vertex has all weights zero");
    for (float& x : w) x /= sum;
    ++renormalized;
  }
  if (renormalized) ctx.warn(where + ".attributes.WEIGHTS_0", std::to_string(renormalized) + " vertices' weights did not sum to 1; renormalized");
}

// Triangle corners as vertex indices, strips and fans unrolled.
std::vector<uint32_t> triangle_corners(const Primitive& p) {
  std::vector<uint32_t> seq = p.indices;
  if (seq.empty()) {
    seq.resize(p.positions.size());
    for (size_t i = 0; i < seq.size(); ++i) seq[i] = uint32_t(i);
  }
  if (p.topology == Topology::Triangles) return std::vector<uint32_t>(seq.begin(), seq.begin() + long(seq.size() / 3 * 3));
  std::vector<uint32_t> out;
  for (size_t i = 2; i < seq.size(); ++i) {
    if (p.topology == Topology::TriangleFan) out.insert(out.end(), {seq[0], seq[i - 1], seq[i]});
    else if (i % 2 == 0) out.insert(out.end(), {seq[i - 2], seq[i - 1], seq[i]});
    else out.insert(out.end(), {seq[i - 1], seq[i - 2], seq[i]});  // keep winding
  }
  return out;
}

template <class T>
void expand(std::vector<T>& values, const std::vector<uint32_t>& corners) {
  if (values.empty()) return;
  std::vector<T> out;
  out.reserve(corners.size());
  for (uint32_t c : corners) out.push_back(values[c]);
  values = std::move(out);
}

// "When normals are not specified, client implementations MUST calculate flat
// normals": every triangle gets its own three vertices (other attributes and
// morph targets duplicated alike), the result is a non-indexed triangle list.
void generate_flat_normals(Primitive& p) {
  p.source_vertex_count = static_cast<uint32_t>(p.positions.size());
  const bool identity = p.indices.empty() && p.topology == Topology::Triangles && p.positions.size() % 3 == 0;
  if (!identity) {
    const auto corners = triangle_corners(p);
    expand(p.positions, corners);
    expand(p.tangents, corners);
    expand(p.texcoords0, corners);
    expand(p.colors0, corners);
    expand(p.joints, corners);
    expand(p.weights, corners);
    for (auto& t : p.targets) {
      expand(t.positions, corners);
      expand(t.normals, corners);
      expand(t.tangents, corners);
    }
    p.indices.clear();
    p.topology = Topology::Triangles;
    p.source_vertex = corners;
  }
  p.normals.resize(p.positions.size());
  for (size_t t = 0; t + 2 < p.positions.size(); t += 3) {
    const glm::vec3 n = glm::cross(p.positions[t + 1] - p.positions[t], p.positions[t + 2] - p.positions[t]);
    const float len = glm::length(n);
    const glm::vec3 unit = len > 1e-20f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);  // degenerate: any unit vector
    p.normals[t] = p.normals[t + 1] = p.normals[t + 2] = unit;
  }
  p.normals_generated = true;
}

void read_targets(const ImportContext& ctx, const tinygltf::Primitive& src, Primitive& p, const std::string& where) {
  for (size_t t = 0; t < src.targets.size(); ++t) {
    MorphTarget target;
    for (const auto& [name, index] : src.targets[t]) {
      const std::string w = where + ".targets[" + std::to_string(t) + "]." + name;
      const auto& a = accessor_at(ctx, index, w);
      if (a.count != p.positions.size()) ctx.fail(w, "accessor " + std::to_string(index) + " count " + std::to_string(a.count) + " differs from POSITION's " + std::to_string(p.positions.size()));
      if (name != "POSITION" && name != "NORMAL" && name != "TANGENT") continue;
      expect_accessor(ctx, index, w, TINYGLTF_TYPE_VEC3, {});
      auto values = to_vectors<glm::vec3>(read_floats(ctx, index, w));
      (name == "POSITION" ? target.positions : name == "NORMAL" ? target.normals : target.tangents) = std::move(values);
    }
    p.targets.push_back(std::move(target));
  }
}

// Every texture of the primitive's material reads a TEXCOORD_n the primitive
// has (the validator's MESH_PRIMITIVE_TOO_FEW_TEXCOORDS, an error).
void check_texcoord_sets(const ImportContext& ctx, const tinygltf::Primitive& src, const std::string& where) {
  if (src.material < 0) return;
  const auto& m = ctx.model.materials[size_t(src.material)];
  const std::pair<const char*, int> sets[] = {
      {"pbrMetallicRoughness.baseColorTexture", m.pbrMetallicRoughness.baseColorTexture.index < 0 ? -1 : m.pbrMetallicRoughness.baseColorTexture.texCoord},
      {"pbrMetallicRoughness.metallicRoughnessTexture", m.pbrMetallicRoughness.metallicRoughnessTexture.index < 0 ? -1 : m.pbrMetallicRoughness.metallicRoughnessTexture.texCoord},
      {"normalTexture", m.normalTexture.index < 0 ? -1 : m.normalTexture.texCoord},
      {"occlusionTexture", m.occlusionTexture.index < 0 ? -1 : m.occlusionTexture.texCoord},
      {"emissiveTexture", m.emissiveTexture.index < 0 ? -1 : m.emissiveTexture.texCoord}};
  for (const auto& [texture, set] : sets)
    if (set >= 0 && !src.attributes.count("TEXCOORD_" + std::to_string(set)))
      ctx.fail(where + ".material", "materials[" + std::to_string(src.material) + "]." + texture + " reads TEXCOORD_" +
                                        std::to_string(set) + ", which the primitive does not have");
}

Primitive read_primitive(const ImportContext& ctx, const tinygltf::Primitive& src, const std::string& where) {
  Primitive p;
  p.topology = topology_of(ctx, src.mode, where);
  if (src.material != -1 && (src.material < 0 || size_t(src.material) >= ctx.model.materials.size()))
    ctx.fail(where + ".material", "material " + std::to_string(src.material) + " does not exist");
  p.material = src.material;
  const auto& attrs = src.attributes;
  const auto pos = attrs.find("POSITION");
  size_t count = 0;
  if (pos != attrs.end()) {
    expect_accessor(ctx, pos->second, where + ".attributes.POSITION", TINYGLTF_TYPE_VEC3, {kFloat});
    const auto& a = ctx.model.accessors[size_t(pos->second)];
    if (a.minValues.empty() || a.maxValues.empty())  // glTF 2.0, 3.7.2.1: POSITION MUST have min and max
      ctx.fail(where + ".attributes.POSITION", "accessor " + std::to_string(pos->second) + " has no min and max (POSITION needs both)");
    count = a.count;
  } else {
    ctx.warn(where + ".attributes", "no POSITION; the primitive is empty");
  }
  for (const auto& [name, index] : attrs) {
    const auto& a = accessor_at(ctx, index, where + ".attributes." + name);
    if (pos != attrs.end() && a.count != count)
      ctx.fail(where + ".attributes." + name, "accessor " + std::to_string(index) + " count " + std::to_string(a.count) + " differs from POSITION's " + std::to_string(count));
  }
  check_texcoord_sets(ctx, src, where);
  if (pos == attrs.end()) return p;
  p.positions = to_vectors<glm::vec3>(read_floats(ctx, pos->second, where + ".attributes.POSITION"));
  p.source_vertex_count = static_cast<uint32_t>(p.positions.size());
  if (auto it = attrs.find("NORMAL"); it != attrs.end()) {
    expect_accessor(ctx, it->second, where + ".attributes.NORMAL", TINYGLTF_TYPE_VEC3, {kFloat});
    p.normals = to_vectors<glm::vec3>(read_floats(ctx, it->second, where + ".attributes.NORMAL"));
  }
  if (auto it = attrs.find("TANGENT"); it != attrs.end()) {
    expect_accessor(ctx, it->second, where + ".attributes.TANGENT", TINYGLTF_TYPE_VEC4, {kFloat});
    p.tangents = to_vectors<glm::vec4>(read_floats(ctx, it->second, where + ".attributes.TANGENT"));
  }
  if (auto it = attrs.find("TEXCOORD_0"); it != attrs.end()) {
    expect_accessor(ctx, it->second, where + ".attributes.TEXCOORD_0", TINYGLTF_TYPE_VEC2, {kFloat, kUByte, kUShort});
    expect_normalized_ints(ctx, it->second, where + ".attributes.TEXCOORD_0");
    p.texcoords0 = to_vectors<glm::vec2>(read_floats(ctx, it->second, where + ".attributes.TEXCOORD_0"));
  }
  if (auto it = attrs.find("COLOR_0"); it != attrs.end()) {
    const std::string w = where + ".attributes.COLOR_0";
    const auto& a = ctx.model.accessors[size_t(it->second)];
    expect_accessor(ctx, it->second, w, a.type == TINYGLTF_TYPE_VEC3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, {kFloat, kUByte, kUShort});
    expect_normalized_ints(ctx, it->second, w);
    const auto f = read_floats(ctx, it->second, w);
    if (a.type == TINYGLTF_TYPE_VEC3) {
      for (const auto& c : to_vectors<glm::vec3>(f)) p.colors0.emplace_back(c, 1.0f);
    } else {
      p.colors0 = to_vectors<glm::vec4>(f);
    }
  }
  read_influences(ctx, attrs, p, where);
  if (src.indices != -1) {
    const std::string w = where + ".indices";
    expect_accessor(ctx, src.indices, w, TINYGLTF_TYPE_SCALAR, {kUByte, kUShort, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
    p.indices = read_uints(ctx, src.indices, w);
    for (size_t i = 0; i < p.indices.size(); ++i)
      if (p.indices[i] >= p.positions.size())
        ctx.fail(w, "index " + std::to_string(p.indices[i]) + " at " + std::to_string(i) + " >= vertex count " + std::to_string(p.positions.size()));
  }
  read_targets(ctx, src, p, where);
  const bool surface = p.topology == Topology::Triangles || p.topology == Topology::TriangleStrip || p.topology == Topology::TriangleFan;
  if (p.normals.empty() && surface) generate_flat_normals(p);
  return p;
}

}  // namespace

void import_meshes(const ImportContext& ctx, Asset& asset) {
  for (size_t m = 0; m < ctx.model.meshes.size(); ++m) {
    const auto& src = ctx.model.meshes[m];
    const std::string where = "meshes[" + std::to_string(m) + "]";
    Mesh mesh;
    mesh.name = src.name;
    if (src.primitives.empty()) ctx.fail(where + ".primitives", "is empty");
    for (size_t p = 0; p < src.primitives.size(); ++p)
      mesh.primitives.push_back(read_primitive(ctx, src.primitives[p], where + ".primitives[" + std::to_string(p) + "]"));
    const size_t targets = mesh.primitives[0].targets.size();
    for (size_t p = 1; p < mesh.primitives.size(); ++p)
      if (mesh.primitives[p].targets.size() != targets)
        ctx.fail(where + ".primitives[" + std::to_string(p) + "].targets", "every primitive of a mesh needs the same number of morph targets");
    for (double w : src.weights) {
      mesh.default_weights.push_back(static_cast<float>(w));
      if (!std::isfinite(mesh.default_weights.back())) ctx.fail(where + ".weights", "is not finite");
    }
    if (!src.weights.empty() && src.weights.size() != targets)
      ctx.fail(where + ".weights", std::to_string(src.weights.size()) + " weights for " + std::to_string(targets) + " morph targets");
    if (src.weights.empty()) mesh.default_weights.assign(targets, 0.0f);
    asset.meshes.push_back(std::move(mesh));
  }
  for (size_t n = 0; n < asset.nodes.size(); ++n) {
    Node& node = asset.nodes[n];
    if (node.mesh == kNone) continue;
    const Mesh& mesh = asset.meshes[size_t(node.mesh)];
    if (node.morph_weights.empty()) node.morph_weights = mesh.default_weights;
    else if (node.morph_weights.size() != mesh.default_weights.size())
      ctx.fail("nodes[" + std::to_string(n) + "].weights", std::to_string(node.morph_weights.size()) + " weights for " + std::to_string(mesh.default_weights.size()) + " morph targets");
  }
}

void check_skinned_joints(const ImportContext& ctx, const Asset& asset) {
  for (const Node& node : asset.nodes) {
    if (node.mesh == kNone || node.skin == kNone) continue;
    const size_t joint_count = asset.skins[size_t(node.skin)].joints.size();
    const Mesh& mesh = asset.meshes[size_t(node.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const Primitive& prim = mesh.primitives[p];
      for (const auto& js : prim.joints)
        for (uint32_t k = 0; k < prim.influence_count; ++k)
          if (js[k] >= joint_count)
            ctx.fail("meshes[" + std::to_string(node.mesh) + "].primitives[" + std::to_string(p) + "].attributes.JOINTS_" + std::to_string(k / 4),
                     "joint index " + std::to_string(js[k]) + " >= skin joint count " + std::to_string(joint_count));
    }
  }
}

}  // namespace penumbra::scene::detail
