// The glTF 2.0 JSON schema's rules for every field the importer reads, as one
// table: type, numeric range, array length and minimum size, uniqueness,
// required fields, references to other arrays, and lists of allowed values.
// Checked on nlohmann's parse before tinygltf, which reads a wrongly typed
// field as absent and an out-of-range one as given. Severities follow the
// Khronos glTF-Validator: a value outside its list (VALUE_NOT_IN_LIST) is a
// warning there and here; every other violation is an error.
#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

using nlohmann::json;

enum class Type { Integer, Number, Boolean, String, Object, IntegerArray, NumberArray, StringArray, ObjectArray };

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 1.5707963267948966;

struct Field {
  const char* object;  // where the objects lie, '/'-separated, '*' for every element ("" the root)
  const char* name;    // the field, '*' for every member of the object
  Type type;
  struct Limits {
  double lo = -kInf, hi = kInf;  // numbers, or each element of a number array
  bool lo_open = false, hi_open = false;
  const char* refers_to = nullptr;  // the array an index (or each element) names, '/'-separated from the root
  size_t length = 0;                // an exact array length (0: any)
  size_t min_items = 0;
  bool unique = false;
  bool required = false;
  const char* list = nullptr;   // allowed values, space-separated; outside it: a warning
  const char* instead = "";     // what the importer does then
  } is;
};

constexpr const char* kTextureInfos[] = {"materials/*/pbrMetallicRoughness/baseColorTexture",
                                         "materials/*/pbrMetallicRoughness/metallicRoughnessTexture",
                                         "materials/*/normalTexture", "materials/*/occlusionTexture",
                                         "materials/*/emissiveTexture"};

