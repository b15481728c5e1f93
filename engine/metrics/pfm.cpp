#include "metrics/pfm.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/assert.h"

namespace penumbra::metrics {
namespace {

// Larger than any screen we compare; keeps a corrupt header from asking for
// terabytes before the size check against the file runs.
constexpr uint64_t kMaxPixels = uint64_t{1} << 28;

// Reads one whitespace-separated header token starting at `pos`.
bool next_token(const std::string& data, size_t& pos, std::string& token) {
  while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
  const size_t start = pos;
  while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
  token = data.substr(start, pos - start);
  return !token.empty();
}

bool parse_dimension(const std::string& token, uint32_t& out) {
  if (token.empty() || token.size() > 9) return false;
  for (char c : token)
    if (c < '0' || c > '9') return false;
  out = static_cast<uint32_t>(std::stoul(token));
  return out > 0;
}

}  // namespace

Status write_pfm(const std::string& path, uint32_t width, uint32_t height, std::span<const float> values) {
  PENUMBRA_ASSERT(values.size() == size_t{width} * height,
                  "write_pfm: " + std::to_string(values.size()) + " values for a " + std::to_string(width) + "x" +
                      std::to_string(height) + " image");
  static_assert(std::endian::native == std::endian::little, "write_pfm writes host floats as little-endian");
  std::ofstream file(path, std::ios::binary);
  if (!file) return Error{path + ": cannot open for writing"};
  file << "Pf\n" << width << ' ' << height << "\n-1.0\n";
  for (uint32_t row = height; row-- > 0;)  // PFM stores the bottom row first
    file.write(reinterpret_cast<const char*>(values.data() + size_t{row} * width),
               static_cast<std::streamsize>(sizeof(float) * width));
  file.close();
  if (!file) return Error{path + ": write failed"};
  return Ok{};
}

Result<FloatImage> read_pfm(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{path + ": cannot open"};
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  size_t pos = 0;
  std::string magic, w, h, scale_text;
  if (!next_token(data, pos, magic)) return Error{path + ": empty file, not a PFM"};
  if (magic == "PF") return Error{path + ": colour PFM (PF); only grayscale (Pf) is supported"};
  if (magic != "Pf") return Error{path + ": not a grayscale PFM (expected \"Pf\" header)"};
  FloatImage image;
  if (!next_token(data, pos, w) || !next_token(data, pos, h) || !parse_dimension(w, image.width) ||
      !parse_dimension(h, image.height))
    return Error{path + ": bad PFM size (expected two positive integers after \"Pf\")"};
  if (uint64_t{image.width} * image.height > kMaxPixels)
    return Error{path + ": PFM size " + w + "x" + h + " is implausibly large"};
  if (!next_token(data, pos, scale_text)) return Error{path + ": PFM header ends before the scale"};
  char* end = nullptr;
  const double scale = std::strtod(scale_text.c_str(), &end);
  if (end != scale_text.c_str() + scale_text.size() || scale == 0.0 || !std::isfinite(scale))
    return Error{path + ": bad PFM scale \"" + scale_text + "\" (expected a non-zero number)"};
  // Exactly one whitespace byte separates the header from the raster.
  if (pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[pos])))
    return Error{path + ": PFM header not followed by data"};
  ++pos;
  const size_t count = size_t{image.width} * image.height;
  const size_t expected = count * sizeof(float);
  if (data.size() - pos != expected)
    return Error{path + ": PFM data is " + std::to_string(data.size() - pos) + " bytes, expected " +
                 std::to_string(expected) + " for " + w + "x" + h + (data.size() - pos < expected ? " (truncated)" : "")};
  const bool file_little_endian = scale < 0.0;
  image.values.resize(count);
  for (uint32_t file_row = 0; file_row < image.height; ++file_row) {
    const uint32_t row = image.height - 1 - file_row;
    for (uint32_t x = 0; x < image.width; ++x) {
      uint32_t bits;
      std::memcpy(&bits, data.data() + pos + (size_t{file_row} * image.width + x) * sizeof(float), sizeof bits);
      if (file_little_endian != (std::endian::native == std::endian::little)) bits = __builtin_bswap32(bits);
      image.values[size_t{row} * image.width + x] = std::bit_cast<float>(bits);
    }
  }
  return image;
}

Status write_visibility_pfm(const std::string& path, const VisibilityImage& image) {
  PENUMBRA_ASSERT(image.visibility.size() == image.pixel_count() && image.receiver_mask.size() == image.pixel_count(),
                  "write_visibility_pfm: image arrays do not match its size");
  std::vector<float> values = image.visibility;
  for (size_t i = 0; i < values.size(); ++i)
    if (!image.receiver_mask[i]) values[i] = std::numeric_limits<float>::quiet_NaN();
  return write_pfm(path, image.width, image.height, values);
}

Result<VisibilityImage> read_visibility_pfm(const std::string& path) {
  Result<FloatImage> file = read_pfm(path);
  if (!file) return file.error();
  FloatImage& floats = file.value();
  VisibilityImage image;
  image.width = floats.width;
  image.height = floats.height;
  image.receiver_mask.resize(floats.values.size());
  for (size_t i = 0; i < floats.values.size(); ++i) {
    const bool receiver = !std::isnan(floats.values[i]);
    image.receiver_mask[i] = receiver ? 1 : 0;
    if (!receiver) floats.values[i] = 0.0f;
  }
  image.visibility = std::move(floats.values);
  return image;
}

}  // namespace penumbra::metrics
