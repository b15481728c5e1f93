#pragma once
// Grayscale PFM ("Pf") files: the lossless format for visibility images and
// the ground-truth cache. Written little-endian (scale -1.0) with rows bottom
// to top as the PFM spec says; in memory rows run top to bottom, so a
// write/read round trip returns the same floats bit for bit.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.h"
#include "metrics/visibility_image.h"

namespace penumbra::metrics {

struct FloatImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> values;  // width * height, row 0 at the top
};

// values.size() must be width * height (asserted). Error naming the path when
// the file cannot be written.
Status write_pfm(const std::string& path, uint32_t width, uint32_t height, std::span<const float> values);

// Reads "Pf" files of either byte order. Colour ("PF") files, bad headers and
// truncated data are errors naming the path.
Result<FloatImage> read_pfm(const std::string& path);

// Visibility images on disk: non-receiver pixels are stored as NaN, so one
// file carries both the values and the mask. Reading turns NaN back into
// mask 0 and visibility 0.
Status write_visibility_pfm(const std::string& path, const VisibilityImage& image);
Result<VisibilityImage> read_visibility_pfm(const std::string& path);

}  // namespace penumbra::metrics
