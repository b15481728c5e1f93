// The glTF 2.0 schema's type and range rules, one row each: the same valid
// file with the field at a valid value loads, and at an invalid one is
// rejected with a message naming the field (the Khronos validator's errors;
// its warnings load). The base: one indexed triangle, a node, a scene and a
// one-channel animation of the node.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crafted_gltf.h"

namespace penumbra::scene::test {
namespace {

using nlohmann::json;

json base_file() {
  CraftedGltf g;
  g.add_triangle_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});             // accessors 0 and 1
  const int times = g.add_floats({0.0f, 1.0f}, "SCALAR");                    // 2
  const int moves = g.add_floats({0, 0, 0, 1, 0, 0}, "VEC3");                // 3
  const int uvs = g.add_floats({0, 0, 1, 0, 0, 1}, "VEC2");                  // 4
  const int weights = g.add_floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int joints = g.add_u16({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const int inverse_bind = g.add_floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, "MAT4");  // 7
  g.json["accessors"][size_t(times)]["min"] = {0.0};  // an animation input needs its bounds
  g.json["accessors"][size_t(times)]["max"] = {1.0};
  json& primitive = g.json["meshes"][0]["primitives"][0];
  primitive["attributes"]["TEXCOORD_0"] = uvs;
  primitive["material"] = 0;
  g.json["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", 0}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}}}}});
  g.json["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});  // node 1: a camera, and the skin's joint
  g.json["nodes"].push_back({{"mesh", 1}, {"skin", 0}});                   // node 2: the skinned mesh
  g.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}},
                          {"alphaMode", "OPAQUE"}}};
  g.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
  g.json["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
  g.json["images"] = {{{"uri", "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAAC0lEQVR4nGP4DwQACfsD/fteaysAAAAASUVORK5CYII="}}};
  g.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100}, {"aspectRatio", 1.5}}}}};
  g.json["skins"] = {{{"joints", {1}}, {"inverseBindMatrices", inverse_bind}}};
  g.json["animations"] = {{{"samplers", {{{"input", times}, {"output", moves}, {"interpolation", "LINEAR"}}}},
                           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
  g.json["scenes"] = {{{"nodes", {0, 1, 2}}}};
  g.json["scene"] = 0;
  return json::parse(g.text());
}

// What the importer does with the invalid value, as the Khronos validator's
// severity for it says: an error rejects the file, a warning loads it with one.
enum class Outcome { Reject, Warn };

struct Rule {
  const char* field;        // the JSON pointer
  json valid, invalid;      // the field's value in each file; null: remove it; "=": as the base has it
  const char* message;      // what the rejection or warning says (with the field's path)
  Outcome outcome = Outcome::Reject;
  const char* names = nullptr;  // the path the rejection names, where not the field's own
};

// A JSON pointer as the importer's messages write it: /a/0/b/1/c is a[0].b[1].c.
std::string dotted(const std::string& pointer) {
  std::string out;
  size_t at = 1;
  while (at <= pointer.size()) {
    const size_t next = std::min(pointer.find('/', at), pointer.size());
    const std::string token = pointer.substr(at, next - at);
    const bool index = !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
    out += index ? "[" + token + "]" : (out.empty() ? "" : ".") + token;
    at = next + 1;
  }
  return out;
}

// Sets (or, for null, removes) `pointer` in a copy of the base file.
std::string with(const json& file, const std::string& pointer, const json& value) {
  json out = file;
  if (value == "=") return out.dump();
  const json::json_pointer p(pointer);
  if (value.is_null()) {
    out[p.parent_pointer()].erase(p.back());
  } else {
    out[p] = value;
  }
  return out.dump();
}

const Rule kRules[] = {
    {"/asset/version", "2.0", "1.0", "version"},
    {"/scene", 0, 3, "scene"},
    {"/scenes/0/nodes/0", 0, 7, "nodes"},
    {"/nodes/0/mesh", 0, 4, "mesh"},
    {"/nodes/0/children", nullptr, json::array({0}), "children"},
    {"/nodes/0/rotation", json::array({0, 0, 0, 1}), json::array({0, 0, 1}), "rotation"},
    {"/nodes/0/scale", json::array({1, 1, 1}), json::array({1, 1}), "scale"},
    {"/nodes/0/translation", json::array({0, 0, 0}), json::array({0, 0, 0, 0}), "translation"},
    {"/nodes/2/matrix", json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), json::array({1, 0, 0}), "matrix"},
    {"/nodes/0/matrix", nullptr, json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), "an animated node must not have",
     Outcome::Reject, "animations[0].channels[0].target.node"},
    {"/meshes/0/primitives/0/mode", 4, 9, "mode"},
    {"/meshes/0/primitives/0/indices", 1, 12, "indices"},
    {"/meshes/0/primitives/0/attributes/POSITION", 0, 12, "POSITION"},
    {"/accessors/0/componentType", 5126, 5130, "componentType"},
    {"/accessors/0/type", "VEC3", "VEC5", "type"},
    {"/accessors/0/count", 3, 0, "count"},
    {"/accessors/0/byteOffset", 0, -4, "byteOffset"},
    {"/accessors/0/bufferView", 0, 9, "bufferView"},
    // FLOAT indices are too long for their view: the validator's ACCESSOR_TOO_LONG at /accessors/1 too.
    {"/accessors/1/componentType", 5123, 5126, "runs past bufferView", Outcome::Reject, "accessors[1]"},
    {"/bufferViews/0/buffer", 0, 3, "buffer"},
    {"/bufferViews/0/byteLength", 36, 0, "byteLength"},
    {"/bufferViews/0/byteOffset", 0, -1, "byteOffset"},
    {"/bufferViews/0/byteStride", 12, 2, "byteStride"},
    {"/buffers/0/byteLength", "=", 0, "byteLength"},
    {"/animations/0/samplers/0/interpolation", "STEP", "QUADRATIC", "played as LINEAR", Outcome::Warn},
    {"/animations/0/samplers/0/input", 2, 11, "input"},
    {"/animations/0/channels/0/sampler", 0, 4, "sampler"},
    {"/animations/0/channels/0/target/path", "scale", "size", "channel ignored", Outcome::Warn},
    {"/animations/0/channels/0/target/node", 0, 6, "node"},
    // Types, ranges and lists of the schema (json_schema.cpp), and the MUSTs of
    // materials, textures, images, samplers, cameras, skins and accessors.
    {"/scene", 0, "0", "is not an integer"},
    {"/asset/version", "2.0", 2, "version"},
    {"/asset/generator", "penumbra", 3, "is not a string"},
    {"/extensionsUsed", json::array({"KHR_lights_punctual"}), json::array({"KHR_x", "KHR_x"}), "repeats", Outcome::Reject, "extensionsUsed[1]"},
    {"/scenes/0/nodes", json::array({0, 1, 2}), json::array({0, 0, 1, 2}), "repeats", Outcome::Reject, "scenes[0].nodes[1]"},
    {"/nodes/0/children", nullptr, json::array(), "is empty"},
    {"/nodes/0/mesh", 0, "0", "is not an integer"},
    {"/nodes/0/camera", nullptr, 4, "does not exist"},
    {"/nodes/0/weights", nullptr, json::array({"a"}), "is not a number", Outcome::Reject, "nodes[0].weights[0]"},
    {"/nodes/0/rotation", json::array({0, 0, 0.6, 0.8}), json::array({0, 0, 0, 2}), "is not >= -1 and <= 1", Outcome::Reject, "nodes[0].rotation[3]"},
    {"/nodes/0/rotation", json::array({0, 0, 0, 0.995}), json::array({0, 0, 0, 0.99}), "not a unit quaternion"},
    {"/nodes/1/matrix", nullptr, json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), "together with translation"},
    {"/nodes/2/skin", 0, 0.5, "is not an integer"},
    {"/meshes/0/primitives", "=", json::array(), "is empty"},
    {"/meshes/0/primitives/0/mode", 4, 4.5, "is not an integer"},
    {"/meshes/0/primitives/0/material", 0, 5, "does not exist"},
    {"/meshes/0/primitives/0/attributes/TEXCOORD_0", 4, 0, "is VEC3, expected VEC2"},
    {"/meshes/0/primitives/0/attributes/TEXCOORD_0", 4, 11, "does not exist"},
    {"/accessors/0/count", 3, 2.5, "is not an integer"},
    {"/accessors/0/normalized", false, true, "can be normalized"},
    {"/accessors/0/normalized", false, "no", "is not true or false"},
    {"/accessors/0/min", "=", nullptr, "no min and max", Outcome::Reject, "meshes[0].primitives[0].attributes.POSITION"},
    {"/accessors/0/max", json::array({1, 1, 0}), json::array({1, 1, 1}), "is not the greatest value", Outcome::Reject, "accessors[0].max[2]"},
    {"/accessors/0/max", "=", json::array({1, 1}), "has 2 numbers", Outcome::Reject, "accessors[0].max"},
    {"/bufferViews/0/byteLength", 36, 1.5, "is not an integer"},
    {"/bufferViews/0/target", 34962, 1, "is not one of", Outcome::Warn},
    {"/buffers/0/byteLength", "=", "36", "is not an integer"},
    {"/materials/0/pbrMetallicRoughness/baseColorFactor", json::array({0.5, 0.5, 0.5, 1}), json::array({1, 1, 1}), "expected 4"},
    {"/materials/0/pbrMetallicRoughness/baseColorFactor", json::array({0, 1, 0, 1}), json::array({2, 0, 0, 1}), "is not >= 0 and <= 1",
     Outcome::Reject, "materials[0].pbrMetallicRoughness.baseColorFactor[0]"},
    {"/materials/0/pbrMetallicRoughness/metallicFactor", 0.5, 1.5, "is not >= 0 and <= 1"},
    {"/materials/0/pbrMetallicRoughness/roughnessFactor", 0.5, -0.1, "is not >= 0 and <= 1"},
    {"/materials/0/pbrMetallicRoughness/roughnessFactor", 0.5, "1", "is not a number"},
    {"/materials/0/pbrMetallicRoughness/baseColorTexture/index", 0, 4, "does not exist"},
    {"/materials/0/pbrMetallicRoughness/baseColorTexture/index", 0, 0.5, "is not an integer"},
    {"/materials/0/pbrMetallicRoughness/baseColorTexture/texCoord", 0, -1, "is not >= 0"},
    {"/materials/0/pbrMetallicRoughness/baseColorTexture/texCoord", 0, 1, "TEXCOORD_1", Outcome::Reject,
     "meshes[0].primitives[0].material"},
    {"/materials/0/emissiveFactor", json::array({0, 0, 1}), json::array({0, 0, 2}), "is not >= 0 and <= 1", Outcome::Reject,
     "materials[0].emissiveFactor[2]"},
    {"/materials/0/emissiveFactor", "=", json::array({0, 0}), "expected 3"},
    {"/materials/0/alphaMode", "MASK", "CUTOUT", "drawn OPAQUE", Outcome::Warn},
    {"/materials/0/alphaCutoff", 0.5, -1, "is not >= 0"},
    {"/materials/0/doubleSided", true, "yes", "is not true or false"},
    {"/materials/0/normalTexture", json{{"index", 0}, {"scale", 2}}, json{{"index", 0}, {"scale", "x"}}, "is not a number",
     Outcome::Reject, "materials[0].normalTexture.scale"},
    {"/materials/0/occlusionTexture", json{{"index", 0}, {"strength", 0.5}}, json{{"index", 0}, {"strength", 2}}, "is not >= 0",
     Outcome::Reject, "materials[0].occlusionTexture.strength"},
    {"/materials/0/normalTexture", json{{"index", 0}}, json{{"texCoord", 0}}, "is missing", Outcome::Reject,
     "materials[0].normalTexture.index"},
    {"/textures/0/source", 0, 3, "does not exist"},
    {"/textures/0/sampler", 0, 3, "does not exist"},
    {"/samplers/0/magFilter", 9728, 9987, "the default is used", Outcome::Warn},
    {"/samplers/0/minFilter", 9984, 1234, "the default is used", Outcome::Warn},
    {"/samplers/0/wrapS", 33071, 1, "the default is used", Outcome::Warn},
    {"/samplers/0/wrapT", 33648, "REPEAT", "is not an integer"},
    {"/images/0/mimeType", "image/png", "image/jpeg", "but the bytes are a PNG"},
    {"/images/0/bufferView", nullptr, 0, "has both uri and bufferView", Outcome::Reject, "images[0]"},
    {"/images/0/uri", "=", 7, "is not a string"},
    {"/cameras/0/type", "perspective", "fisheye", "the camera is ignored", Outcome::Warn},
    {"/cameras/0/type", "perspective", "orthographic", "is missing", Outcome::Reject, "cameras[0].orthographic"},
    {"/cameras/0/perspective/yfov", 0.8, 0, "is not > 0"},
    {"/cameras/0/perspective/znear", 0.1, -1, "is not > 0"},
    {"/cameras/0/perspective/zfar", 100, 0.05, "zfar > znear", Outcome::Reject, "cameras[0].perspective"},
    {"/cameras/0/perspective/aspectRatio", 1.5, 0, "is not > 0"},
    {"/cameras/0/orthographic", nullptr, json{{"xmag", 1}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}}, "has both", Outcome::Reject,
     "cameras[0]"},
    {"/skins/0/joints", json::array({1}), json::array(), "is empty"},
    {"/skins/0/joints", json::array({1}), json::array({1, 1}), "repeats", Outcome::Reject, "skins[0].joints[1]"},
    {"/skins/0/joints", json::array({1}), json::array({9}), "does not exist", Outcome::Reject, "skins[0].joints[0]"},
    {"/skins/0/inverseBindMatrices", 7, 2, "expected MAT4"},
    {"/skins/0/inverseBindMatrices", 7, 20, "does not exist"},
    {"/skins/0/skeleton", 1, 9, "does not exist"},
    {"/animations/0/channels", "=", json::array(), "is empty"},
    {"/animations/0/channels/0/target/path", "translation", 7, "is not a string"},
};

