#include "crafted_gltf.h"

#include <algorithm>
#include <cstring>

namespace penumbra::scene::test {

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0u);
    out += abc[(n >> 18) & 63];
    out += abc[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? abc[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? abc[n & 63] : '=';
  }
  return out;
}

int CraftedGltf::add_view(const void* data, size_t bytes, size_t stride) {
  while (bin.size() % 4) bin.push_back(0);
  const size_t offset = bin.size();
  bin.resize(offset + bytes);
  std::memcpy(bin.data() + offset, data, bytes);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
  if (stride) view["byteStride"] = stride;
  json["bufferViews"].push_back(view);
  return int(json["bufferViews"].size() - 1);
}

int CraftedGltf::add_accessor(int view, int component_type, size_t count, const char* type) {
  json["accessors"].push_back({{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}});
  return int(json["accessors"].size() - 1);
}

// Components of an accessor type: SCALAR 1, VECn n, MATn n * n.
static size_t components(const char* type) {
  const std::string t(type);
  if (t == "SCALAR") return 1;
  const size_t n = size_t(t[3] - '0');
  return t.rfind("MAT", 0) == 0 ? n * n : n;
}

int CraftedGltf::add_floats(const std::vector<float>& values, const char* type) {
  const size_t comps = components(type);
  return add_accessor(add_view(values.data(), values.size() * 4), 5126, values.size() / comps, type);
}

int CraftedGltf::add_u16(const std::vector<uint16_t>& values, const char* type) {
  const size_t comps = components(type);
  return add_accessor(add_view(values.data(), values.size() * 2), 5123, values.size() / comps, type);
}

void CraftedGltf::add_triangle_mesh(const std::vector<float>& positions, const std::vector<uint16_t>& indices) {
  const int position = add_floats(positions, "VEC3");
  // glTF requires POSITION's min and max.
  if (!positions.empty()) {
    nlohmann::json lo = nlohmann::json::array(), hi = nlohmann::json::array();
    for (size_t c = 0; c < 3; ++c) {
      float l = positions[c], h = positions[c];
      for (size_t i = c; i < positions.size(); i += 3) l = std::min(l, positions[i]), h = std::max(h, positions[i]);
      lo.push_back(l);
      hi.push_back(h);
    }
    json["accessors"][size_t(position)]["min"] = lo;
    json["accessors"][size_t(position)]["max"] = hi;
  }
  nlohmann::json primitive = {{"attributes", {{"POSITION", position}}}};
  if (!indices.empty()) primitive["indices"] = add_u16(indices, "SCALAR");
  json["meshes"].push_back({{"primitives", {primitive}}});
  if (!json.contains("nodes")) json["nodes"].push_back({{"mesh", 0}});
  json["scenes"] = {{{"nodes", {0}}}};
}

std::string CraftedGltf::text() const {
  nlohmann::json out = json;
  if (!bin.empty())
    out["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
  return out.dump();
}

Result<Asset> CraftedGltf::load(const LoadOptions& options) const { return load_text(text(), "", options); }

Result<Asset> load_text(const std::string& gltf, const std::string& base_dir, const LoadOptions& options) {
  return load_gltf_from_memory(std::span(reinterpret_cast<const uint8_t*>(gltf.data()), gltf.size()), "test.gltf", base_dir, options);
}

}  // namespace penumbra::scene::test
