// tinygltf's file access, confined: a path is read only if it resolves
// (symlinks followed) to a regular file inside the asset's folder and is no
// bigger than the cap. tinygltf 2.7's own callbacks open whatever a URI
// names and size files with a seek that lies for folders (issue 416).
#include <filesystem>
#include <fstream>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

namespace fs = std::filesystem;

// The canonical path of `path` if it is a regular file inside `base`.
bool confined_regular_file(const FsContext& ctx, const std::string& path, fs::path* resolved, uint64_t* size) {
  if (ctx.base_dir.empty()) return false;
  std::error_code ec;
  const fs::path canonical = fs::canonical(fs::path(path), ec);
  if (ec) return false;
  const fs::path base(ctx.base_dir);
  auto [b, c] = std::mismatch(base.begin(), base.end(), canonical.begin(), canonical.end());
  if (b != base.end()) return false;  // not under base
  if (!fs::is_regular_file(canonical, ec) || ec) return false;
  const uintmax_t bytes = fs::file_size(canonical, ec);
  if (ec) return false;
  if (resolved) *resolved = canonical;
  if (size) *size = bytes;
  return true;
}

bool file_exists(const std::string& path, void* user) {
  return confined_regular_file(*static_cast<FsContext*>(user), path, nullptr, nullptr);
}

std::string expand_file_path(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto& ctx = *static_cast<FsContext*>(user);
  fs::path resolved;
  uint64_t size = 0;
  if (!confined_regular_file(ctx, path, &resolved, &size)) {
    if (err) *err += "cannot read '" + path + "' (missing, not a regular file, or outside the asset's folder)\n";
    return false;
  }
  if (size > ctx.max_bytes) {
    if (err) *err += "'" + path + "' is " + std::to_string(size) + " bytes, over the cap of " + std::to_string(ctx.max_bytes) + "\n";
    return false;
  }
  std::ifstream in(resolved, std::ios::binary);
  out->resize(static_cast<size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size))) {
    if (err) *err += "failed to read '" + path + "'\n";
    return false;
  }
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the importer never writes files\n";
  return false;
}

}  // namespace

bool confined_file_exists(const FsContext& ctx, const std::string& path) {
  return confined_regular_file(ctx, path, nullptr, nullptr);
}

tinygltf::FsCallbacks make_fs_callbacks(FsContext* context) {
  return tinygltf::FsCallbacks{&file_exists, &expand_file_path, &read_whole_file, &write_whole_file, context};
}

bool store_encoded_image(tinygltf::Image* image, const int image_index, std::string*, std::string*, int, int,
                         const unsigned char* bytes, int size, void* user) {
  // tinygltf passes bufferView images as a pointer into the buffer it has not
  // range-checked: touch nothing; import_images.cpp reads them after checks.
  if (image->bufferView >= 0) return true;
  // uri / data: images: bytes are tinygltf's own vector, safe to copy.
  auto& store = *static_cast<ImageBytes*>(user);
  if (bytes && size > 0) store.encoded[image_index].assign(bytes, bytes + size);
  return true;
}

}  // namespace penumbra::scene::detail
