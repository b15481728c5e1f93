// Skins and animations: the data anim/ samples. Key times finite, >= 0 and
// strictly increasing; output counts that match the interpolation; inverse
// bind matrices affine; rotation keys unit length (normalized, with a warning).
#include <cmath>

#include "scene/accessor_decode.h"
#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

Interpolation interpolation_of(const ImportContext& ctx, const std::string& name, const std::string& where) {
  if (name.empty() || name == "LINEAR") return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  // The schema lists these three but lets extensions add others: the Khronos
  // validator warns (VALUE_NOT_IN_LIST), and LINEAR is the default.
  ctx.warn(where, "'" + name + "' is not LINEAR, STEP or CUBICSPLINE; played as LINEAR");
  return Interpolation::Linear;
}

bool path_of(const std::string& name, AnimationPath* path) {
  if (name == "translation") *path = AnimationPath::Translation;
  else if (name == "rotation") *path = AnimationPath::Rotation;
  else if (name == "scale") *path = AnimationPath::Scale;
  else if (name == "weights") *path = AnimationPath::Weights;
  else return false;
  return true;
}

bool input_has_data(const ImportContext& ctx, int input) {
  const auto& in = ctx.model.accessors[size_t(input)];
  return in.bufferView >= 0 || in.sparse.isSparse;
}

AnimationSampler read_sampler(const ImportContext& ctx, const tinygltf::AnimationSampler& src, const std::string& where) {
  AnimationSampler s;
  s.interpolation = interpolation_of(ctx, src.interpolation, where + ".interpolation");
  expect_accessor(ctx, src.input, where + ".input", TINYGLTF_TYPE_SCALAR, {kFloat});
  s.times = read_floats(ctx, src.input, where + ".input");
  const bool has_data = input_has_data(ctx, src.input);
  for (size_t k = 0; k < s.times.size() && has_data; ++k) {
    if (s.times[k] < 0.0f) ctx.fail(where + ".input", "key time " + std::to_string(s.times[k]) + " at " + std::to_string(k) + " is negative");
    if (k > 0 && s.times[k] <= s.times[k - 1])
      ctx.fail(where + ".input", "key times are not strictly increasing at key " + std::to_string(k));
  }
  const auto& out = accessor_at(ctx, src.output, where + ".output");
  if (out.type != TINYGLTF_TYPE_SCALAR && out.type != TINYGLTF_TYPE_VEC3 && out.type != TINYGLTF_TYPE_VEC4)
    ctx.fail(where + ".output", std::string("accessor ") + std::to_string(src.output) + " is " + type_name(out.type) + "; expected SCALAR, VEC3 or VEC4");
  const bool cubic = s.interpolation == Interpolation::CubicSpline;
  if (cubic && s.times.size() < 2) ctx.fail(where + ".input", "CUBICSPLINE needs at least 2 keys");
  const uint64_t elements = s.times.size() * (cubic ? 3u : 1u);
  // Weights outputs are SCALAR with one value per morph target per key.
  if (out.type == TINYGLTF_TYPE_SCALAR ? (out.count % elements != 0) : (out.count != elements))
    ctx.fail(where + ".output", "accessor " + std::to_string(src.output) + " has " + std::to_string(out.count) + " elements for " +
                                    std::to_string(s.times.size()) + " keys" + (cubic ? " (CUBICSPLINE: 3 per key)" : ""));
  s.values = read_floats(ctx, src.output, where + ".output");
  s.components = component_count(out.type) * static_cast<uint32_t>(out.count / elements);
  return s;
}

// An input accessor without data reads as all zeros: every key at t = 0. The
// validator lets that through, so the sampler keeps its first key, as a constant.
void keep_first_key(const ImportContext& ctx, AnimationSampler& s, int input, const std::string& where) {
  if (s.times.size() < 2) return;
  ctx.warn(where + ".input", "accessor " + std::to_string(input) + " has no data (all keys at time 0); keeping the first key only");
  s.values.resize(size_t(s.components) * (s.interpolation == Interpolation::CubicSpline ? 3u : 1u));
  s.times.resize(1);
  s.interpolation = Interpolation::Step;
}

void normalize_rotations(const ImportContext& ctx, AnimationSampler& s, const std::string& where) {
  const bool cubic = s.interpolation == Interpolation::CubicSpline;
  size_t fixed = 0;
  for (size_t k = 0; k < s.times.size(); ++k) {
    float* q = s.values.data() + (cubic ? k * 3 + 1 : k) * 4;  // the value, not the tangents
    const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (len < 1e-6f) ctx.fail(where, "rotation key " + std::to_string(k) + " is a zero quaternion");
    if (std::fabs(len - 1.0f) <= 1e-3f) continue;
    for (int c = 0; c < 4; ++c) q[c] /= len;
    ++fixed;
  }
  if (fixed) ctx.warn(where, std::to_string(fixed) + " rotation keys were not unit quaternions; normalized");
}

}  // namespace

