#include "splat_native/native_splat.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace penumbra::tools {
namespace {

static_assert(std::atomic_ref<uint32_t>::is_always_lock_free, "native splat needs lock-free 32-bit atomics");

// Atomic min of the depth bits into one texel.
void write_min(std::span<uint32_t> depth, size_t index, uint32_t bits) {
  std::atomic_ref<uint32_t> texel(depth[index]);
  uint32_t stored = texel.load(std::memory_order_relaxed);
  while (stored > bits && !texel.compare_exchange_weak(stored, bits, std::memory_order_relaxed)) {
  }
}

void splat_range(const NativeSplatInput& input, std::span<uint32_t> depth, size_t begin, size_t end) {
  const uint32_t r = input.resolution;
  const float rf = static_cast<float>(r);
  const size_t layer = static_cast<size_t>(r) * r;
  for (size_t i = begin; i < end; ++i) {
    const glm::vec4 p(glm::vec3(input.points[i]), 1.0f);
    for (size_t v = 0; v < input.view_proj.size(); ++v) {
      const glm::vec4 clip = input.view_proj[v] * p;
      if (!(clip.w > 0.0f)) continue;
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      const float x = (ndc.x * 0.5f + 0.5f) * rf;
      const float y = (ndc.y * 0.5f + 0.5f) * rf;
      if (!(x >= 0.0f && x < rf && y >= 0.0f && y < rf && ndc.z >= 0.0f && ndc.z <= 1.0f)) continue;
      const size_t tx = static_cast<size_t>(std::floor(x));
      const size_t ty = static_cast<size_t>(std::floor(y));
      write_min(depth, v * layer + ty * r + tx, std::bit_cast<uint32_t>(ndc.z));
    }
  }
}

void splat_range(const FactoredSplatInput& input, std::span<uint32_t> depth, size_t begin, size_t end) {
  const uint32_t r = input.resolution;
  const float rf = static_cast<float>(r);
  const size_t layer = static_cast<size_t>(r) * r;
  for (size_t i = begin; i < end; ++i) {
    const glm::vec3 p(input.points[i]);
    const glm::vec3 q(glm::dot(p, input.right), glm::dot(p, input.up), glm::dot(p, input.axis));
    for (size_t v = 0; v < input.views.size(); ++v) {
      const FactoredView& view = input.views[v];
      const glm::vec3 e = q - glm::vec3(view.eye);
      if (!(e.z > 0.0f)) continue;
      const float inverse_depth = 1.0f / e.z;
      const glm::vec4& map = view.tangent_map;
      const float x = (e.x * inverse_depth * map.x + map.y) * rf;
      const float y = (e.y * inverse_depth * map.z + map.w) * rf;
      const float z = view.eye.w - view.depth_offset * inverse_depth;
      if (!(x >= 0.0f && x < rf && y >= 0.0f && y < rf && z >= 0.0f && z <= 1.0f)) continue;
      const float fx = std::floor(x), fy = std::floor(y);
      if (const float d = input.near_centre_density; d > 0.0f) {
        const float dx = x - fx - 0.5f, dy = y - fy - 0.5f;
        if ((dx * dx + dy * dy) * d * d > 0.5f) continue;
      }
      write_min(depth, v * layer + static_cast<size_t>(fy) * r + static_cast<size_t>(fx), std::bit_cast<uint32_t>(z));
    }
  }
}

// One worker per thread, each a contiguous chunk of the points.
template <typename Input>
void splat_parallel(const Input& input, size_t view_count, std::span<uint32_t> depth, uint32_t threads) {
  const size_t expected = view_count * static_cast<size_t>(input.resolution) * input.resolution;
  if (depth.size() != expected) {
    throw std::invalid_argument("native_splat: depth holds " + std::to_string(depth.size()) +
                                " texels but views * R * R = " + std::to_string(view_count) + " * " +
                                std::to_string(input.resolution) + "^2 = " + std::to_string(expected));
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const size_t n = input.points.size();
  if (n == 0 || view_count == 0 || input.resolution == 0) return;
  const size_t workers = std::min<size_t>(threads, n);
  if (workers == 1) {
    splat_range(input, depth, 0, n);
    return;
  }
  std::vector<std::jthread> pool;
  pool.reserve(workers);
  for (size_t w = 0; w < workers; ++w) {
    const size_t begin = n * w / workers;
    const size_t end = n * (w + 1) / workers;
    pool.emplace_back([&input, depth, begin, end] { splat_range(input, depth, begin, end); });
  }
}

}  // namespace

void clear_depths(std::span<uint32_t> depth) {
  std::fill(depth.begin(), depth.end(), kNativeSplatClearDepth);
}

void native_splat(const NativeSplatInput& input, std::span<uint32_t> depth, uint32_t threads) {
  splat_parallel(input, input.view_proj.size(), depth, threads);
}

void native_splat(const FactoredSplatInput& input, std::span<uint32_t> depth, uint32_t threads) {
  splat_parallel(input, input.views.size(), depth, threads);
}

}  // namespace penumbra::tools