const Field kFields[] = {
    {"", "scene", Type::Integer, {.refers_to = "scenes"}},
    {"", "extensionsUsed", Type::StringArray, {.min_items = 1, .unique = true}},
    {"", "extensionsRequired", Type::StringArray, {.min_items = 1, .unique = true}},
    {"asset", "version", Type::String, {.required = true}},
    {"asset", "minVersion", Type::String},
    {"asset", "generator", Type::String},
    {"asset", "copyright", Type::String},
    {"scenes/*", "nodes", Type::IntegerArray, {.refers_to = "nodes", .min_items = 1, .unique = true}},
    {"nodes/*", "camera", Type::Integer, {.refers_to = "cameras"}},
    {"nodes/*", "children", Type::IntegerArray, {.refers_to = "nodes", .min_items = 1, .unique = true}},
    {"nodes/*", "skin", Type::Integer, {.refers_to = "skins"}},
    {"nodes/*", "mesh", Type::Integer, {.refers_to = "meshes"}},
    {"nodes/*", "matrix", Type::NumberArray, {.length = 16}},
    {"nodes/*", "rotation", Type::NumberArray, {.lo = -1, .hi = 1, .length = 4}},
    {"nodes/*", "scale", Type::NumberArray, {.length = 3}},
    {"nodes/*", "translation", Type::NumberArray, {.length = 3}},
    {"nodes/*", "weights", Type::NumberArray, {.min_items = 1}},
    {"nodes/*/extensions/KHR_lights_punctual", "light", Type::Integer, {.refers_to = "extensions/KHR_lights_punctual/lights",
     .required = true}},
    {"meshes/*", "primitives", Type::ObjectArray, {.min_items = 1, .required = true}},
    {"meshes/*", "weights", Type::NumberArray, {.min_items = 1}},
    {"meshes/*/primitives/*", "attributes", Type::Object, {.required = true}},
    {"meshes/*/primitives/*", "indices", Type::Integer, {.refers_to = "accessors"}},
    {"meshes/*/primitives/*", "material", Type::Integer, {.refers_to = "materials"}},
    {"meshes/*/primitives/*", "mode", Type::Integer, {.lo = 0, .hi = 6}},
    {"meshes/*/primitives/*", "targets", Type::ObjectArray, {.min_items = 1}},
    {"meshes/*/primitives/*/attributes", "*", Type::Integer, {.refers_to = "accessors"}},
    {"meshes/*/primitives/*/targets/*", "*", Type::Integer, {.refers_to = "accessors"}},
    {"accessors/*", "bufferView", Type::Integer, {.refers_to = "bufferViews"}},
    {"accessors/*", "byteOffset", Type::Integer, {.lo = 0}},
    {"accessors/*", "componentType", Type::Integer, {.required = true, .list = "5120 5121 5122 5123 5125 5126",
     .instead = "the accessor cannot be read"}},
    {"accessors/*", "normalized", Type::Boolean},
    {"accessors/*", "count", Type::Integer, {.lo = 1, .required = true}},
    {"accessors/*", "type", Type::String, {.required = true}},
    {"accessors/*", "max", Type::NumberArray},
    {"accessors/*", "min", Type::NumberArray},
    {"accessors/*", "sparse", Type::Object},
    {"accessors/*/sparse", "count", Type::Integer, {.lo = 1, .required = true}},
    {"accessors/*/sparse", "indices", Type::Object, {.required = true}},
    {"accessors/*/sparse", "values", Type::Object, {.required = true}},
    {"accessors/*/sparse/indices", "bufferView", Type::Integer, {.refers_to = "bufferViews", .required = true}},
    {"accessors/*/sparse/indices", "byteOffset", Type::Integer, {.lo = 0}},
    {"accessors/*/sparse/indices", "componentType", Type::Integer, {.required = true, .list = "5121 5123 5125",
     .instead = "the accessor cannot be read"}},
    {"accessors/*/sparse/values", "bufferView", Type::Integer, {.refers_to = "bufferViews", .required = true}},
    {"accessors/*/sparse/values", "byteOffset", Type::Integer, {.lo = 0}},
    {"bufferViews/*", "buffer", Type::Integer, {.refers_to = "buffers", .required = true}},
    {"bufferViews/*", "byteOffset", Type::Integer, {.lo = 0}},
    {"bufferViews/*", "byteLength", Type::Integer, {.lo = 1, .required = true}},
    {"bufferViews/*", "byteStride", Type::Integer, {.lo = 4, .hi = 252}},
    {"bufferViews/*", "target", Type::Integer, {.list = "34962 34963", .instead = "ignored"}},
    {"buffers/*", "uri", Type::String},
    {"buffers/*", "byteLength", Type::Integer, {.lo = 1, .required = true}},
    {"materials/*", "pbrMetallicRoughness", Type::Object},
    {"materials/*", "normalTexture", Type::Object},
    {"materials/*", "occlusionTexture", Type::Object},
    {"materials/*", "emissiveTexture", Type::Object},
    {"materials/*", "emissiveFactor", Type::NumberArray, {.lo = 0, .hi = 1, .length = 3}},
    {"materials/*", "alphaMode", Type::String, {.list = "OPAQUE MASK BLEND", .instead = "drawn OPAQUE"}},
    {"materials/*", "alphaCutoff", Type::Number, {.lo = 0}},
    {"materials/*", "doubleSided", Type::Boolean},
    {"materials/*/pbrMetallicRoughness", "baseColorFactor", Type::NumberArray, {.lo = 0, .hi = 1, .length = 4}},
    {"materials/*/pbrMetallicRoughness", "baseColorTexture", Type::Object},
    {"materials/*/pbrMetallicRoughness", "metallicFactor", Type::Number, {.lo = 0, .hi = 1}},
    {"materials/*/pbrMetallicRoughness", "roughnessFactor", Type::Number, {.lo = 0, .hi = 1}},
    {"materials/*/pbrMetallicRoughness", "metallicRoughnessTexture", Type::Object},
    {"materials/*/normalTexture", "scale", Type::Number},
    {"materials/*/occlusionTexture", "strength", Type::Number, {.lo = 0, .hi = 1}},
    {"textures/*", "sampler", Type::Integer, {.refers_to = "samplers"}},
    {"textures/*", "source", Type::Integer, {.refers_to = "images"}},
    {"images/*", "uri", Type::String},
    {"images/*", "mimeType", Type::String, {.list = "image/jpeg image/png", .instead = "the bytes decide the format"}},
    {"images/*", "bufferView", Type::Integer, {.refers_to = "bufferViews"}},
    {"samplers/*", "magFilter", Type::Integer, {.list = "9728 9729", .instead = "the default is used"}},
    {"samplers/*", "minFilter", Type::Integer, {.list = "9728 9729 9984 9985 9986 9987", .instead = "the default is used"}},
    {"samplers/*", "wrapS", Type::Integer, {.list = "33071 33648 10497", .instead = "the default is used"}},
    {"samplers/*", "wrapT", Type::Integer, {.list = "33071 33648 10497", .instead = "the default is used"}},
    {"cameras/*", "type", Type::String, {.required = true, .list = "perspective orthographic", .instead = "the camera is ignored"}},
    {"cameras/*", "perspective", Type::Object},
    {"cameras/*", "orthographic", Type::Object},
    {"cameras/*/perspective", "aspectRatio", Type::Number, {.lo = 0, .lo_open = true}},
    {"cameras/*/perspective", "yfov", Type::Number, {.lo = 0, .lo_open = true, .required = true}},
    {"cameras/*/perspective", "zfar", Type::Number, {.lo = 0, .lo_open = true}},
    {"cameras/*/perspective", "znear", Type::Number, {.lo = 0, .lo_open = true, .required = true}},
    {"cameras/*/orthographic", "xmag", Type::Number, {.required = true}},
    {"cameras/*/orthographic", "ymag", Type::Number, {.required = true}},
    {"cameras/*/orthographic", "zfar", Type::Number, {.lo = 0, .lo_open = true, .required = true}},
    {"cameras/*/orthographic", "znear", Type::Number, {.lo = 0, .required = true}},
    {"skins/*", "inverseBindMatrices", Type::Integer, {.refers_to = "accessors"}},
    {"skins/*", "skeleton", Type::Integer, {.refers_to = "nodes"}},
    {"skins/*", "joints", Type::IntegerArray, {.refers_to = "nodes", .min_items = 1, .unique = true, .required = true}},
    {"animations/*", "channels", Type::ObjectArray, {.min_items = 1, .required = true}},
    {"animations/*", "samplers", Type::ObjectArray, {.min_items = 1, .required = true}},
    {"animations/*/channels/*", "sampler", Type::Integer, {.lo = 0, .required = true}},
    {"animations/*/channels/*", "target", Type::Object, {.required = true}},
    {"animations/*/channels/*/target", "node", Type::Integer, {.refers_to = "nodes"}},
    {"animations/*/channels/*/target", "path", Type::String, {.required = true, .list = "translation rotation scale weights",
     .instead = "channel ignored"}},
    {"animations/*/samplers/*", "input", Type::Integer, {.refers_to = "accessors", .required = true}},
    {"animations/*/samplers/*", "interpolation", Type::String, {.list = "LINEAR STEP CUBICSPLINE", .instead = "played as LINEAR"}},
    {"animations/*/samplers/*", "output", Type::Integer, {.refers_to = "accessors", .required = true}},
    {"extensions/KHR_lights_punctual", "lights", Type::ObjectArray, {.min_items = 1, .required = true}},
    {"extensions/KHR_lights_punctual/lights/*", "type", Type::String, {.required = true, .list = "directional point spot",
     .instead = "the light is ignored"}},
    {"extensions/KHR_lights_punctual/lights/*", "color", Type::NumberArray, {.lo = 0, .hi = 1, .length = 3}},
    {"extensions/KHR_lights_punctual/lights/*", "intensity", Type::Number, {.lo = 0}},
    {"extensions/KHR_lights_punctual/lights/*", "range", Type::Number, {.lo = 0, .lo_open = true}},
    {"extensions/KHR_lights_punctual/lights/*", "spot", Type::Object},
    {"extensions/KHR_lights_punctual/lights/*/spot", "innerConeAngle", Type::Number, {.lo = 0, .hi = kHalfPi}},
    {"extensions/KHR_lights_punctual/lights/*/spot", "outerConeAngle", Type::Number, {.lo = 0, .hi = kHalfPi, .lo_open = true}},
};