void import_skins(const ImportContext& ctx, Asset& asset) {
  for (size_t i = 0; i < ctx.model.skins.size(); ++i) {
    const auto& src = ctx.model.skins[i];
    const std::string where = "skins[" + std::to_string(i) + "]";
    Skin skin;
    skin.name = src.name;
    if (src.joints.empty()) ctx.fail(where + ".joints", "is empty");
    for (size_t j = 0; j < src.joints.size(); ++j) {
      const int n = src.joints[j];
      if (n < 0 || size_t(n) >= asset.nodes.size()) ctx.fail(where + ".joints[" + std::to_string(j) + "]", "node " + std::to_string(n) + " does not exist");
      if (std::find(skin.joints.begin(), skin.joints.end(), n) != skin.joints.end())
        ctx.fail(where + ".joints[" + std::to_string(j) + "]", "node " + std::to_string(n) + " is listed twice");
      skin.joints.push_back(n);
    }
    if (src.skeleton != -1 && (src.skeleton < 0 || size_t(src.skeleton) >= asset.nodes.size()))
      ctx.fail(where + ".skeleton", "node " + std::to_string(src.skeleton) + " does not exist");
    skin.skeleton = src.skeleton;
    skin.inverse_bind.assign(skin.joints.size(), glm::mat4(1.0f));
    if (src.inverseBindMatrices != -1) {
      const std::string w = where + ".inverseBindMatrices";
      expect_accessor(ctx, src.inverseBindMatrices, w, TINYGLTF_TYPE_MAT4, {kFloat});
      const auto f = read_floats(ctx, src.inverseBindMatrices, w);
      const size_t count = f.size() / 16;
      if (count < skin.joints.size())
        ctx.fail(w, "accessor " + std::to_string(src.inverseBindMatrices) + " has " + std::to_string(count) + " matrices for " + std::to_string(skin.joints.size()) + " joints");
      for (size_t j = 0; j < skin.joints.size(); ++j) {
        glm::mat4& m = skin.inverse_bind[j];
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) m[c][r] = f[j * 16 + size_t(c * 4 + r)];
        const float expected[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        for (int c = 0; c < 4; ++c)
          if (std::fabs(m[c][3] - expected[c]) > 1e-5f)
            ctx.fail(w, "matrix " + std::to_string(j) + " is not affine (last row must be 0, 0, 0, 1)");
      }
    }
    asset.skins.push_back(std::move(skin));
  }
}

void import_animations(const ImportContext& ctx, Asset& asset) {
  for (size_t a = 0; a < ctx.model.animations.size(); ++a) {
    const auto& src = ctx.model.animations[a];
    const std::string where = "animations[" + std::to_string(a) + "]";
    Animation anim;
    anim.name = src.name;
    if (src.channels.empty()) ctx.warn(where, "has no channels");
    for (size_t s = 0; s < src.samplers.size(); ++s)
      anim.samplers.push_back(read_sampler(ctx, src.samplers[s], where + ".samplers[" + std::to_string(s) + "]"));
    std::vector<int> sampler_path(anim.samplers.size(), -1);
    for (size_t c = 0; c < src.channels.size(); ++c) {
      const auto& ch = src.channels[c];
      const std::string cw = where + ".channels[" + std::to_string(c) + "]";
      if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size()) ctx.fail(cw + ".sampler", "sampler " + std::to_string(ch.sampler) + " does not exist");
      AnimationChannel out;
      if (!path_of(ch.target_path, &out.path)) {
        ctx.warn(cw + ".target.path", "'" + ch.target_path + "' is not supported; channel ignored");
        continue;
      }
      if (ch.target_node == -1) {
        ctx.warn(cw + ".target.node", "missing; channel ignored");
        continue;
      }
      if (ch.target_node < 0 || size_t(ch.target_node) >= asset.nodes.size()) ctx.fail(cw + ".target.node", "node " + std::to_string(ch.target_node) + " does not exist");
      AnimationSampler& sampler = anim.samplers[size_t(ch.sampler)];
      const Node& node = asset.nodes[size_t(ch.target_node)];
      // glTF 2.0, 3.11: a node an animation moves MUST NOT have a matrix.
      if (out.path != AnimationPath::Weights && node.matrix)
        ctx.fail(cw + ".target.node", "node " + std::to_string(ch.target_node) + " has a matrix, which an animated node must not have");
      uint32_t want = out.path == AnimationPath::Rotation ? 4u : 3u;
      if (out.path == AnimationPath::Weights) {
        if (node.mesh == kNone) ctx.fail(cw + ".target.node", "node " + std::to_string(ch.target_node) + " has no mesh to morph");
        want = static_cast<uint32_t>(asset.meshes[size_t(node.mesh)].default_weights.size());
      }
      if (sampler.components != want)
        ctx.fail(cw, "sampler " + std::to_string(ch.sampler) + " gives " + std::to_string(sampler.components) + " values per key, " + ch.target_path + " needs " + std::to_string(want));
      if (sampler_path[size_t(ch.sampler)] == -1 && out.path == AnimationPath::Rotation)
        normalize_rotations(ctx, sampler, where + ".samplers[" + std::to_string(ch.sampler) + "].output");
      sampler_path[size_t(ch.sampler)] = int(out.path);
      out.sampler = ch.sampler;
      out.node = ch.target_node;
      anim.channels.push_back(out);
    }
    for (size_t s = 0; s < anim.samplers.size(); ++s)
      if (!input_has_data(ctx, src.samplers[s].input))
        keep_first_key(ctx, anim.samplers[s], src.samplers[s].input, where + ".samplers[" + std::to_string(s) + "]");
    bool first = true;
    for (const auto& s : anim.samplers) {
      anim.start_time = first ? s.times.front() : std::min(anim.start_time, s.times.front());
      anim.end_time = first ? s.times.back() : std::max(anim.end_time, s.times.back());
      first = false;
    }
    asset.animations.push_back(std::move(anim));
  }
}

}  // namespace penumbra::scene::detail
