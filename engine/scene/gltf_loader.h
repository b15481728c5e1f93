#pragma once
// glTF 2.0 import: .gltf (external or data: URI buffers) and .glb, validated
// into a scene::Asset. A file either loads completely or gives one error line
// ("Fox.glb: meshes[0].primitives[0].attributes.JOINTS_0: joint index 31 >=
// skin joint count 24"); nothing of a failed file is returned.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/result.h"
#include "scene/asset.h"

namespace penumbra::scene {

// Caps checked before anything of that size is allocated: a hostile file
// can cost at most about these amounts. The file and buffer caps leave room
// for a 16 M-triangle scene (contentgen's is a 337 MB .glb).
struct LoadOptions {
  uint64_t max_file_bytes = 1ull << 30;            // the .gltf/.glb itself, and each external file
  uint64_t max_buffer_bytes_total = 1ull << 30;    // sum of buffers[].byteLength
  uint64_t max_image_pixels = 8192ull * 8192ull;   // per image, width * height
  uint32_t max_json_depth = 64;                    // nesting of [ and {
  uint64_t max_accessor_count = 1ull << 24;        // accessors[].count and sparse.count
  uint64_t max_array_length = 1ull << 20;          // any top-level array (nodes, meshes, ...)
};

// Reads `path`; external files resolve inside its folder only.
Result<Asset> load_gltf(const std::string& path, const LoadOptions& options = {});

// `bytes` is a .gltf or .glb (detected from the GLB magic, else from a ".glb"
// display name). `display_name` starts every message. `base_dir` is the
// folder external URIs resolve in; empty: no external files at all.
Result<Asset> load_gltf_from_memory(std::span<const uint8_t> bytes, std::string_view display_name,
                                    const std::string& base_dir, const LoadOptions& options = {});

}  // namespace penumbra::scene