// Every texture reference has the same two fields.
const Field kTextureInfoFields[] = {
    {"", "index", Type::Integer, {.refers_to = "textures", .required = true}},
    {"", "texCoord", Type::Integer, {.lo = 0}},
};

struct Checker {
  std::string_view file;
  const json& root;
  std::vector<std::string>& warnings;

  void fail(const std::string& where, const std::string& defect) const { fail_file(file, where, defect); }

  const json* array_at(const char* path) const {
    const json* at = &root;
    std::istringstream parts(path);
    for (std::string key; std::getline(parts, key, '/');) {
      if (!at->is_object() || !at->contains(key)) return nullptr;
      at = &(*at)[key];
    }
    return at->is_array() ? at : nullptr;
  }

  static bool is_integer(const json& v) {
    if (v.is_number_integer()) return true;
    if (!v.is_number_float()) return false;
    const double d = v.get<double>();  // 4.0 is an integer in JSON's sense; 4.5 is not
    return std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9.007199254740992e15;
  }

  static const char* type_name(Type t) {
    switch (t) {
      case Type::Integer: case Type::IntegerArray: return "an integer";
      case Type::Number: case Type::NumberArray: return "a number";
      case Type::Boolean: return "true or false";
      case Type::String: case Type::StringArray: return "a string";
      case Type::Object: case Type::ObjectArray: return "an object";
    }
    return "?";
  }