TEST(GltfSchemaRules, EachRuleLoadsItsValidValueAndRejectsItsInvalidOne) {
  const json file = base_file();
  {
    const auto base = load_text(file.dump());
    ASSERT_TRUE(base.ok()) << base.error().message;
  }
  int wrong = 0;
  for (const Rule& rule : kRules) {
    SCOPED_TRACE(rule.field);
    const auto valid = load_text(with(file, rule.field, rule.valid));
    EXPECT_TRUE(valid.ok()) << rule.field << " = " << rule.valid.dump() << ": " << valid.error().message;
    const std::string invalid_text = with(file, rule.field, rule.invalid);
    // PENUMBRA_DUMP_RULE_FILES=DIR: each file, to check with the Khronos validator that
    // the valid one is clean and the invalid one has the severity the rule says.
    if (const char* dir = std::getenv("PENUMBRA_DUMP_RULE_FILES")) {
      std::string name = std::to_string(&rule - kRules) + rule.field;
      std::replace(name.begin(), name.end(), '/', '_');
      std::ofstream(std::string(dir) + "/" + name + ".gltf") << invalid_text;
      std::ofstream(std::string(dir) + "/valid" + name + ".gltf") << with(file, rule.field, rule.valid);
    }
    const auto invalid = load_text(invalid_text);
    if (rule.outcome == Outcome::Warn) {
      ASSERT_TRUE(invalid.ok()) << rule.field << ": a warning, not a rejection: " << invalid.error().message;
      const std::vector<std::string>& warnings = invalid.value().warnings;
      const bool said = std::any_of(warnings.begin(), warnings.end(),
                                    [&](const std::string& w) { return w.find(rule.message) != std::string::npos; });
      wrong += !said;
      EXPECT_TRUE(said) << rule.field << " = " << rule.invalid.dump() << " loaded without the warning";
      continue;
    }
    if (invalid.ok()) {
      ++wrong;
      ADD_FAILURE() << rule.field << " = " << rule.invalid.dump() << " loaded";
      continue;
    }
    EXPECT_NE(invalid.error().message.find(rule.message), std::string::npos)
        << rule.field << " = " << rule.invalid.dump() << ": " << invalid.error().message;
    // The rejection names the object as the importer writes paths: /nodes/0/mesh is nodes[0].mesh.
    EXPECT_NE(invalid.error().message.find("test.gltf: " + (rule.names ? std::string(rule.names) : dotted(rule.field))),
              std::string::npos)
        << invalid.error().message;
  }
  std::printf("%zu rules, %d handled otherwise than the validator's severity says\n", std::size(kRules), wrong);
}

