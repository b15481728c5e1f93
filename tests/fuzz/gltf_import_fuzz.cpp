// libFuzzer entry point: any bytes, as .gltf or .glb, through the whole
// importer with no external files and tight caps. A crash, a sanitizer
// report, an uncaught exception or an allocation past libFuzzer's limits is
// a bug; a rejected file is the expected outcome for almost every input.
#include <cstddef>
#include <cstdint>
#include <span>

#include "scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  penumbra::scene::LoadOptions options;
  options.max_file_bytes = 1u << 20;
  options.max_buffer_bytes_total = 16u << 20;
  options.max_image_pixels = 1024u * 1024u;
  options.max_accessor_count = 1u << 16;
  options.max_array_length = 4096;
  options.max_json_depth = 64;
  const std::span<const uint8_t> bytes(data, size);
  // The first byte picks the container guess, so both paths get explored.
  const char* name = (size > 0 && (data[0] & 1)) ? "fuzz.glb" : "fuzz.gltf";
  const auto result = penumbra::scene::load_gltf_from_memory(bytes, name, "", options);
  if (result.ok()) {
    // Touch what a consumer would, so bad indices in a "valid" Asset show up.
    const auto& asset = result.value();
    for (int root : asset.scene_roots) (void)asset.nodes.at(static_cast<size_t>(root));
    for (const auto& node : asset.nodes)
      if (node.mesh >= 0) (void)asset.meshes.at(static_cast<size_t>(node.mesh));
  }
  return 0;
}