  static bool has_type(const json& v, Type t) {
    switch (t) {
      case Type::Integer: case Type::IntegerArray: return is_integer(v);
      case Type::Number: case Type::NumberArray: return v.is_number();
      case Type::Boolean: return v.is_boolean();
      case Type::String: case Type::StringArray: return v.is_string();
      case Type::Object: case Type::ObjectArray: return v.is_object();
    }
    return false;
  }

  static std::string number_text(double d) {
    std::ostringstream out;
    out << d;
    return out.str();
  }

  std::string range_text(const Field& f) const {
    std::string lo = f.is.lo == -kInf ? "" : (f.is.lo_open ? "> " : ">= ") + number_text(f.is.lo);
    std::string hi = f.is.hi == kInf ? "" : (f.is.hi_open ? "< " : "<= ") + number_text(f.is.hi);
    return lo.empty() ? hi : hi.empty() ? lo : lo + " and " + hi;
  }

  void check_value(const Field& f, const json& v, const std::string& where) const;
  void check_field(const Field& f, const json& object, const std::string& where) const;
  void walk(const Field& f, const json& at, std::string_view rest, const std::string& where) const;
};

void Checker::check_value(const Field& f, const json& v, const std::string& where) const {
  if (!has_type(v, f.type)) fail(where, v.dump() + " is not " + type_name(f.type));
  if (v.is_number()) {
    const double d = v.get<double>();
    const bool below = f.is.lo_open ? !(d > f.is.lo) : !(d >= f.is.lo);
    const bool above = f.is.hi_open ? !(d < f.is.hi) : !(d <= f.is.hi);
    if (below || above) fail(where, number_text(d) + " is not " + range_text(f));
  }
  if (f.is.refers_to) {
    const json* target = array_at(f.is.refers_to);
    const int64_t index = v.get<int64_t>();
    if (index < 0 || !target || uint64_t(index) >= target->size())
      fail(where, std::string(f.is.refers_to) + " " + std::to_string(index) + " does not exist");
  }
  if (f.is.list) {
    const std::string value = v.is_string() ? v.get<std::string>() : std::to_string(v.get<int64_t>());
    std::istringstream allowed(f.is.list);
    for (std::string item; allowed >> item;)
      if (item == value) return;
    warnings.push_back(std::string(file) + ": " + where + ": '" + value + "' is not one of " + f.is.list + "; " + f.is.instead);
  }
}

void Checker::check_field(const Field& f, const json& object, const std::string& where) const {
  if (!object.contains(f.name)) {
    if (f.is.required) fail(where.empty() ? f.name : where + "." + f.name, "is missing (required)");
    return;
  }
  const std::string at = where.empty() ? f.name : where + "." + f.name;
  const json& v = object[f.name];
  const bool array = f.type == Type::IntegerArray || f.type == Type::NumberArray || f.type == Type::StringArray ||
                     f.type == Type::ObjectArray;
  if (!array) return check_value(f, v, at);
  if (!v.is_array()) fail(at, "is not an array");
  if (v.size() < f.is.min_items) fail(at, "is empty");
  if (f.is.length && v.size() != f.is.length)
    fail(at, "has " + std::to_string(v.size()) + " elements, expected " + std::to_string(f.is.length));
  for (size_t i = 0; i < v.size(); ++i) {
    check_value(f, v[i], at + "[" + std::to_string(i) + "]");
    if (f.is.unique)
      for (size_t j = 0; j < i; ++j)
        if (v[j] == v[i]) fail(at + "[" + std::to_string(i) + "]", v[i].dump() + " repeats element " + std::to_string(j));
  }
}

