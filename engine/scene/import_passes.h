#pragma once
// Internal to scene/: the passes loader.cpp runs, in order, over a model
// tinygltf has parsed. Each validates what it reads and throws ImportFailure
// on the first defect.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/import_context.h"

namespace penumbra::scene::detail {

// --- before tinygltf ---------------------------------------------------------
struct FsContext {
  std::string base_dir;  // canonical; empty: nothing may be read
  uint64_t max_bytes = 0;
};
// True if `path` is a regular file inside ctx.base_dir (symlinks resolved).
bool confined_file_exists(const FsContext& ctx, const std::string& path);

struct GlbChunks {
  std::span<const uint8_t> json;
  bool has_bin = false;
};
// Header, version, total length and chunk layout, so tinygltf only ever sees a
// well-formed container.
GlbChunks check_glb(std::string_view file, std::span<const uint8_t> bytes);
// Deepest [ / { nesting, counting outside strings; stops early past `limit`.
uint32_t json_depth(std::span<const uint8_t> json, uint32_t limit);
// Version, required extensions, URIs, caps on sizes and counts (JSON parsed
// with nlohmann, before tinygltf allocates anything from these numbers).
// External buffer files must exist in `fs`'s folder.
JsonFacts precheck_json(std::string_view file, std::span<const uint8_t> json, bool is_glb,
                        const LoadOptions& options, const FsContext& fs, std::vector<std::string>& warnings);

// --- URIs ----------------------------------------------------------------------
// Empty when `uri` is a safe relative path (written to *decoded), else why not.
std::string check_relative_uri(std::string_view uri, std::string* decoded);
// Parses "data:<mime>[;base64],<payload>"; empty on success, else why not.
std::string check_data_uri(std::string_view uri, uint64_t* decoded_bytes);

// --- tinygltf callbacks (fs_callbacks.cpp) --------------------------------------
tinygltf::FsCallbacks make_fs_callbacks(FsContext* context);
bool store_encoded_image(tinygltf::Image* image, const int image_index, std::string* err, std::string* warn,
                         int req_width, int req_height, const unsigned char* bytes, int size, void* user);

// --- after tinygltf ------------------------------------------------------------
void validate_buffers_and_views(const ImportContext& ctx);
void validate_all_accessors(const ImportContext& ctx);
void import_nodes(const ImportContext& ctx, Asset& asset);       // + scenes
void import_meshes(const ImportContext& ctx, Asset& asset);
void check_skinned_joints(const ImportContext& ctx, const Asset& asset);
void import_skins(const ImportContext& ctx, Asset& asset);
void import_animations(const ImportContext& ctx, Asset& asset);
void import_materials(const ImportContext& ctx, Asset& asset);
void import_images(const ImportContext& ctx, Asset& asset);
void import_cameras_and_lights(const ImportContext& ctx, Asset& asset);  // + area lights

}  // namespace penumbra::scene::detail
