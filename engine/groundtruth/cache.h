#pragma once
// Ground truth takes seconds to minutes, so it is computed once per distinct
// request and kept on disk. The key is a canonical text describing
// everything the image depends on (scene content, camera, time, light, mode,
// sample count, seed; not the thread count, which changes nothing); its
// FNV-1a 64 hash names the files:
//   <dir>/gt_<16 hex digits>.pfm   the visibility, NaN where mask is 0 (see metrics/pfm.h)
//   <dir>/gt_<16 hex digits>.key   the key text itself, compared on every hit so a
//                                  hash collision recomputes instead of returning
//                                  another request's image
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "core/result.h"
#include "groundtruth/visibility.h"
#include "metrics/visibility_image.h"

namespace penumbra::groundtruth {

inline constexpr uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;

uint64_t fnv1a64(std::span<const std::byte> bytes, uint64_t hash = kFnv1a64Offset);
uint64_t fnv1a64(std::string_view text, uint64_t hash = kFnv1a64Offset);

// Content hash of one mesh (the float bits of the positions, then the
// indices). Chain several meshes through `hash`, in the order they are added.
uint64_t hash_geometry(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
                       uint64_t hash = kFnv1a64Offset);

// Canonical key texts. Floats are written as hex floats (%a), so two keys are
// equal exactly when every input bit is. `time` is the animation time the
// geometry was posed at (informational for static scenes, but part of the key).
std::string describe_converged(uint64_t geometry_hash, const Camera& camera, double time, const RectLight& light,
                               const ConvergedOptions& options);
std::string describe_matched(uint64_t geometry_hash, const Camera& camera, double time,
                             std::span<const glm::vec3> light_samples);

std::filesystem::path cache_file(const std::filesystem::path& dir, std::string_view key_text);

struct CachedImage {
  metrics::VisibilityImage image;
  bool from_cache = false;  // false: compute() ran (and its result was stored)
};

// Returns the stored image for key_text, or runs compute() and stores its
// result (creating dir if needed; files are written to a temporary name and
// renamed, so concurrent test processes never see half a file). A stored file
// that cannot be read is recomputed. Error naming the path when the cache
// cannot be written.
Result<CachedImage> cached_ground_truth(const std::filesystem::path& dir, std::string_view key_text,
                                        const std::function<metrics::VisibilityImage()>& compute);

}  // namespace penumbra::groundtruth
