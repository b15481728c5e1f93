// load_gltf / load_gltf_from_memory: the order of checks around tinygltf.
//   1. file size cap, GLB container layout, JSON nesting depth, JSON pre-scan
//      (version, required extensions, URIs, size caps) -- before tinygltf;
//   2. tinygltf with our file callbacks and image callback, inside try/catch;
//   3. our validation and decode passes into an Asset.
// Any failure becomes one Error line; the half-built Asset is dropped.
#include <cstring>
#include <filesystem>
#include <fstream>

#include "scene/import_passes.h"

namespace penumbra::scene {
namespace detail {

std::string one_line(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out.push_back(c);
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

void fail_file(std::string_view file, std::string_view where, const std::string& defect) {
  throw ImportFailure{one_line(std::string(file) + ": " + std::string(where) + ": " + defect)};
}

void ImportContext::fail(std::string_view where, const std::string& defect) const { fail_file(file, where, defect); }

void ImportContext::warn(std::string_view where, const std::string& defect) const {
  warnings->push_back(one_line(file + ": " + std::string(where) + ": " + defect));
}

namespace {

bool ends_with_glb(std::string_view name) {
  if (name.size() < 4) return false;
  std::string ext(name.substr(name.size() - 4));
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".glb";
}

// tinygltf's messages, one per line; "property is missing" for an optional
// inverseBindMatrices is not a defect (glTF 2.0 makes it optional).
void add_tinygltf_warnings(const std::string& file, const std::string& text, std::vector<std::string>& warnings) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = one_line(text.substr(start, end - start));
    if (!line.empty() && line.find("'inverseBindMatrices' property is missing") == std::string::npos)
      warnings.push_back(file + ": tinygltf: " + line);
    start = end + 1;
  }
}

// The file with its JSON replaced by `text`: the text itself, or for a GLB
// the container rebuilt around it (the JSON chunk padded with spaces, the
// chunks after it as they were).
std::vector<uint8_t> with_json(std::span<const uint8_t> bytes, std::span<const uint8_t> json, bool is_glb, const std::string& text) {
  if (!is_glb) return std::vector<uint8_t>(text.begin(), text.end());
  std::string padded = text;
  while (padded.size() % 4) padded += ' ';
  const size_t rest = size_t(bytes.data() + bytes.size() - (json.data() + json.size()));
  std::vector<uint8_t> out(12 + 8 + padded.size());
  const auto put = [&](size_t at, uint32_t v) { std::memcpy(out.data() + at, &v, 4); };  // little-endian, as GLB is
  std::memcpy(out.data(), "glTF", 4);
  put(4, 2);
  put(8, uint32_t(out.size() + rest));
  put(12, uint32_t(padded.size()));
  std::memcpy(out.data() + 16, "JSON", 4);
  std::memcpy(out.data() + 20, padded.data(), padded.size());
  out.insert(out.end(), json.data() + json.size(), bytes.data() + bytes.size());
  return out;
}

Asset import(std::span<const uint8_t> bytes, const std::string& file, const std::string& base_dir, const LoadOptions& options) {
  std::vector<std::string> warnings;
  if (bytes.empty()) fail_file(file, "file", "is empty");
  if (bytes.size() > options.max_file_bytes) fail_file(file, "file", std::to_string(bytes.size()) + " bytes is over the cap");
  const bool is_glb = (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0) || ends_with_glb(file);
  std::span<const uint8_t> json = bytes;
  if (is_glb) json = check_glb(file, bytes).json;
  if (json_depth(json, options.max_json_depth) > options.max_json_depth)
    fail_file(file, "JSON", "nesting deeper than " + std::to_string(options.max_json_depth) + " levels");
  tinygltf::Model model;
  ImageBytes image_bytes;
  FsContext fs_context;
  if (!base_dir.empty()) {
    std::error_code ec;
    fs_context.base_dir = std::filesystem::canonical(base_dir, ec).string();
    if (ec) fail_file(file, "file", "folder '" + base_dir + "' cannot be resolved");
  }
  fs_context.max_bytes = options.max_file_bytes;
  JsonFacts facts = precheck_json(file, json, is_glb, options, fs_context, warnings);

  // What tinygltf parses: the file, or it with the pre-scan's rewritten JSON.
  std::vector<uint8_t> rewritten;
  if (!facts.rewritten_json.empty()) {
    rewritten = with_json(bytes, json, is_glb, facts.rewritten_json);
    bytes = rewritten;
  }
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(make_fs_callbacks(&fs_context));
  loader.SetImageLoader(&store_encoded_image, &image_bytes);
  std::string err, warn;
  bool ok = false;
  // tinygltf's JoinPath needs a base; "" would make URIs resolve against the
  // process's working folder, which our callbacks refuse anyway.
  const std::string tinygltf_base = fs_context.base_dir;
  if (is_glb) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), tinygltf_base);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                    static_cast<unsigned int>(bytes.size()), tinygltf_base);
  }
  if (!ok) {
    const std::string first = one_line(err.substr(0, err.find('\n')));
    fail_file(file, "tinygltf", first.empty() ? std::string("failed without a message") : first);
  }
  add_tinygltf_warnings(file, err, warnings);  // success with text in err: everything it could mean is re-checked below
  add_tinygltf_warnings(file, warn, warnings);

  Asset asset;
  asset.source_name = file;
  detail::ImportContext ctx{model, options, file, std::move(facts), std::move(image_bytes), &warnings};
  validate_buffers_and_views(ctx);
  validate_all_accessors(ctx);
  import_nodes(ctx, asset);
  import_materials(ctx, asset);
  import_meshes(ctx, asset);
  import_skins(ctx, asset);
  check_skinned_joints(ctx, asset);
  import_animations(ctx, asset);
  import_images(ctx, asset);
  import_cameras_and_lights(ctx, asset);
  asset.warnings = std::move(warnings);
  return asset;
}

}  // namespace
}  // namespace detail

Result<Asset> load_gltf_from_memory(std::span<const uint8_t> bytes, std::string_view display_name, const std::string& base_dir,
                                    const LoadOptions& options) {
  const std::string file(display_name);
  try {
    return detail::import(bytes, file, base_dir, options);
  } catch (const detail::ImportFailure& failure) {
    return Error{failure.message};
  } catch (const std::bad_alloc&) {
    return Error{file + ": out of memory while importing"};
  } catch (const std::exception& e) {
    return Error{detail::one_line(file + ": import failed: " + e.what())};
  } catch (...) {
    return Error{file + ": import failed with an unknown exception"};
  }
}

Result<Asset> load_gltf(const std::string& path, const LoadOptions& options) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string file = p.filename().string();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return Error{file + ": file: not found or not a regular file"};
  const uintmax_t size = fs::file_size(p, ec);
  if (ec) return Error{file + ": file: cannot read its size"};
  if (size > options.max_file_bytes) return Error{file + ": file: " + std::to_string(size) + " bytes is over the cap"};
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  std::ifstream in(p, std::ios::binary);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    return Error{file + ": file: read failed"};
  const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  return load_gltf_from_memory(bytes, file, folder.string(), options);
}

}  // namespace penumbra::scene
