// The JSON pre-scan: what must be refused before tinygltf parses the file,
// because tinygltf would allocate from it, open a file for it, or not check
// it at all. The depth of nesting is already bounded (json_depth), so
// nlohmann's recursive parser is safe here.
#include <algorithm>

#include <nlohmann/json.hpp>

#include "scene/import_passes.h"
#include "scene/json_schema.h"

namespace penumbra::scene::detail {
namespace {

using nlohmann::json;

// Extensions whose absence from our importer would change what the file
// means; a file may require only these.
constexpr std::string_view kSupportedRequired[] = {"KHR_lights_punctual"};

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

uint64_t checked_size(std::string_view file, const json& value, const std::string& where, uint64_t cap) {
  if (!value.is_number_integer() && !value.is_number_unsigned())
    fail_file(file, where, "is not an integer");
  if (value.is_number_integer() && value.get<int64_t>() < 0) fail_file(file, where, "is negative");
  const uint64_t v = value.get<uint64_t>();
  if (v > cap) fail_file(file, where, std::to_string(v) + " is over the cap of " + std::to_string(cap));
  return v;
}

void check_version(std::string_view file, const json& root, std::vector<std::string>& warnings) {
  const auto asset = root.find("asset");
  if (asset == root.end() || !asset->is_object()) fail_file(file, "asset", "missing");
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string()) fail_file(file, "asset.version", "missing");
  const std::string v = version->get<std::string>();
  // The schema's pattern: ^[0-9]+\.[0-9]+$
  const size_t dot = v.find('.');
  const auto digits = [](std::string_view d) {
    return !d.empty() && std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (dot == std::string::npos || !digits(std::string_view(v).substr(0, dot)) || !digits(std::string_view(v).substr(dot + 1)))
    fail_file(file, "asset.version", "'" + v + "' is not of the form major.minor");
  if (v.substr(0, dot) != "2") fail_file(file, "asset.version", "glTF " + v + " is not supported (only 2.x)");
  if (v.substr(dot + 1) != "0")
    warnings.push_back(std::string(file) + ": asset.version: glTF " + v + " is newer than 2.0; loading it as 2.0");
}

// Buffers are required data: a missing file is an error named here, where
// the JSON path is known (images fall back to an empty image instead).
void check_uris(std::string_view file, const json& root, const char* array, bool is_glb, const FsContext& fs,
                std::vector<std::string>& warnings, std::vector<uint64_t>* data_uri_lengths) {
  const auto it = root.find(array);
  if (it == root.end() || !it->is_array()) return;
  for (size_t i = 0; i < it->size(); ++i) {
    const json& item = (*it)[i];
    if (data_uri_lengths) data_uri_lengths->push_back(UINT64_MAX);
    if (!item.is_object() || !item.contains("uri")) continue;
    const std::string where = std::string(array) + "[" + std::to_string(i) + "].uri";
    if (!item["uri"].is_string()) fail_file(file, where, "is not a string");
    const std::string uri = item["uri"].get<std::string>();
    std::string why;
    if (is_data_uri(uri)) {
      uint64_t bytes = 0;
      why = check_data_uri(uri, &bytes);
      if (data_uri_lengths) data_uri_lengths->back() = bytes;
      if (why.empty() && is_glb && data_uri_lengths)
        warnings.push_back(std::string(file) + ": " + where + ": a GLB buffer uses a data: URI");
    } else {
      std::string decoded;
      why = check_relative_uri(uri, &decoded);
      if (why.empty() && data_uri_lengths) {
        if (fs.base_dir.empty()) why = "external file '" + uri + "' but no folder to read it from";
        else if (!confined_file_exists(fs, fs.base_dir + "/" + decoded)) why = "'" + uri + "' is not a regular file in the asset's folder";
      }
    }
    if (!why.empty()) fail_file(file, where, why);
  }
}

// tinygltf hands our image callback a pointer computed from an image's
// bufferView before checking that range: make sure it lies in its buffer.
void check_image_views(std::string_view file, const json& root, const JsonFacts& facts) {
  const auto images = root.find("images");
  const auto views = root.find("bufferViews");
  if (images == root.end() || !images->is_array()) return;
  for (size_t i = 0; i < images->size(); ++i) {
    const json& image = (*images)[i];
    if (!image.is_object() || !image.contains("bufferView")) continue;
    const std::string where = "images[" + std::to_string(i) + "].bufferView";
    const json& index = image["bufferView"];
    if (!index.is_number_unsigned() || views == root.end() || !views->is_array() || index.get<uint64_t>() >= views->size())
      fail_file(file, where, "does not name a bufferView");
    const json& view = (*views)[index.get<size_t>()];
    const json buffer = view.value("buffer", json(-1));
    const json offset = view.value("byteOffset", json(0));
    const json length = view.value("byteLength", json(0));
    if (!buffer.is_number_unsigned() || buffer.get<uint64_t>() >= facts.buffer_byte_lengths.size() ||
        !offset.is_number_unsigned() || !length.is_number_unsigned())
      fail_file(file, where, "bufferView " + index.dump() + " has no valid buffer, byteOffset or byteLength");
    const uint64_t o = offset.get<uint64_t>(), n = length.get<uint64_t>();
    const uint64_t cap = facts.buffer_byte_lengths[buffer.get<size_t>()];
    if (o > cap || n > cap - o) fail_file(file, where, "bufferView " + index.dump() + " runs past buffer " + buffer.dump());
  }
}

// Integer fields the schema bounds below by 0 (offsets) that tinygltf reads
// into unsigned types without a word: -4 would wrap or fall back to 0. The
// Khronos validator's VALUE_NOT_IN_RANGE, an error.
void check_offsets(std::string_view file, const json& root, const char* array, const char* field) {
  const auto it = root.find(array);
  if (it == root.end() || !it->is_array()) return;
  for (size_t i = 0; i < it->size(); ++i) {
    const json& item = (*it)[i];
    if (!item.is_object() || !item.contains(field)) continue;
    checked_size(file, item[field], std::string(array) + "[" + std::to_string(i) + "]." + field, UINT64_MAX);
  }
}

// Fields tinygltf refuses with a message that names no object: said here
// with the JSON path instead.
void check_named_fields(std::string_view file, const json& root) {
  const auto array = [&](const char* name) -> const json* {
    const auto it = root.find(name);
    return it != root.end() && it->is_array() ? &*it : nullptr;
  };
  if (const json* views = array("bufferViews"))
    for (size_t i = 0; i < views->size(); ++i) {
      const json& v = (*views)[i];
      if (!v.is_object() || !v.contains("byteStride")) continue;
      const std::string where = "bufferViews[" + std::to_string(i) + "].byteStride";
      const uint64_t stride = checked_size(file, v["byteStride"], where, UINT64_MAX);
      if (stride < 4 || stride > 252 || stride % 4 != 0)
        fail_file(file, where, std::to_string(stride) + " is not a multiple of 4 from 4 to 252");
    }
  const json* accessors = array("accessors");
  constexpr std::string_view kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
  if (accessors)
    for (size_t i = 0; i < accessors->size(); ++i) {
      const json& a = (*accessors)[i];
      if (!a.is_object() || !a.contains("type")) continue;
      const std::string type = a["type"].is_string() ? a["type"].get<std::string>() : a["type"].dump();
      if (std::find(std::begin(kTypes), std::end(kTypes), type) == std::end(kTypes))
        fail_file(file, "accessors[" + std::to_string(i) + "].type", "'" + type + "' is not SCALAR, VEC2-4 or MAT2-4");
    }
  const size_t accessor_count = accessors ? accessors->size() : 0;
  if (const json* meshes = array("meshes"))
    for (size_t m = 0; m < meshes->size(); ++m) {
      const json& mesh = (*meshes)[m];
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
      for (size_t p = 0; p < mesh["primitives"].size(); ++p) {
        const json& primitive = mesh["primitives"][p];
        if (!primitive.is_object() || !primitive.contains("indices")) continue;
        const std::string where = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].indices";
        const uint64_t index = checked_size(file, primitive["indices"], where, UINT64_MAX);
        if (index >= accessor_count) fail_file(file, where, "accessor " + std::to_string(index) + " does not exist");
      }
    }
}

// tinygltf refuses a camera type outside the schema's list, which the
// validator only warns about: such a camera is made a valid one in the JSON
// tinygltf parses, and no node uses it (import_cameras_and_lights).
void ignore_unknown_cameras(const json& root, JsonFacts& facts) {
  const auto cameras = root.find("cameras");
  if (cameras == root.end()) return;
  json rewritten;
  for (size_t i = 0; i < cameras->size(); ++i) {
    const json& type = (*cameras)[i]["type"];  // a string: the schema check said so
    if (type == "perspective" || type == "orthographic") continue;
    if (rewritten.is_null()) rewritten = root;
    rewritten["cameras"][i] = {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 1.0}}}};
    facts.ignored_cameras.push_back(int(i));
  }
  if (!rewritten.is_null()) facts.rewritten_json = rewritten.dump();
}

}  // namespace

