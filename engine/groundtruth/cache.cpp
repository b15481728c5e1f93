#include "groundtruth/cache.h"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <system_error>

#include "core/log.h"
#include "metrics/pfm.h"

namespace penumbra::groundtruth {
namespace {

constexpr uint64_t kFnvPrime = 0x100000001b3ull;

std::string hex_float(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", value);
  return buffer;
}

std::string hex64(uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016" PRIx64, value);
  return buffer;
}

void append_vec3(std::string& out, const glm::vec3& v) {
  out += hex_float(v.x) + ' ' + hex_float(v.y) + ' ' + hex_float(v.z);
}

std::string describe_common(const char* mode, uint64_t geometry_hash, const Camera& camera, double time) {
  std::string text = "penumbra-groundtruth v1\nmode ";
  text += mode;
  text += "\ngeometry " + hex64(geometry_hash) + "\ncamera " + std::to_string(camera.width) + 'x' +
          std::to_string(camera.height) + " eye ";
  append_vec3(text, camera.position);
  text += "\nview_projection";
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) text += ' ' + hex_float(camera.view_projection[column][row]);
  text += "\ntime " + hex_float(time) + '\n';
  return text;
}

std::optional<std::string> read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

// Writes through a name unique to this process, then renames over `path`.
template <class WriteFn>
Status write_atomically(const std::filesystem::path& path, WriteFn&& write) {
  const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
  Status written = write(temporary);
  if (!written) return written;
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) return Error{path.string() + ": cannot store cache file: " + error.message()};
  return Ok{};
}

}  // namespace

uint64_t fnv1a64(std::span<const std::byte> bytes, uint64_t hash) {
  for (std::byte b : bytes) hash = (hash ^ static_cast<uint64_t>(b)) * kFnvPrime;
  return hash;
}

uint64_t fnv1a64(std::string_view text, uint64_t hash) { return fnv1a64(std::as_bytes(std::span(text)), hash); }

uint64_t hash_geometry(std::span<const glm::vec3> positions, std::span<const uint32_t> indices, uint64_t hash) {
  // Counts first, so moving the boundary between positions and indices changes the hash.
  const uint64_t counts[2] = {positions.size(), indices.size()};
  hash = fnv1a64(std::as_bytes(std::span(counts)), hash);
  hash = fnv1a64(std::as_bytes(positions), hash);
  return fnv1a64(std::as_bytes(indices), hash);
}

std::string describe_converged(uint64_t geometry_hash, const Camera& camera, double time, const RectLight& light,
                               const ConvergedOptions& options) {
  std::string text = describe_common("converged", geometry_hash, camera, time);
  text += "light center ";
  append_vec3(text, light.center);
  text += " u ";
  append_vec3(text, light.axis_u);
  text += " v ";
  append_vec3(text, light.axis_v);
  text += " half " + hex_float(light.half_width) + ' ' + hex_float(light.half_height) + '\n';
  text += "strata " + std::to_string(options.strata_per_axis) + "\nseed " + std::to_string(options.seed) + '\n';
  return text;
}

std::string describe_matched(uint64_t geometry_hash, const Camera& camera, double time,
                             std::span<const glm::vec3> light_samples) {
  std::string text = describe_common("matched", geometry_hash, camera, time);
  text += "samples " + std::to_string(light_samples.size()) + '\n';
  for (const glm::vec3& sample : light_samples) {
    append_vec3(text, sample);
    text += '\n';
  }
  return text;
}

std::filesystem::path cache_file(const std::filesystem::path& dir, std::string_view key_text) {
  return dir / ("gt_" + hex64(fnv1a64(key_text)) + ".pfm");
}

Result<CachedImage> cached_ground_truth(const std::filesystem::path& dir, std::string_view key_text,
                                        const std::function<metrics::VisibilityImage()>& compute) {
  const std::filesystem::path image_path = cache_file(dir, key_text);
  std::filesystem::path key_path = image_path;
  key_path.replace_extension(".key");

  if (const std::optional<std::string> stored_key = read_text(key_path); stored_key && *stored_key == key_text) {
    Result<metrics::VisibilityImage> stored = metrics::read_visibility_pfm(image_path.string());
    if (stored) return CachedImage{std::move(stored).value(), true};
    PENUMBRA_WARN("ground-truth cache: %s; recomputing", stored.error().message.c_str());
  }

  CachedImage computed{compute(), false};
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) return Error{dir.string() + ": cannot create cache directory: " + error.message()};
  // Image first, key second: a key file only ever names a complete image.
  Status stored = write_atomically(image_path, [&](const std::filesystem::path& path) {
    return metrics::write_visibility_pfm(path.string(), computed.image);
  });
  if (!stored) return stored.error();
  stored = write_atomically(key_path, [&](const std::filesystem::path& path) -> Status {
    std::ofstream file(path, std::ios::binary);
    file << key_text;
    file.close();
    if (!file) return Error{path.string() + ": cannot write cache key"};
    return Ok{};
  });
  if (!stored) return stored.error();
  return computed;
}

}  // namespace penumbra::groundtruth
