#include "metrics/png.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>

#include "core/assert.h"

namespace penumbra::metrics {
namespace {

uint8_t to_byte(float unit) { return static_cast<uint8_t>(std::lround(std::clamp(unit, 0.0f, 1.0f) * 255.0f)); }

void put(std::vector<uint8_t>& rgb, size_t pixel, Rgb8 colour) {
  std::copy(colour.begin(), colour.end(), rgb.begin() + static_cast<std::ptrdiff_t>(pixel * 3));
}

void check_image(const VisibilityImage& image, const char* what) {
  PENUMBRA_ASSERT(image.visibility.size() == image.pixel_count() && image.receiver_mask.size() == image.pixel_count(),
                  std::string(what) + ": image arrays do not match its size");
}

}  // namespace

Rgb8 error_colour(float error, float saturation) {
  PENUMBRA_ASSERT(saturation > 0.0f, "error_colour: saturation must be positive");
  const uint8_t fade = to_byte(1.0f - std::abs(error) / saturation);
  if (error > 0.0f) return {255, fade, fade};
  if (error < 0.0f) return {fade, fade, 255};
  return {255, 255, 255};
}

std::vector<uint8_t> error_map_rgb(const VisibilityImage& test, const VisibilityImage& reference, float saturation) {
  check_image(test, "error_map_rgb");
  check_image(reference, "error_map_rgb");
  PENUMBRA_ASSERT(test.width == reference.width && test.height == reference.height,
                  "error_map_rgb: test and reference sizes differ");
  std::vector<uint8_t> rgb(reference.pixel_count() * 3);
  for (size_t i = 0; i < reference.pixel_count(); ++i)
    put(rgb, i,
        reference.receiver_mask[i] ? error_colour(test.visibility[i] - reference.visibility[i], saturation)
                                   : kErrorMapBackground);
  return rgb;
}

std::vector<uint8_t> visibility_rgb(const VisibilityImage& image) {
  check_image(image, "visibility_rgb");
  std::vector<uint8_t> rgb(image.pixel_count() * 3);
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    const uint8_t gray = to_byte(image.visibility[i]);
    put(rgb, i, image.receiver_mask[i] ? Rgb8{gray, gray, gray} : kVisibilityBackground);
  }
  return rgb;
}

Status write_rgb_png(const std::string& path, uint32_t width, uint32_t height, std::span<const uint8_t> rgb) {
  PENUMBRA_ASSERT(rgb.size() == size_t{width} * height * 3,
                  "write_rgb_png: " + std::to_string(rgb.size()) + " bytes for a " + std::to_string(width) + "x" +
                      std::to_string(height) + " RGB8 image");
  if (!stbi_write_png(path.c_str(), static_cast<int>(width), static_cast<int>(height), 3, rgb.data(),
                      static_cast<int>(width * 3)))
    return Error{path + ": cannot write PNG"};
  return Ok{};
}

Status write_error_map_png(const std::string& path, const VisibilityImage& test, const VisibilityImage& reference,
                           float saturation) {
  return write_rgb_png(path, reference.width, reference.height, error_map_rgb(test, reference, saturation));
}

Status write_visibility_png(const std::string& path, const VisibilityImage& image) {
  return write_rgb_png(path, image.width, image.height, visibility_rgb(image));
}

}  // namespace penumbra::metrics