JsonFacts precheck_json(std::string_view file, std::span<const uint8_t> bytes, bool is_glb, const LoadOptions& options,
                        const FsContext& fs, std::vector<std::string>& warnings) {
  json root;
  try {
    root = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    fail_file(file, "JSON", e.what());
  }
  if (!root.is_object()) fail_file(file, "JSON", "the top level is not an object");
  check_version(file, root, warnings);

  for (const auto& [key, value] : root.items())
    if (value.is_array() && value.size() > options.max_array_length)
      fail_file(file, key, std::to_string(value.size()) + " entries, over the cap of " + std::to_string(options.max_array_length));

  if (const auto req = root.find("extensionsRequired"); req != root.end() && req->is_array())
    for (size_t i = 0; i < req->size(); ++i) {
      const std::string name = (*req)[i].is_string() ? (*req)[i].get<std::string>() : std::string("?");
      if (std::find(std::begin(kSupportedRequired), std::end(kSupportedRequired), name) == std::end(kSupportedRequired))
        fail_file(file, "extensionsRequired[" + std::to_string(i) + "]", "extension '" + name + "' is required but not supported");
    }

  JsonFacts facts;
  std::vector<uint64_t> data_uri_lengths;
  check_uris(file, root, "buffers", is_glb, fs, warnings, &data_uri_lengths);
  check_uris(file, root, "images", is_glb, fs, warnings, nullptr);

  uint64_t total = 0;
  if (const auto buffers = root.find("buffers"); buffers != root.end() && buffers->is_array())
    for (size_t i = 0; i < buffers->size(); ++i) {
      const std::string where = "buffers[" + std::to_string(i) + "].byteLength";
      const json& b = (*buffers)[i];
      if (!b.is_object() || !b.contains("byteLength")) fail_file(file, where, "missing");
      const uint64_t length = checked_size(file, b["byteLength"], where, options.max_buffer_bytes_total);
      total += length;
      if (!is_glb && !b.contains("uri"))
        fail_file(file, "buffers[" + std::to_string(i) + "].uri", "missing (only a GLB's buffer 0 may omit it)");
      if (total > options.max_buffer_bytes_total)
        fail_file(file, where, "buffers total over the cap of " + std::to_string(options.max_buffer_bytes_total) + " bytes");
      if (data_uri_lengths[i] != UINT64_MAX && data_uri_lengths[i] != length)
        fail_file(file, where, std::to_string(length) + " differs from the data: URI's " + std::to_string(data_uri_lengths[i]) + " bytes");
      facts.buffer_byte_lengths.push_back(length);
    }

  if (const auto accessors = root.find("accessors"); accessors != root.end() && accessors->is_array())
    for (size_t i = 0; i < accessors->size(); ++i) {
      const json& a = (*accessors)[i];
      const std::string where = "accessors[" + std::to_string(i) + "]";
      if (!a.is_object()) fail_file(file, where, "is not an object");
      if (a.contains("count")) checked_size(file, a["count"], where + ".count", options.max_accessor_count);
      if (a.contains("sparse") && a["sparse"].is_object() && a["sparse"].contains("count"))
        checked_size(file, a["sparse"]["count"], where + ".sparse.count", options.max_accessor_count);
    }
  check_offsets(file, root, "accessors", "byteOffset");
  check_offsets(file, root, "bufferViews", "byteOffset");
  check_named_fields(file, root);
  check_image_views(file, root, facts);
  check_json_schema(file, root, warnings);
  if (const auto images = root.find("images"); images != root.end())
    for (const json& image : *images) facts.image_mime_types.push_back(image.value("mimeType", std::string()));
  ignore_unknown_cameras(root, facts);
  return facts;
}

}  // namespace penumbra::scene::detail
