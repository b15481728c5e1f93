#pragma once
// Builds small glTF files in memory for defects the shared corpus lacks: one
// buffer (as a base64 data: URI), views and accessors appended on demand.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"

namespace penumbra::scene::test {

struct CraftedGltf {
  nlohmann::json json = {{"asset", {{"version", "2.0"}}}};
  std::vector<uint8_t> bin;

  int add_view(const void* data, size_t bytes, size_t stride = 0);
  int add_accessor(int view, int component_type, size_t count, const char* type);
  int add_floats(const std::vector<float>& values, const char* type);    // view + FLOAT accessor
  int add_u16(const std::vector<uint16_t>& values, const char* type);    // view + UNSIGNED_SHORT accessor
  // One triangle mesh (POSITION, optional indices) used by node 0 in scene 0.
  void add_triangle_mesh(const std::vector<float>& positions, const std::vector<uint16_t>& indices = {});

  std::string text() const;  // the .gltf, buffer embedded
  Result<Asset> load(const LoadOptions& options = {}) const;
};

std::string base64(const std::vector<uint8_t>& bytes);
Result<Asset> load_text(const std::string& gltf, const std::string& base_dir = "", const LoadOptions& options = {});

}  // namespace penumbra::scene::test
