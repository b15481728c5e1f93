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
  g.add_triangle_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
  const int times = g.add_floats({0.0f, 1.0f}, "SCALAR");
  const int moves = g.add_floats({0, 0, 0, 1, 0, 0}, "VEC3");
  g.json["animations"] = {{{"samplers", {{{"input", times}, {"output", moves}, {"interpolation", "LINEAR"}}}},
                           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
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
    {"/nodes/0/children", json::array(), json::array({0}), "children"},
    {"/nodes/0/rotation", json::array({0, 0, 0, 1}), json::array({0, 0, 1}), "rotation"},
    {"/nodes/0/scale", json::array({1, 1, 1}), json::array({1, 1}), "scale"},
    {"/nodes/0/translation", json::array({0, 0, 0}), json::array({0, 0, 0, 0}), "translation"},
    {"/nodes/0/matrix", json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), json::array({1, 0, 0}), "matrix"},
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
    // PENUMBRA_DUMP_RULE_FILES=DIR: each invalid file, to check its severity with the Khronos validator.
    if (const char* dir = std::getenv("PENUMBRA_DUMP_RULE_FILES")) {
      std::string name = rule.field;
      std::replace(name.begin(), name.end(), '/', '_');
      std::ofstream(std::string(dir) + "/" + name + ".gltf") << invalid_text;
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

}  // namespace
}  // namespace penumbra::scene::test