// A GLB of `g`: its JSON chunk (space-padded) and its buffer as the BIN chunk.
std::vector<uint8_t> glb_of(const CraftedGltf& g) {
  json j = g.json;
  j["buffers"] = {{{"byteLength", g.bin.size()}}};
  std::string text = j.dump();
  while (text.size() % 4) text += ' ';
  std::vector<uint8_t> bin = g.bin;
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> out;
  const auto u32 = [&](uint32_t v) { for (int b = 0; b < 4; ++b) out.push_back(uint8_t(v >> (8 * b))); };
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  u32(uint32_t(text.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), text.begin(), text.end());
  u32(uint32_t(bin.size()));
  out.insert(out.end(), {'B', 'I', 'N', 0});
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

// tinygltf refuses a camera type the validator only warns about; the importer
// hands it a rewritten JSON (for a GLB, a rebuilt container) and detaches the
// camera. The mesh data after the rewritten chunk must come through intact.
TEST(GltfSchemaRules, AnUnknownCameraTypeInAGlbWarnsAndTheRestLoads) {
  CraftedGltf g;
  g.add_triangle_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
  g.json["nodes"][0]["camera"] = 0;
  g.json["cameras"] = {{{"type", "fisheye"}, {"name", "lens"}}};
  const std::vector<uint8_t> bytes = glb_of(g);
  const auto asset = load_gltf_from_memory(bytes, "test.glb", "", {});
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const auto& w = asset.value().warnings;
  EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const std::string& s) { return s.find("cameras[0].type") != std::string::npos; }));
  EXPECT_EQ(asset.value().nodes[0].camera, kNone);
  ASSERT_EQ(asset.value().meshes.size(), 1u);
  EXPECT_EQ(asset.value().meshes[0].primitives[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(asset.value().meshes[0].primitives[0].positions[2], glm::vec3(0, 1, 0));
}

}  // namespace
}  // namespace penumbra::scene::test
