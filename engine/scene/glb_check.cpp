// GLB container checks, done before tinygltf sees the bytes: tinygltf 2.7
// accepts some malformed layouts (unaligned chunks) and trusts lengths.
#include <cstring>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

uint32_t read_u32(std::span<const uint8_t> bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);  // GLB is little-endian, like every target we build for
  return v;
}

}  // namespace

GlbChunks check_glb(std::string_view file, std::span<const uint8_t> bytes) {
  if (bytes.size() < 12) fail_file(file, "GLB header", "file has " + std::to_string(bytes.size()) + " bytes, a GLB header needs 12");
  if (read_u32(bytes, 0) != kMagic) fail_file(file, "GLB header", "magic is not 'glTF'");
  const uint32_t version = read_u32(bytes, 4);
  if (version != 2) fail_file(file, "GLB header", "container version " + std::to_string(version) + ", expected 2");
  const uint64_t length = read_u32(bytes, 8);
  if (length != bytes.size())
    fail_file(file, "GLB header", "length " + std::to_string(length) + " differs from the file size " + std::to_string(bytes.size()));

  GlbChunks chunks;
  size_t at = 12;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    const std::string where = "GLB chunk " + std::to_string(chunk);
    if (bytes.size() - at < 8) fail_file(file, where, "truncated chunk header");
    const uint64_t chunk_length = read_u32(bytes, at);
    const uint32_t type = read_u32(bytes, at + 4);
    at += 8;
    if (chunk_length % 4 != 0) fail_file(file, where, "length " + std::to_string(chunk_length) + " is not a multiple of 4");
    if (chunk_length > bytes.size() - at)
      fail_file(file, where, "length " + std::to_string(chunk_length) + " runs past the end of the file");
    if (chunk == 0 && type != kChunkJson) fail_file(file, where, "first chunk is not JSON");
    if (chunk == 0) {
      if (chunk_length == 0) fail_file(file, where, "JSON chunk is empty");
      chunks.json = bytes.subspan(at, chunk_length);
    } else if (type == kChunkJson) {
      fail_file(file, where, "second JSON chunk");
    } else if (type == kChunkBin) {
      if (chunk != 1) fail_file(file, where, "BIN chunk is not the second chunk");
      chunks.has_bin = true;
    }
    // Other chunk types are skipped, as the spec says.
    at += chunk_length;
  }
  if (chunks.json.empty()) fail_file(file, "GLB header", "no JSON chunk");
  return chunks;
}

}  // namespace penumbra::scene::detail
