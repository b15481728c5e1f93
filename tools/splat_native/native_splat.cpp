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
      const uint32_t bits = std::bit_cast<uint32_t>(ndc.z);
      std::atomic_ref<uint32_t> texel(depth[v * layer + ty * r + tx]);
      uint32_t stored = texel.load(std::memory_order_relaxed);
      while (stored > bits && !texel.compare_exchange_weak(stored, bits, std::memory_order_relaxed)) {
      }
    }
  }
}

}  // namespace

void clear_depths(std::span<uint32_t> depth) {
  std::fill(depth.begin(), depth.end(), kNativeSplatClearDepth);
}

void native_splat(const NativeSplatInput& input, std::span<uint32_t> depth, uint32_t threads) {
  const size_t expected = input.view_proj.size() * static_cast<size_t>(input.resolution) * input.resolution;
  if (depth.size() != expected) {
    throw std::invalid_argument("native_splat: depth holds " + std::to_string(depth.size()) +
                                " texels but views * R * R = " + std::to_string(input.view_proj.size()) + " * " +
                                std::to_string(input.resolution) + "^2 = " + std::to_string(expected));
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const size_t n = input.points.size();
  if (n == 0 || input.view_proj.empty() || input.resolution == 0) return;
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

}  // namespace penumbra::tools