// Visits every object `rest` leads to from `at`, then checks `f` in it.
void Checker::walk(const Field& f, const json& at, std::string_view rest, const std::string& where) const {
  if (rest.empty()) {
    if (!at.is_object()) return;  // the type rule of the field holding it says so
    if (std::string_view(f.name) != "*") return check_field(f, at, where);
    for (const auto& [key, value] : at.items()) {
      Field member = f;
      member.name = key.c_str();
      check_field(member, at, where);
    }
    return;
  }
  const size_t slash = rest.find('/');
  const std::string key(rest.substr(0, slash));
  const std::string_view next = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
  if (key == "*") {
    if (!at.is_array()) return;
    for (size_t i = 0; i < at.size(); ++i) walk(f, at[i], next, where + "[" + std::to_string(i) + "]");
    return;
  }
  if (!at.is_object() || !at.contains(key)) return;
  walk(f, at[key], next, where.empty() ? key : where + "." + key);
}

// The schema's oneOf, dependencies and "not" clauses: which fields exclude or
// need each other (the validator's ONE_OF_MISMATCH, UNSATISFIED_DEPENDENCY,
// UNDEFINED_PROPERTY and NODE_MATRIX_TRS, all errors).
void check_field_combinations(const Checker& c) {
  const auto each = [&](const char* array, auto&& check) {
    if (const json* items = c.array_at(array))
      for (size_t i = 0; i < items->size(); ++i)
        if ((*items)[i].is_object()) check((*items)[i], std::string(array) + "[" + std::to_string(i) + "]");
  };
  each("cameras", [&](const json& camera, const std::string& where) {
    const std::string type = camera.value("type", json("")).is_string() ? camera["type"].get<std::string>() : "";
    const bool perspective = camera.contains("perspective"), orthographic = camera.contains("orthographic");
    if (perspective && orthographic) c.fail(where, "has both perspective and orthographic");
    if (type == "perspective" && !perspective) c.fail(where + ".perspective", "is missing (the type is perspective)");
    if (type == "orthographic" && !orthographic) c.fail(where + ".orthographic", "is missing (the type is orthographic)");
  });
  each("images", [&](const json& image, const std::string& where) {
    const bool uri = image.contains("uri"), view = image.contains("bufferView");
    if (uri == view) c.fail(where, uri ? "has both uri and bufferView" : "has neither uri nor bufferView");
    if (view && !image.contains("mimeType")) c.fail(where + ".mimeType", "is missing (required with bufferView)");
  });
  each("nodes", [&](const json& node, const std::string& where) {
    if (node.contains("matrix") && (node.contains("translation") || node.contains("rotation") || node.contains("scale")))
      c.fail(where + ".matrix", "is given together with translation, rotation or scale");
  });
}

}  // namespace

void check_json_schema(std::string_view file, const json& root, std::vector<std::string>& warnings) {
  const Checker checker{file, root, warnings};
  // The top-level arrays first: a field inside one is only reached through it.
  constexpr const char* kArrays[] = {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers", "materials",
                                     "textures", "images", "samplers", "cameras", "skins", "animations"};
  for (const char* name : kArrays)
    checker.check_field(Field{"", name, Type::ObjectArray, {.min_items = 1}}, root, "");
  checker.check_field(Field{"", "asset", Type::Object, {.required = true}}, root, "");
  for (const Field& f : kFields) checker.walk(f, root, f.object, "");
  for (const char* info : kTextureInfos)
    for (Field f : kTextureInfoFields) checker.walk(f, root, info, "");
  check_field_combinations(checker);
}

}  // namespace penumbra::scene::detail
