#pragma once
// How far a shadow technique's visibility is from a reference, over the
// pixels that show a receiver. The error is test - reference, so positive
// means the test lets through light the reference blocks (a light leak) and
// negative means it shadows what the reference lights (over-shadowing).
#include <cstddef>
#include <cstdint>
#include <span>

#include "metrics/visibility_image.h"

namespace penumbra::metrics {

struct ErrorOptions {
  // |error| above this counts as a bad pixel (and as a leak or over-shadowing).
  float bad_threshold = 0.1f;
  // Penumbra pixels: reference visibility strictly inside
  // (penumbra_epsilon, 1 - penumbra_epsilon). 0.02 keeps pixels whose
  // reference is fully lit or shadowed up to ground-truth noise out of it.
  float penumbra_epsilon = 0.02f;
};

struct RegionStats {
  size_t pixel_count = 0;  // pixels in the region; every other field is 0 when it is 0
  double rmse = 0.0;
  double mae = 0.0;
  // Nearest-rank 99th percentile of |error|: the ceil(0.99 n)-th smallest.
  double p99_abs = 0.0;
  double max_abs = 0.0;
  double bad_rate = 0.0;          // fraction with |error| > bad_threshold
  double light_leak_rate = 0.0;   // fraction with error > +bad_threshold
  double over_shadow_rate = 0.0;  // fraction with error < -bad_threshold
};

struct ErrorStats {
  RegionStats receivers;  // every pixel with mask != 0
  RegionStats penumbra;   // the subset with the reference in the penumbra band
};

// All three spans hold width * height values (asserted); pixels with
// mask == 0 are ignored.
ErrorStats compare_visibility(uint32_t width, uint32_t height, std::span<const float> test,
                              std::span<const float> reference, std::span<const uint8_t> mask,
                              const ErrorOptions& options = {});

// The reference's receiver mask decides which pixels count; sizes must match.
ErrorStats compare_visibility(const VisibilityImage& test, const VisibilityImage& reference,
                              const ErrorOptions& options = {});

}  // namespace penumbra::metrics
