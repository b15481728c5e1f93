#include "scene_writer.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>

#include <tiny_gltf.h>

namespace penumbra::contentgen {
namespace {

using tinygltf::Value;

// Appends arrays to the one buffer, one bufferView and one accessor each.
struct Builder {
  tinygltf::Model model;

  int add_view(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buf = model.buffers[0].data;
    while (buf.size() % 4 != 0) buf.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  template <typename T>
  int add_accessor(const std::vector<T>& items, int component, int type, int components, int target,
                   bool min_max) {
    tinygltf::Accessor acc;
    acc.bufferView = add_view(items.data(), items.size() * sizeof(T), target);
    acc.componentType = component;
    acc.type = type;
    acc.count = items.size();
    if (min_max && !items.empty()) {
      const float* f = reinterpret_cast<const float*>(items.data());
      acc.minValues.assign(f, f + components);
      acc.maxValues.assign(f, f + components);
      for (size_t i = 0; i < items.size(); ++i)
        for (int c = 0; c < components; ++c) {
          const double v = f[i * static_cast<size_t>(components) + static_cast<size_t>(c)];
          acc.minValues[static_cast<size_t>(c)] = std::min(acc.minValues[static_cast<size_t>(c)], v);
          acc.maxValues[static_cast<size_t>(c)] = std::max(acc.maxValues[static_cast<size_t>(c)], v);
        }
    }
    model.accessors.push_back(acc);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  int add_material(const std::string& name, glm::vec4 color, double roughness) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {color.r, color.g, color.b, color.a};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = roughness;
    model.materials.push_back(m);
    return static_cast<int>(model.materials.size()) - 1;
  }

  int add_node(tinygltf::Node node) {
    model.nodes.push_back(std::move(node));
    return static_cast<int>(model.nodes.size()) - 1;
  }
};

std::vector<double> yaw_quat(float yaw) {
  const glm::quat q = glm::angleAxis(yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  return {q.x, q.y, q.z, q.w};
}

std::vector<double> to_doubles(glm::vec3 v) { return {v.x, v.y, v.z}; }

// Mesh attributes -> a primitive (without material).
tinygltf::Primitive add_primitive(Builder& b, const MeshData& mesh) {
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = b.add_accessor(mesh.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                               TINYGLTF_TARGET_ARRAY_BUFFER, true);
  prim.attributes["NORMAL"] = b.add_accessor(mesh.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                             TINYGLTF_TARGET_ARRAY_BUFFER, false);
  if (!mesh.joints.empty()) {
    prim.attributes["JOINTS_0"] = b.add_accessor(mesh.joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4,
                                                 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    prim.attributes["WEIGHTS_0"] = b.add_accessor(mesh.weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4,
                                                  TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  prim.indices = b.add_accessor(mesh.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 1,
                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
  return prim;
}

// The rectangular area light: extras keys as engine/scene/asset.h defines them.
// Rotated -90 degrees about X so that local -Z (the emission direction) is world -Y.
tinygltf::Node area_light_node() {
  tinygltf::Node n;
  n.name = "area_light";
  n.translation = {0.0, 7.0, 0.0};
  n.rotation = {-0.70710678118654752, 0.0, 0.0, 0.70710678118654752};
  std::map<std::string, Value> extras;
  extras["penumbra_area_light"] = Value(1);
  extras["penumbra_width"] = Value(2.0);
  extras["penumbra_height"] = Value(1.5);
  extras["penumbra_color"] = Value(std::vector<Value>{Value(1.0), Value(0.95), Value(0.88)});
  extras["penumbra_intensity"] = Value(40.0);
  extras["penumbra_shadow_technique"] = Value(std::string("vir"));
  extras["penumbra_shadow_views"] = Value(32);
  extras["penumbra_shadow_resolution"] = Value(1024);
  extras["penumbra_shadow_constant_bias"] = Value(0.001);
  extras["penumbra_shadow_slope_bias"] = Value(1.5);
  extras["penumbra_shadow_normal_offset"] = Value(1.0);
  n.extras = Value(std::move(extras));
  return n;
}

tinygltf::Node camera_node(Builder& b) {
  tinygltf::Camera cam;
  cam.name = "camera";
  cam.type = "perspective";
  cam.perspective.yfov = 0.8;
  cam.perspective.aspectRatio = 16.0 / 9.0;
  cam.perspective.znear = 0.1;
  cam.perspective.zfar = 200.0;
  b.model.cameras.push_back(cam);
  tinygltf::Node n;
  n.name = "camera";
  n.camera = static_cast<int>(b.model.cameras.size()) - 1;
  n.translation = {0.0, 4.5, 11.0};
  const glm::quat q = glm::angleAxis(-0.39f, glm::vec3(1.0f, 0.0f, 0.0f));
  n.rotation = {q.x, q.y, q.z, q.w};
  return n;
}

// Clip data accessors (shared by every character): input, per-joint rotations, hips translation.
struct ClipAccessors {
  int input;
  std::vector<int> rotations;
  int hips_translation;
};

ClipAccessors add_clip(Builder& b, const Clip& clip) {
  ClipAccessors a;
  a.input = b.add_accessor(clip.times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0, true);
  for (const std::vector<glm::quat>& track : clip.rotations) {
    std::vector<glm::vec4> xyzw;
    for (const glm::quat& q : track) xyzw.push_back({q.x, q.y, q.z, q.w});
    a.rotations.push_back(b.add_accessor(xyzw, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4, 0, false));
  }
  a.hips_translation =
      b.add_accessor(clip.hips_translation, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, 0, false);
  return a;
}

void add_animation(Builder& b, const std::string& name, const ClipAccessors& clip, const std::vector<int>& joints) {
  tinygltf::Animation anim;
  anim.name = name;
  auto channel = [&anim](int input, int output, int node, const char* path) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  };
  channel(clip.input, clip.hips_translation, joints[kHips], "translation");
  for (size_t j = 0; j < joints.size(); ++j) channel(clip.input, clip.rotations[j], joints[j], "rotation");
  b.model.animations.push_back(anim);
}

}  // namespace

std::string write_scene(const SceneContent& scene, const std::string& path) {
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  Builder b;
  b.model.asset.version = "2.0";
  b.model.asset.generator = "penumbra-contentgen";
  b.model.buffers.resize(1);
  if (!binary) {
    const size_t slash = path.find_last_of('/');
    const std::string base = path.substr(slash == std::string::npos ? 0 : slash + 1);
    b.model.buffers[0].uri = base.substr(0, base.size() - 5) + ".bin";
  }
  tinygltf::Scene gscene;
  gscene.name = "penumbra_demo";

  // A material per kind of static object, made on first use (so none is unused, and the
  // synthetic scene's ground and occluder come first as they always have).
  struct MaterialKind {
    const char* name;
    glm::vec4 color;
    double roughness;
  };
  const MaterialKind kinds[4] = {{"ground", {0.8f, 0.8f, 0.78f, 1.0f}, 0.9},
                                 {"occluder", {0.62f, 0.56f, 0.5f, 1.0f}, 0.7},
                                 {"rock", {0.46f, 0.43f, 0.4f, 1.0f}, 0.85},
                                 {"grass", {0.3f, 0.5f, 0.18f, 1.0f}, 0.6}};
  int static_materials[4] = {-1, -1, -1, -1};
  auto material_of = [&](int kind) {
    const size_t k = static_cast<size_t>(std::clamp(kind, 0, 3));
    if (static_materials[k] < 0) static_materials[k] = b.add_material(kinds[k].name, kinds[k].color, kinds[k].roughness);
    return static_materials[k];
  };
  for (const StaticObject& o : scene.statics) {
    tinygltf::Mesh mesh;
    mesh.name = o.mesh.name;
    mesh.primitives.push_back(add_primitive(b, o.mesh));
    mesh.primitives.back().material = material_of(o.material);
    b.model.meshes.push_back(mesh);
    tinygltf::Node n;
    n.name = o.mesh.name;
    n.mesh = static_cast<int>(b.model.meshes.size()) - 1;
    if (o.translation != glm::vec3(0.0f)) n.translation = to_doubles(o.translation);
    if (o.yaw != 0.0f) n.rotation = yaw_quat(o.yaw);
    gscene.nodes.push_back(b.add_node(n));
  }
  gscene.nodes.push_back(b.add_node(area_light_node()));
  gscene.nodes.push_back(b.add_node(camera_node(b)));

  // Characters: one body primitive's accessors, a mesh per character (its material), a skin each.
  std::vector<tinygltf::Primitive> bodies;
  for (const MeshData& body : scene.bodies) bodies.push_back(add_primitive(b, body));
  const int ibm = b.add_accessor(inverse_bind_matrices(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 16, 0,
                                 false);
  std::vector<ClipAccessors> clips;
  for (const Clip& clip : scene.clips) clips.push_back(add_clip(b, clip));
  for (const Character& c : scene.characters) {
    tinygltf::Node root;
    root.name = c.name;
    root.translation = to_doubles(c.translation);
    if (c.yaw != 0.0f) root.rotation = yaw_quat(c.yaw);
    const int root_index = b.add_node(root);
    gscene.nodes.push_back(root_index);
    std::vector<int> joints;
    for (const JointDef& def : joint_defs()) {
      tinygltf::Node j;
      j.name = c.name + "/" + def.name;
      j.translation = to_doubles(def.bind_translation);
      joints.push_back(b.add_node(j));
      const int parent = def.parent < 0 ? root_index : joints[static_cast<size_t>(def.parent)];
      b.model.nodes[static_cast<size_t>(parent)].children.push_back(joints.back());
    }
    tinygltf::Skin skin;
    skin.name = c.name;
    skin.inverseBindMatrices = ibm;
    skin.skeleton = joints[kHips];
    skin.joints = joints;
    b.model.skins.push_back(skin);

    tinygltf::Mesh mesh;
    mesh.name = c.name + "_body";
    mesh.primitives.push_back(bodies.at(static_cast<size_t>(c.body)));
    mesh.primitives.back().material = b.add_material(c.name, c.color, 0.6);
    b.model.meshes.push_back(mesh);
    tinygltf::Node body_node;
    body_node.name = c.name + "_body";
    body_node.mesh = static_cast<int>(b.model.meshes.size()) - 1;
    body_node.skin = static_cast<int>(b.model.skins.size()) - 1;
    gscene.nodes.push_back(b.add_node(body_node));
    for (size_t k = 0; k < scene.clips.size(); ++k) add_animation(b, c.name + "/" + scene.clips[k].name, clips[k], joints);
  }
  b.model.buffers[0].name = "geometry";
  b.model.scenes.push_back(gscene);
  b.model.defaultScene = 0;

  // The output's folder is made if missing. tinygltf 2.7 reports success when
  // its stream could not be opened, so the file is looked for afterwards.
  const std::filesystem::path out(path);
  std::error_code error;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), error);
  std::filesystem::remove(out, error);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&b.model, path, false, binary, !binary, binary) ||
      !std::filesystem::is_regular_file(out, error) || std::filesystem::file_size(out, error) == 0)
    return "could not write " + path;
  return {};
}

}  // namespace penumbra::contentgen
