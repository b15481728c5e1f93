#pragma once
// Internal to points/: the helpers vir_points.cpp, point_set_buffers.cpp,
// point_generation.cpp and point_splats.cpp share.
#include <algorithm>
#include <bit>
#include <cmath>
#include <array>
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "fg/frame_graph.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "points/vir_points.h"

namespace penumbra::points::detail {

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::physical_handle;
using fg_vulkan::VulkanBackend;


// Views one traversal of the points covers, by splat method.
inline uint32_t views_per_traversal(const VirSettings& vir, uint32_t view_count) {
  switch (vir.splat) {
    case SplatMethod::GeometryShader: return std::min(view_count, 32u);  // at most 32 copies per execution
    case SplatMethod::Serial: return 1;
    case SplatMethod::Partial: return std::min(vir.views_per_traversal, view_count);
    case SplatMethod::Parallel: break;
  }
  return view_count;
}

constexpr uint32_t kHashProbes = 32;
constexpr uint32_t kMaxFootprint = 4;


// x rounded down to a power of 2^(1/8): the rate's inputs change in 9 % steps,
// so views refitted to moving bounds do not invalidate cached points each frame,
// and rounding down keeps the points at least as dense as the views need.
inline double quantize_down(double x) { return std::exp2(std::floor(std::log2(x) * 8.0) / 8.0); }

// A tangent rounded outwards to a step of 1/16 of a unit: the union frustum
// only ever grows by the rounding, and a small refit keeps the same value.
inline float round_tangent(float t, bool up) {
  return static_cast<float>((up ? std::ceil(t * 16.0f) : std::floor(t * 16.0f)) / 16.0f);
}

// What the rate depends on in this frame's views, rounded (quantize_down,
// round_tangent) so that views refitted to moving bounds keep cached points:
// the finest texel per unit depth, the nearest near plane, and the union of
// the views' tangent ranges.
struct RateInputs {
  float texel = 0.0f, near = 0.0f;
  glm::vec4 tangents{0.0f};  // xy min, zw max
};
inline RateInputs rate_inputs(const VirFrame& frame) {
  double texel = 1e30, near = 1e30;
  glm::vec2 tan_min(1e30f), tan_max(-1e30f);
  for (const shader::ShadowView& v : frame.views) {
    texel = std::min(texel, static_cast<double>(std::min(v.range.z, v.range.w)) / frame.resolution);
    near = std::min(near, static_cast<double>(v.range.x));
    tan_min = glm::min(tan_min, glm::vec2(v.tangents.x, v.tangents.y));
    tan_max = glm::max(tan_max, glm::vec2(v.tangents.z, v.tangents.w));
  }
  return {static_cast<float>(quantize_down(texel)), static_cast<float>(quantize_down(near)),
          glm::vec4(round_tangent(tan_min.x, false), round_tangent(tan_min.y, false), round_tangent(tan_max.x, true),
                    round_tangent(tan_max.y, true))};
}

inline uint64_t next_power_of_two(uint64_t x) { return std::bit_ceil(std::max<uint64_t>(x, 1)); }

// Room for a set's first generation, before any counter has said what it
// needs. A frame whose points overflow is not only incomplete but
// nondeterministic (which appends miss the buffer depends on the order the
// threads ran in), so the first one should not. The points follow the
// texels the set covers (about 2.6 a texel at density 1.5, VirLatticeTest),
// and a view holds at most R^2 of them. The skinned set (characters, small
// triangles) covers far less: a centroid or a few samples a triangle.
inline uint64_t first_frame_points(const VirSettings& vir, uint32_t resolution, uint64_t triangles, bool skinned) {
  const double scale = vir.density / 1.5 * std::ldexp(1.0, -static_cast<int>(vir.lod));
  double points = 2.6 * scale * scale * static_cast<double>(resolution) * static_cast<double>(resolution);
  if (skinned) points = std::min(points, 8.0 * static_cast<double>(triangles));
  return next_power_of_two(static_cast<uint64_t>(points));
}

inline void compute_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src, VkAccessFlags2 src_access,
                     VkPipelineStageFlags2 dst, VkAccessFlags2 dst_access) {
  const VkMemoryBarrier2 barrier = memory_barrier(src, src_access, dst, dst_access);
  pipeline_barrier(cmd, {}, {}, std::span(&barrier, 1));
}

// Compute writes → the next compute dispatch and indirect arguments.
inline void after_compute(VkCommandBuffer cmd) {
  // (The raster generator writes from the geometry and fragment stages.)
  compute_barrier(cmd,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT |
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                      VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}


}  // namespace penumbra::points::detail

namespace penumbra::points {

// One cached point set and its working buffers. Buffers are reached through
// stable addresses (the graph imports them by pointer).
//
// The working buffers stay with the set rather than being the frame graph's
// transients of each generation: as transients the static set's (9.4 MB at
// the demo's defaults) were made each time the light started moving and
// released three frames after it stopped, and the soak's resident-memory
// peak grew 1.2-4.1 % between its halves (0.5-0.7 % kept; 2 % is its limit).
struct VirPoints::PointSet {
  std::string name;          // point_set_name: "static", "dynamic_<character>"
  bool dynamic = false;      // skinned: moves with its character's pose
  bool valid = false;        // holds points for `key`
  uint64_t key = 0;
  uint64_t generations = 0;
  glm::dvec3 origin{0.0};    // positions are relative to it
  uint32_t levels = 0;
  uint64_t capacity = 0, candidate_capacity = 0, record_capacity = 0, tile_capacity = 0, hash_size = 0;
  uint64_t piece_capacity = 0;  // per split queue
  uint64_t deferred_capacity = 0;  // triangles vir_generate.comp may leave to vir_generate_full.comp
  // Split levels the next generation runs: all of them at first, then what
  // the last one used (each level costs two dispatches and their barriers).
  uint32_t split_levels = PENUMBRA_SPLIT_DEPTH;
  // Raised after an overflow, each for what was asked of it.
  uint64_t wanted_points = 0, wanted_candidates = 0, wanted_records = 0, wanted_tiles = 0, wanted_pieces = 0;
  uint64_t wanted_deferred = 0;
  bool warned_at_limit = false;  // an overflow no growth can fix has been logged
  Buffer counters, points;
  std::array<Buffer, 6> scratch;  // the working buffers, kBufferNames[2..]
  // The graph's names of buffers(), after "vir_<set>_".
  static constexpr std::array<const char*, 8> kBufferNames = {"counters", "points", "candidates", "records",
                                                              "tiles",    "hash",   "pieces",     "deferred"};
  std::vector<Buffer> readback;  // per slot: the counters after generation
  std::vector<bool> pending;     // per slot: readback holds counters not read yet
  PointSetStats stats;
  // The counters, the points, then the working buffers (VirPoints::SetHandles' order).
  std::array<Buffer*, 8> buffers() {
    return {&counters, &points, &scratch[0], &scratch[1], &scratch[2], &scratch[3], &scratch[4], &scratch[5]};
  }
};

}  // namespace penumbra::points
