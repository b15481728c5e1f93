#include "points/vir_points.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/log.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/barrier.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/vk_check.h"
#include "lights/hash.h"
#include "lights/light_view.h"
#include "points/draw_windows.h"
#include "points/set_reads.h"
#include "points/static_maps.h"
#include "points/vir_graphics.h"

namespace penumbra::points {
namespace {

// Views one traversal of the points covers, by splat method.
uint32_t views_per_traversal(const VirSettings& vir, uint32_t view_count) {
  switch (vir.splat) {
    case SplatMethod::GeometryShader: return std::min(view_count, 32u);  // at most 32 copies per execution
    case SplatMethod::Serial: return 1;
    case SplatMethod::Partial: return std::min(vir.views_per_traversal, view_count);
    case SplatMethod::Parallel: break;
  }
  return view_count;
}

using fg::PassBuilder;
using fg::PassContext;
using fg::Stage;
using fg::Use;
using fg_vulkan::buffer_of;
using fg_vulkan::image_of;
using fg_vulkan::physical_handle;
using fg_vulkan::VulkanBackend;

constexpr uint32_t kHashProbes = 32;
constexpr uint32_t kMaxFootprint = 4;

float as_float(uint32_t bits) { return std::bit_cast<float>(bits); }

// x rounded down to a power of 2^(1/8): the rate's inputs change in 9 % steps,
// so views refitted to moving bounds do not invalidate cached points each frame,
// and rounding down keeps the points at least as dense as the views need.
double quantize_down(double x) { return std::exp2(std::floor(std::log2(x) * 8.0) / 8.0); }

// A tangent rounded outwards to a step of 1/16 of a unit: the union frustum
// only ever grows by the rounding, and a small refit keeps the same value.
float round_tangent(float t, bool up) {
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
RateInputs rate_inputs(const VirFrame& frame) {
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

uint64_t next_power_of_two(uint64_t x) { return std::bit_ceil(std::max<uint64_t>(x, 1)); }

// Room for a set's first generation, before any counter has said what it
// needs. A frame whose points overflow is not only incomplete but
// nondeterministic (which appends miss the buffer depends on the order the
// threads ran in), so the first one should not. The points follow the
// texels the set covers (about 2.6 a texel at density 1.5, VirLatticeTest),
// and a view holds at most R^2 of them. The skinned set (characters, small
// triangles) covers far less: a centroid or a few samples a triangle.
uint64_t first_frame_points(const VirSettings& vir, uint32_t resolution, uint64_t triangles, bool skinned) {
  const double scale = vir.density / 1.5 * std::ldexp(1.0, -static_cast<int>(vir.lod));
  double points = 2.6 * scale * scale * static_cast<double>(resolution) * static_cast<double>(resolution);
  if (skinned) points = std::min(points, 8.0 * static_cast<double>(triangles));
  return next_power_of_two(static_cast<uint64_t>(points));
}

void compute_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src, VkAccessFlags2 src_access,
                     VkPipelineStageFlags2 dst, VkAccessFlags2 dst_access) {
  const VkMemoryBarrier2 barrier = memory_barrier(src, src_access, dst, dst_access);
  pipeline_barrier(cmd, {}, {}, std::span(&barrier, 1));
}

// Compute writes → the next compute dispatch and indirect arguments.
void after_compute(VkCommandBuffer cmd) {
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

}  // namespace

uint64_t PointSetStats::overflow() const {
  uint64_t lost = 0;
  for (uint32_t l = 0; l < levels; ++l) lost += appended[l] > capacity ? appended[l] - capacity : 0;
  if (candidates > candidate_capacity) lost += candidates - candidate_capacity;
  if (records > record_capacity) lost += records - record_capacity;
  if (tiles > tile_capacity) lost += tiles - tile_capacity;
  if (deferred > deferred_capacity) lost += deferred - deferred_capacity;
  return lost;
}

std::string describe(const PointStats& stats) {
  std::string out = "vir points (level " + std::to_string(stats.lod) + "):";
  auto set = [&](const char* name, const PointSetStats& s) {
    if (!s.exists) return;
    out += std::string(" ") + name + " " + std::to_string(s.points(0)) + " from " + std::to_string(s.triangles) +
           " triangles (sub/peri/supra-pixel " + std::to_string(s.sub_pixel) + "/" + std::to_string(s.peri_pixel) + "/" +
           std::to_string(s.supra_pixel) + ", " + std::to_string(s.deferred) + " to the full pass, culled " +
           std::to_string(s.culled.at(0)) + ", overflow " + std::to_string(s.overflow()) +
           (s.overflow_at_limit ? " at the binding limit" : "") + ", split " + std::to_string(s.split_levels) + " levels, made " +
           std::to_string(s.generations) + "x);";
  };
  set("static", stats.static_set);
  set("dynamic", stats.dynamic_set);
  if (stats.static_map_splats > 0) out += " static maps splatted " + std::to_string(stats.static_map_splats) + "x;";
  char memory[64];
  std::snprintf(memory, sizeof(memory), " %.1f MB", static_cast<double>(stats.memory_bytes) / 1e6);
  return out + memory;
}

// One cached point set and its working buffers. Buffers are reached through
// stable addresses (the graph imports them by pointer).
struct VirPoints::PointSet {
  bool dynamic = false;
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
  Buffer counters, points, candidates, records, tiles, hash, pieces, deferred;
  std::vector<Buffer> params;    // per slot, host visible
  std::vector<Buffer> readback;  // per slot: the counters after generation
  std::vector<bool> pending;     // per slot: readback holds counters not read yet
  std::array<fg::ResourceState, 8> states{};  // counters, points, candidates, records, tiles, hash, pieces, deferred
  std::array<fg::ResourceId, 8> ids{};
  PointSetStats stats;
  std::array<Buffer*, 8> buffers() {
    return {&counters, &points, &candidates, &records, &tiles, &hash, &pieces, &deferred};
  }
};

VirPoints::VirPoints(Device& device) : device_(device) {}

Result<std::unique_ptr<VirPoints>> VirPoints::create(Device& device, uint32_t frames_in_flight) {
  std::unique_ptr<VirPoints> vir(new VirPoints(device));
  vir->frames_in_flight_ = frames_in_flight;
  if (Status status = vir->create_pipelines(); !status) return status.error();
  for (size_t s = 0; s < vir->sets_.size(); ++s) {
    auto set = std::make_unique<PointSet>();
    set->dynamic = s == 1;
    set->pending.assign(frames_in_flight, false);
    for (uint32_t i = 0; i < frames_in_flight; ++i) {
      set->params.push_back(create_buffer(device, sizeof(shader::VirParams), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true));
      set->readback.push_back(create_buffer(device, PENUMBRA_COUNTER_COUNT * sizeof(uint32_t),
                                            VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
      name_object(device, set->params.back().buffer, "vir_params");
    }
    set->states.fill(fg::ResourceState::undefined());
    set->ids.fill(fg::kInvalidResource);
    vir->sets_[s] = std::move(set);
  }
  vir->static_maps_ = std::make_unique<StaticMaps>(device);
  auto buffer_splat = BufferSplat::create(device, frames_in_flight);
  if (!buffer_splat) return buffer_splat.error();
  vir->buffer_splat_ = std::move(buffer_splat).value();
  vir->graphics_support_ = VirGraphics::supported(device);
  if (vir->graphics_support_) {
    auto graphics = VirGraphics::create(device, vir->point_layout_, vir->splat_layout_);
    if (!graphics) return graphics.error();
    vir->graphics_ = std::move(graphics).value();
  }
  if (!device.extensions.push_descriptor)
    for (uint32_t i = 0; i < frames_in_flight; ++i) vir->arenas_.push_back(create_descriptor_arena(device, 4096));
  return vir;
}

VirPoints::~VirPoints() {
  vkDeviceWaitIdle(device_.device);
  graphics_.reset();
  for (auto& set : sets_) {
    for (Buffer* b : set->buffers())
      if (b->buffer) destroy_buffer(device_, *b);
    for (Buffer& b : set->params) destroy_buffer(device_, b);
    for (Buffer& b : set->readback) destroy_buffer(device_, b);
  }
  if (scratch_.image) destroy_image(device_, scratch_);
  static_maps_.reset();
  buffer_splat_.reset();
  for (DescriptorArena& arena : arenas_) destroy_descriptor_arena(device_, arena);
  for (VkPipeline p : {generate_, generate_full_, split_, split_args_, tiles_, cull_, args_, count_})
    vkDestroyPipeline(device_.device, p, nullptr);
  destroy_splat_pipelines(device_, splat_);
  vkDestroyPipelineLayout(device_.device, point_layout_, nullptr);
  vkDestroyPipelineLayout(device_.device, splat_layout_, nullptr);
  destroy_descriptor_layout(device_, point_descriptors_);
  destroy_descriptor_layout(device_, splat_descriptors_);
}

Status VirPoints::create_pipelines() {
  // Graphics stages too: the raster generator and the geometry-shader splat
  // (VirGraphics) share these layouts.
  const VkShaderStageFlags compute = kVirStages;
  std::vector<DescriptorBinding> bindings;
  // 0-8 as vir_common.glsl names them; 9-11 levels 1-3 of the points (2 is
  // level 0); 12 the split queues, 13 the fast pass's deferred triangles (vir_split.glsl).
  for (uint32_t b = 0; b <= 13; ++b) bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute, 1});
  point_descriptors_ = create_descriptor_layout(device_, bindings);
  const VkPushConstantRange point_push{compute, 0, sizeof(shader::VirDrawPush)};
  point_layout_ = create_pipeline_layout(device_, std::span(&point_descriptors_.layout, 1), std::span(&point_push, 1));
  const std::array<DescriptorBinding, 4> splat_bindings = {{
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, compute, 1},  // the views (vir_splat_main.glsl)
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute, 1},
      {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute, 1},
      {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute, 1},
  }};
  splat_descriptors_ = create_descriptor_layout(device_, splat_bindings);
  const VkPushConstantRange splat_push{compute, 0, sizeof(shader::SplatPush)};
  splat_layout_ = create_pipeline_layout(device_, std::span(&splat_descriptors_.layout, 1), std::span(&splat_push, 1));

  struct Named { const char* file; VkPipeline* pipeline; VkPipelineLayout layout; };
  for (const Named& n : {Named{"vir_generate.comp", &generate_, point_layout_},
                         Named{"vir_generate_full.comp", &generate_full_, point_layout_}, Named{"vir_split.comp", &split_, point_layout_},
                         Named{"vir_split_args.comp", &split_args_, point_layout_}, Named{"vir_tiles.comp", &tiles_, point_layout_},
                         Named{"vir_cull.comp", &cull_, point_layout_}, Named{"vir_args.comp", &args_, point_layout_},
                         Named{"vir_count.comp", &count_, splat_layout_}}) {
    auto shader = load_shader(device_, n.file);
    if (!shader) return shader.error();
    *n.pipeline = create_compute_pipeline(device_, n.layout, shader.value());
    name_object(device_, *n.pipeline, n.file);
    vkDestroyShaderModule(device_.device, shader.value(), nullptr);
  }
  auto splat = create_splat_pipelines(device_, splat_layout_, "vir_splat.comp");
  if (!splat) return splat.error();
  splat_ = splat.value();
  return Ok{};
}

Status VirPoints::check_settings(const VirSettings& vir) const {
  if (vir.levels < 1 || vir.levels > PENUMBRA_MAX_POINT_LEVELS)
    return Error{"vir: levels must be 1.." + std::to_string(PENUMBRA_MAX_POINT_LEVELS) + ", not " +
                 std::to_string(vir.levels)};
  if (vir.lod >= PENUMBRA_MAX_POINT_LEVELS)
    return Error{"vir: lod " + std::to_string(vir.lod) + " does not exist (levels 0.." +
                 std::to_string(PENUMBRA_MAX_POINT_LEVELS - 1) + ")"};
  if (!(vir.density > 0.0f) || !(vir.density <= 16.0f)) return Error{"vir: density must be in (0, 16]"};
  if (!(vir.cull_cell > 0.0f) || !(vir.cull_cell <= 16.0f)) return Error{"vir: cull cell must be in (0, 16] spacings"};
  if (vir.splat == SplatMethod::Partial && vir.views_per_traversal == 0)
    return Error{"vir: partial splat needs at least one view per traversal"};
  if (vir.point_capacity == 0) return Error{"vir: point capacity must be positive"};
  if (vir.splat_buffer && (vir.splat == SplatMethod::GeometryShader || vir.accumulate))
    return Error{"vir: the storage-buffer maps (splat_buffer) go with the compute splats without accumulation"};
  if (vir.resolve_stride > 8)
    return Error{"vir: resolve stride must be 1..8 pixels (0: auto), not " + std::to_string(vir.resolve_stride)};
  if (!(vir.resolve_blend_spread >= 0.0f) || !(vir.resolve_same_surface >= 0.0f))
    return Error{"vir: the resolve's blend spread and surface tolerance must be non-negative"};
  if ((vir.generator == PointGenerator::Raster || vir.splat == SplatMethod::GeometryShader) && !graphics_)
    return Error{std::string(vir.generator == PointGenerator::Raster ? "vir: the raster point generator"
                                                                      : "vir: the geometry-shader splat") +
                 " needs features this device lacks (" + graphics_support_.error().message + ")"};
  const VkDeviceSize level_bytes = VkDeviceSize{vir.point_capacity} * sizeof(glm::uvec4);
  if (Status fits = check_buffer_limits(device_, level_bytes * vir.levels, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, level_bytes);
      !fits)
    return Error{"vir: " + std::to_string(vir.point_capacity) + " points per level: " + fits.error().message};
  return Ok{};
}

void VirPoints::read_counters(PointSet& set, uint32_t slot) {
  if (!set.pending.at(slot)) return;
  set.pending[slot] = false;
  const auto* c = static_cast<const uint32_t*>(set.readback.at(slot).mapped);
  PointSetStats& s = set.stats;
  s.exists = true;
  s.generations = set.generations;
  s.levels = set.levels;
  s.capacity = set.capacity;
  for (uint32_t l = 0; l < PENUMBRA_MAX_POINT_LEVELS; ++l) {
    s.appended[l] = l < set.levels ? c[PENUMBRA_COUNTER_APPENDED + l] : 0;
    s.culled[l] = l < set.levels ? c[PENUMBRA_COUNTER_CULLED + l] : 0;
  }
  s.candidates = c[PENUMBRA_COUNTER_CANDIDATES];
  s.candidate_capacity = set.candidate_capacity;
  s.records = c[PENUMBRA_COUNTER_RECORDS];
  s.record_capacity = set.record_capacity;
  s.tiles = c[PENUMBRA_COUNTER_TILES];
  s.tile_capacity = set.tile_capacity;
  s.triangles = c[PENUMBRA_COUNTER_TRIANGLES];
  s.sub_pixel = c[PENUMBRA_COUNTER_SUB];
  s.peri_pixel = c[PENUMBRA_COUNTER_PERI];
  s.supra_pixel = c[PENUMBRA_COUNTER_SUPRA];
  s.degenerate = c[PENUMBRA_COUNTER_DEGENERATE];
  s.behind = c[PENUMBRA_COUNTER_BEHIND];
  s.clamped = c[PENUMBRA_COUNTER_CLAMPED];
  s.probe_full = c[PENUMBRA_COUNTER_PROBE_FULL];
  s.pieces = c[PENUMBRA_COUNTER_PIECES];
  s.piece_capacity = set.piece_capacity;
  s.deferred = c[PENUMBRA_COUNTER_DEFERRED];
  s.deferred_capacity = set.deferred_capacity;
  s.split_levels = c[PENUMBRA_COUNTER_SPLIT_DEEPEST];
  // A part that wanted to split deeper than this generation ran: run every
  // level from now on and make the set again (it holds right but too many points).
  const bool capped = c[PENUMBRA_COUNTER_SPLIT_CAPPED] > 0;
  set.split_levels = capped ? PENUMBRA_SPLIT_DEPTH : std::min<uint32_t>(s.split_levels, PENUMBRA_SPLIT_DEPTH);
  if (capped) set.valid = false;
  // An overflow is reported (stats) and, when allowed, fixed for the next
  // generation: the set is made again with room for what was asked.
  auto grow = [&](uint64_t asked, uint64_t capacity, uint64_t& wanted) {
    if (asked > capacity) wanted = std::max(wanted, next_power_of_two(asked + asked / 4));
  };
  uint64_t most = 0;
  for (uint32_t l = 0; l < set.levels; ++l) most = std::max(most, s.appended[l]);
  grow(most, set.capacity, set.wanted_points);
  grow(s.candidates, set.candidate_capacity, set.wanted_candidates);
  grow(s.records, set.record_capacity, set.wanted_records);
  grow(s.tiles, set.tile_capacity, set.wanted_tiles);
  grow(s.pieces, set.piece_capacity, set.wanted_pieces);
  grow(s.deferred, set.deferred_capacity, set.wanted_deferred);
  // Parts that found their queue full were sampled whole: nothing is lost,
  // but the set is denser than it need be until the queues have grown.
  // Made again only where that helps: a buffer already as large as one
  // binding holds cannot grow, and remaking the set every frame would lose
  // the same points at the cost of a generation (said once, and in the stats).
  const uint64_t range = device_.limits.maxStorageBufferRange;
  auto can_grow = [&](uint64_t asked, uint64_t capacity, uint64_t item_bytes) {
    return asked > capacity && capacity < range / item_bytes;
  };
  const uint64_t record_bytes = PENUMBRA_RECORD_VEC4S * sizeof(glm::vec4);
  const bool growable = can_grow(most, set.capacity, sizeof(glm::uvec4)) ||
                        can_grow(s.candidates, set.candidate_capacity, sizeof(glm::uvec4)) ||
                        can_grow(s.records, set.record_capacity, record_bytes) ||
                        can_grow(s.tiles, set.tile_capacity, sizeof(glm::uvec2)) ||
                        can_grow(s.deferred, set.deferred_capacity, 3 * sizeof(glm::vec4));
  s.overflow_at_limit = s.overflow() > 0 && !growable;
  if (s.overflow_at_limit && !set.warned_at_limit) {
    set.warned_at_limit = true;
    PENUMBRA_WARN("vir: the %s set needs more room than one storage binding holds (%llu bytes): %llu points or "
                  "candidates are dropped in this generation (the hybrid rasterizes the largest mesh instead)",
                  set.dynamic ? "dynamic" : "static", static_cast<unsigned long long>(range),
                  static_cast<unsigned long long>(s.overflow()));
  }
  if ((s.overflow() > 0 && growable) || s.pieces > s.piece_capacity) set.valid = false;
}

void VirPoints::collect_stats() {
  for (auto& set : sets_)
    for (uint32_t slot = 0; slot < set->pending.size(); ++slot) read_counters(*set, slot);
  stats_.static_set = sets_[0]->stats;
  stats_.dynamic_set = sets_[1]->stats;
}

void VirPoints::ensure_buffers(PointSet& set, const VirSettings& vir, uint64_t triangles, uint64_t expected_points) {
  // Every buffer but the points is bound whole, so each stays within
  // maxStorageBufferRange; the points are bound one level at a time, so each
  // level may fill it (and all of them maxBufferSize).
  const uint64_t range = device_.limits.maxStorageBufferRange;
  const bool grow = vir.grow_capacity;
  auto sized = [&](uint64_t wanted, uint64_t initial, uint64_t item_bytes) {
    return std::min(std::max(initial, grow ? wanted : 0), range / item_bytes);
  };
  // VirSettings::initial_capacities (tests): a first size in place of the engine's own.
  auto initially = [](uint64_t forced, uint64_t own) { return forced ? forced : own; };
  const InitialCapacities& forced = vir.initial_capacities;
  const uint64_t first = grow && vir.first_frame_room ? expected_points : 0;
  uint64_t capacity = sized(set.wanted_points, std::max<uint64_t>(vir.point_capacity, first), sizeof(glm::uvec4));
  if (const uint64_t most = device_.limits.maxBufferSize; most)
    capacity = std::min(capacity, most / (sizeof(glm::uvec4) * vir.levels));
  // Candidates: centroids of sub-pixel triangles at every level plus clamped
  // edge samples; records and tiles: big triangles. First sized from the
  // triangle count and the point capacity, then by what the counters asked.
  const uint64_t candidate_capacity =
      sized(set.wanted_candidates,
            initially(forced.candidates,
                      std::max<uint64_t>(triangles * (vir.levels * 2 + (uses_lattice(vir) ? 2 : 0)), capacity / 4)),
            sizeof(glm::uvec4));
  const uint64_t record_bytes = PENUMBRA_RECORD_VEC4S * sizeof(glm::vec4);
  // Every triangle of a small set may be big (a room of walls): room for all of them up to
  // 65,536, and at least 1,024 (a few walls split into parts take hundreds).
  const uint64_t record_capacity = sized(
      set.wanted_records,
      initially(forced.records, std::max<uint64_t>({triangles / 4, std::min<uint64_t>(triangles, 65536), 1024})),
      record_bytes);
  const uint64_t tile_capacity =
      sized(set.wanted_tiles, initially(forced.tiles, std::max<uint64_t>(capacity / 32, 4096)), sizeof(glm::uvec2));
  const uint64_t hash_size = std::min(next_power_of_two(candidate_capacity * 2), std::bit_floor(range / 8));
  // Split parts: two queues of three vec4 (vertices) a part.
  const uint64_t piece_bytes = 2 * 3 * sizeof(glm::vec4);
  const uint64_t piece_capacity = sized(set.wanted_pieces, initially(forced.pieces, 4096), piece_bytes);
  // Deferred triangles (three vec4 each): room for every triangle of the set
  // (the raster generator has no fast pass and defers none).
  const uint64_t deferred_bytes = 3 * sizeof(glm::vec4);
  const uint64_t deferrable = vir.generator == PointGenerator::Raster ? 0 : triangles;
  const uint64_t deferred_capacity =
      sized(set.wanted_deferred, initially(forced.deferred, std::max<uint64_t>(deferrable, 1024)), deferred_bytes);
  if (set.points.buffer && set.capacity == capacity && set.levels == vir.levels &&
      set.candidate_capacity == candidate_capacity && set.record_capacity == record_capacity &&
      set.tile_capacity == tile_capacity && set.piece_capacity == piece_capacity &&
      set.deferred_capacity == deferred_capacity)
    return;
  vkDeviceWaitIdle(device_.device);  // rare (a new scene, settings or an overflow); earlier frames may use them
  for (Buffer* b : set.buffers())
    if (b->buffer) destroy_buffer(device_, *b);
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  set.counters = create_buffer(device_, PENUMBRA_COUNTER_COUNT * sizeof(uint32_t),
                               storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               false);
  set.points = create_buffer(device_, capacity * vir.levels * sizeof(glm::uvec4), storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                             false, capacity * sizeof(glm::uvec4));
  set.candidates = create_buffer(device_, candidate_capacity * sizeof(glm::uvec4), storage, false);
  set.records = create_buffer(device_, record_capacity * record_bytes, storage, false);
  set.tiles = create_buffer(device_, tile_capacity * sizeof(glm::uvec2), storage, false);
  set.hash = create_buffer(device_, hash_size * 2 * sizeof(uint32_t), storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  set.pieces = create_buffer(device_, piece_capacity * piece_bytes, storage, false);
  set.deferred = create_buffer(device_, deferred_capacity * deferred_bytes, storage, false);
  const char* prefix = set.dynamic ? "vir_dynamic_" : "vir_static_";
  name_object(device_, set.points.buffer, (std::string(prefix) + "points").c_str());
  name_object(device_, set.counters.buffer, (std::string(prefix) + "counters").c_str());
  set.capacity = capacity;
  set.candidate_capacity = candidate_capacity;
  set.record_capacity = record_capacity;
  set.tile_capacity = tile_capacity;
  set.piece_capacity = piece_capacity;
  set.deferred_capacity = deferred_capacity;
  set.hash_size = hash_size;
  set.levels = vir.levels;
  set.states.fill(fg::ResourceState::undefined());
  set.valid = false;
}

DescriptorWrite VirPoints::level_descriptor(uint32_t binding, const PointSet& set, uint32_t level) const {
  const VkDeviceSize bytes = set.capacity * sizeof(glm::uvec4);
  const uint32_t bound = level < set.levels ? level : 0;  // an alias for the shaders' unused bindings
  return buffer_descriptor(device_, binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, set.points, bound * bytes, bytes);
}

std::pair<fg::BufferHandle, fg::BufferHandle> VirPoints::add_generation(fg::FrameGraph& graph, PointSet& set,
                                                                        const VirFrame& frame, uint32_t slot,
                                                                        const TriangleSources& scene,
                                                                        std::vector<TriangleDraw> draws, bool dynamic) {
  const VirSettings& vir = frame.vir;
  set.origin = frame.camera_position;

  // The rate's inputs: the finest texel of any view (per unit depth), the
  // nearest near plane, the light's rectangle. All relative to the origin.
  const RateInputs inputs = rate_inputs(frame);
  shader::VirParams params{};
  const lights::AreaLightShape& shape = frame.shape;
  params.light_center = glm::vec4(glm::vec3(glm::dvec3(shape.center) - set.origin), inputs.near);
  params.light_normal = glm::vec4(shape.normal(), (vir.conservative ? 1.0f : 0.0f) + (uses_lattice(vir) ? 2.0f : 0.0f));
  // The set's first level is the one the views splat (lod): its spacing is
  // 2^lod times level 0's, so a set makes only what is splatted (and, with
  // levels > 1, the coarser levels after it in the same traversal).
  params.sampling = glm::vec4(inputs.texel * std::ldexp(1.0f, static_cast<int>(vir.lod)), vir.density,
                              static_cast<float>(vir.levels),
                              vir.centre_rate ? 1.0f : 0.0f);
  params.capacity = glm::vec4(static_cast<float>(set.capacity), static_cast<float>(set.candidate_capacity),
                              static_cast<float>(set.record_capacity), static_cast<float>(set.hash_size));
  params.culling = glm::vec4(vir.coherence_culling ? 1.0f : 0.0f, vir.cull_cell, static_cast<float>(set.tile_capacity),
                             static_cast<float>(kHashProbes));
  const lights::ViewAxes axes = lights::light_view_axes(shape.normal());
  params.view_right = glm::vec4(axes.right, static_cast<float>(set.piece_capacity));
  params.view_up = glm::vec4(axes.up, static_cast<float>(set.split_levels));
  for (int k = 0; k < 4; ++k) {
    const glm::vec3 corner = (k & 1 ? 0.5f : -0.5f) * shape.width * shape.axis_u() +
                             (k & 2 ? 0.5f : -0.5f) * shape.height * shape.axis_v();
    params.corners_x[k] = glm::dot(corner, axes.right);
    params.corners_y[k] = glm::dot(corner, axes.up);
  }
  params.tangents = inputs.tangents;
  params.deferral = glm::vec4(static_cast<float>(set.deferred_capacity), 0.0f, 0.0f, 0.0f);
  std::memcpy(set.params.at(slot).mapped, &params, sizeof(params));

  std::array<fg::BufferHandle, 8> handles;
  const char* names[8] = {"counters", "points", "candidates", "records", "tiles", "hash", "pieces", "deferred"};
  const std::string prefix = dynamic ? "vir_dynamic_" : "vir_static_";
  auto buffers = set.buffers();
  for (size_t i = 0; i < handles.size(); ++i) {
    handles[i] = graph.import_buffer(prefix + names[i], {buffers[i]->size}, physical_handle(*buffers[i]), set.states[i]);
    set.ids[i] = handles[i].id;
  }
  struct Generation {
    TriangleSources scene;
    std::array<fg::BufferHandle, 8> out;
  };
  PointSet* s = &set;
  const Buffer* params_buffer = &set.params.at(slot);
  const Buffer* readback = &set.readback.at(slot);
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(slot);
  const glm::dmat4 to_origin = glm::translate(glm::dmat4(1.0), -set.origin);
  const VirGraphics* raster = vir.generator == PointGenerator::Raster ? graphics_.get() : nullptr;
  const Stage stages = raster ? Stage::Compute | Stage::Vertex | Stage::Geometry | Stage::Fragment : Stage::Compute;
  const Generation& pass = graph.add_pass<Generation>(
      dynamic ? "vir_points_dynamic" : "vir_points_static",
      [&](PassBuilder& b, Generation& d) {
        d.scene = scene;
        d.scene.vertices = b.read(scene.vertices, Use::StorageRead, stages);
        d.scene.indices = b.read(scene.indices, Use::StorageRead, stages);
        for (fg::BufferHandle& h : d.scene.skinned) h = b.read(h, Use::StorageRead, stages);
        for (size_t i = 0; i < handles.size(); ++i) d.out[i] = b.write(handles[i], Use::StorageWrite, stages);
        b.side_effect();  // the points are kept for later frames, which the graph cannot see
      },
      [this, s, params_buffer, readback, arena, raster, draws = std::move(draws), to_origin,
       split_levels = set.split_levels, fast_pass = vir.fast_pass](const Generation& d, PassContext& ctx) {
        VkCommandBuffer cmd = ctx.backend<VulkanBackend>().command_buffer();
        std::vector<const Buffer*> skinned;
        for (const fg::BufferHandle& h : d.scene.skinned) skinned.push_back(&buffer_of(ctx.buffer(h).handle));
        const Buffer& vertices = buffer_of(ctx.buffer(d.scene.vertices).handle);
        const Buffer& indices = buffer_of(ctx.buffer(d.scene.indices).handle);
        // Clear: counters to 0, the hash's keys and inverted minima to 0 (empty; vir_common.glsl).
        vkCmdFillBuffer(cmd, s->counters.buffer, 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, s->hash.buffer, 0, VK_WHOLE_SIZE, 0);
        compute_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT |
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        std::vector<DescriptorWrite> writes = {
            buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *params_buffer),
            buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->counters),
            level_descriptor(2, *s, 0),
            buffer_descriptor(device_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->candidates),
            buffer_descriptor(device_, 4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->records),
            buffer_descriptor(device_, 5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->tiles),
            buffer_descriptor(device_, 6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->hash),
            // 7, 8: a draw's windows (below); until then the first binding's worth.
            buffer_descriptor(device_, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vertices, 0,
                              std::min<VkDeviceSize>(vertices.size, device_.limits.maxStorageBufferRange)),
            buffer_descriptor(device_, 8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, indices, 0,
                              std::min<VkDeviceSize>(indices.size, device_.limits.maxStorageBufferRange)),
            level_descriptor(9, *s, 1),
            level_descriptor(10, *s, 2),
            level_descriptor(11, *s, 3),
            buffer_descriptor(device_, 12, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->pieces),
            buffer_descriptor(device_, 13, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s->deferred)};
        const VkPipelineBindPoint bind_point = raster ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE;
        if (!raster) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, generate_);
        bool first_draw = true;
        // Each draw in pieces that fit one dispatch and one binding, its
        // vertices and indices bound as windows (points/draw_windows.h).
        const BindingLimits limits{device_.limits.maxStorageBufferRange, device_.limits.minStorageBufferOffsetAlignment,
                                   PENUMBRA_MAX_DISPATCH_GROUPS, PENUMBRA_VIR_GROUP_SIZE};
        for (const TriangleDraw& draw : draws) {
          const Buffer& source =
              draw.skinned_vertices >= 0 ? *skinned.at(static_cast<size_t>(draw.skinned_vertices)) : vertices;
          const uint64_t vertex_count = draw.vertex_count ? draw.vertex_count : source.size / PENUMBRA_VERTEX_STRIDE;
          shader::VirDrawPush push{};
          push.model = glm::mat4(to_origin * glm::dmat4(draw.model));
          push.flags.x = fast_pass ? 0.0f : 1.0f;  // 1: the fast pass defers every triangle
          for (const DrawPiece& piece : draw_pieces(draw.index_count / 3, limits)) {
            const std::optional<DrawWindow> window =
                draw_window(draw.first_index, draw.vertex_offset, vertex_count, piece, source.size, indices.size,
                            PENUMBRA_VERTEX_STRIDE, limits);
            if (!window) {  // its vertices fit no binding: the mesh makes no points (said once)
              if (unbindable_meshes_.insert(draw.mesh).second)
                PENUMBRA_WARN("vir: mesh %u: its %llu vertices exceed one storage binding (%llu bytes): it makes no "
                              "points and casts no VIR shadow",
                              draw.mesh, static_cast<unsigned long long>(vertex_count),
                              static_cast<unsigned long long>(limits.max_range));
              break;
            }
            writes[7] = buffer_descriptor(device_, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, source,
                                          window->vertex_offset_bytes, window->vertex_range);
            writes[8] = buffer_descriptor(device_, 8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, indices,
                                          window->index_offset_bytes, window->index_range);
            bind_descriptors(device_, cmd, bind_point, point_layout_, 0, point_descriptors_, writes, arena);
            push.range = glm::vec4(as_float(window->first_index), as_float(piece.triangles * 3),
                                   as_float(static_cast<uint32_t>(window->vertex_offset)), 0.0f);
            vkCmdPushConstants(cmd, point_layout_, kVirStages, 0, sizeof(push), &push);
            if (raster) {
              // The dissertation's form: geometry shader, rasterizer, fragments
              // append. One rendering scope per draw with a barrier between:
              // draws append to the same buffers (atomics, but the validation
              // layer cannot tell), and no barrier may sit inside a scope.
              if (!first_draw)
                compute_barrier(cmd, VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
              raster->begin_generation(cmd);
              raster->draw_generation(cmd, piece.triangles * 3);
              raster->end_generation(cmd);
            } else {
              vkCmdDispatch(cmd, (piece.triangles + PENUMBRA_VIR_GROUP_SIZE - 1) / PENUMBRA_VIR_GROUP_SIZE, 1, 1);
            }
            first_draw = false;
          }
        }
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, point_layout_, 0, point_descriptors_, writes,
                         arena);
        auto args = [&] {
          after_compute(cmd);
          vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, args_);
          vkCmdDispatch(cmd, 1, 1, 1);
          after_compute(cmd);
        };
        // The triangles the fast pass left to the general path.
        args();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, generate_full_);
        vkCmdDispatchIndirect(cmd, s->counters.buffer, PENUMBRA_COUNTER_DEFERRED_DISPATCH * sizeof(uint32_t));
        // The split levels, breadth first: parts of depth d are read from
        // queue (d - 1) % 2 and split into the other. Levels nobody split
        // into dispatch no groups.
        for (uint32_t depth = 1; depth <= split_levels; ++depth) {
          const std::array<uint32_t, 2> push = {depth, (depth - 1) % 2};
          after_compute(cmd);
          vkCmdPushConstants(cmd, point_layout_, kVirStages, 0, sizeof(push), push.data());
          vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, split_args_);
          vkCmdDispatch(cmd, 1, 1, 1);
          after_compute(cmd);
          vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, split_);
          vkCmdDispatchIndirect(cmd, s->counters.buffer, PENUMBRA_COUNTER_SPLIT_DISPATCH * sizeof(uint32_t));
        }
        args();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tiles_);
        vkCmdDispatchIndirect(cmd, s->counters.buffer, PENUMBRA_COUNTER_TILE_DISPATCH * sizeof(uint32_t));
        args();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cull_);
        for (uint32_t phase = 0; phase < 2; ++phase) {
          vkCmdPushConstants(cmd, point_layout_, kVirStages, 0, sizeof(phase), &phase);
          vkCmdDispatchIndirect(cmd, s->counters.buffer, PENUMBRA_COUNTER_DISPATCH * sizeof(uint32_t));
          after_compute(cmd);
        }
        args();
        const VkBufferCopy copy{0, 0, PENUMBRA_COUNTER_COUNT * sizeof(uint32_t)};
        vkCmdCopyBuffer(cmd, s->counters.buffer, readback->buffer, 1, &copy);
        compute_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                        VK_ACCESS_2_HOST_READ_BIT);
      });
  set.pending.at(slot) = true;
  set.valid = true;
  ++set.generations;
  return {pass.out[0], pass.out[1]};
}

VirPoints::Outputs VirPoints::add_passes(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot,
                                         const TriangleSources& scene, std::span<const TriangleDraw> draws,
                                         const Buffer& views, bool drawn_into_after) {
  const VirSettings& vir = frame.vir;
  const lights::AreaLightShape& shape = frame.shape;
  if (!arenas_.empty()) reset_descriptor_arena(device_, arenas_.at(slot));
  for (auto& set : sets_) read_counters(*set, slot);
  stats_.static_set = sets_[0]->stats;  // what the hybrid's next plan sees (HybridRaster::spill_past_binding)
  stats_.dynamic_set = sets_[1]->stats;

  // What the points depend on: the light, the views' finest texel and
  // nearest plane (rounded, see quantize_down), the settings and the draws.
  const RateInputs inputs = rate_inputs(frame);
  auto base_key = [&] {
    uint64_t h = lights::hash_combine(0x5649520000000000ull, std::bit_cast<uint32_t>(inputs.texel));
    h = lights::hash_combine(h, std::bit_cast<uint32_t>(inputs.near));
    for (int i = 0; i < 4; ++i) h = lights::hash_combine(h, std::bit_cast<uint32_t>(inputs.tangents[i]));
    for (float f : {shape.center.x, shape.center.y, shape.center.z, shape.orientation.x, shape.orientation.y,
                    shape.orientation.z, shape.orientation.w, shape.width, shape.height, vir.density, vir.cull_cell})
      h = lights::hash_combine(h, std::bit_cast<uint32_t>(f));
    for (uint32_t u : {vir.levels, vir.lod, static_cast<uint32_t>(vir.centre_rate), static_cast<uint32_t>(vir.coherence_culling),
                       static_cast<uint32_t>(vir.conservative), static_cast<uint32_t>(uses_lattice(vir)),
                       static_cast<uint32_t>(vir.generator)})
      h = lights::hash_combine(h, u);
    return h;
  };
  std::array<std::vector<TriangleDraw>, 2> split;
  std::array<uint64_t, 2> keys = {base_key(), base_key()};
  std::array<uint64_t, 2> triangles{};
  for (const TriangleDraw& d : draws) {
    const size_t s = d.skinned_vertices >= 0 ? 1 : 0;
    split[s].push_back(d);
    triangles[s] += d.index_count / 3;
    keys[s] = lights::hash_combine(keys[s], d.mesh);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) keys[s] = lights::hash_combine(keys[s], std::bit_cast<uint32_t>(d.model[c][r]));
  }
  // Skinned vertices written this frame (the skin pass ran): new poses.
  bool posed = false;
  for (const fg::BufferHandle& h : scene.skinned) posed = posed || h.version > 0;

  std::array<std::optional<std::pair<fg::BufferHandle, fg::BufferHandle>>, 2> generated;
  for (size_t s = 0; s < 2; ++s) {
    PointSet& set = *sets_[s];
    const char* name = s == 1 ? "vir_points_dynamic" : "vir_points_static";
    if (split[s].empty()) {
      set.stats.exists = false;
      continue;
    }
    ensure_buffers(set, vir, triangles[s], first_frame_points(vir, frame.resolution, triangles[s], s == 1));
    const bool stale = !set.valid || set.key != keys[s] || (s == 1 && posed) || !vir.cache_points;
    if (!stale) {
      graph.skip_pass(name, s == 1 ? "no pose, light or view change: last generation's points hold"
                                   : "static meshes and light unchanged: cached points");
      continue;
    }
    set.key = keys[s];
    generated[s] = add_generation(graph, set, frame, slot, scene, split[s], s == 1);
  }

  // The maps: cleared to +inf (lit), then every point into every view.
  const auto view_count = static_cast<uint32_t>(frame.views.size());
  const uint32_t resolution = frame.resolution;
  // Views per traversal of the points, by method: the accumulation methods'
  // scratch holds one traversal's views.
  const uint32_t group = views_per_traversal(vir, view_count);
  const bool gs = vir.splat == SplatMethod::GeometryShader;
  const bool accumulate = vir.accumulate && !gs && group < view_count;
  if (accumulate && (scratch_layers_ != group || scratch_resolution_ != resolution)) {
    vkDeviceWaitIdle(device_.device);
    if (scratch_.image) destroy_image(device_, scratch_);
    ImageCreateInfo info;
    info.format = VK_FORMAT_R32_UINT;
    info.extent = {resolution, resolution};
    info.layers = group;
    info.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    scratch_ = create_image(device_, info);
    name_object(device_, scratch_.image, "vir_accumulation_scratch");
    scratch_layers_ = group;
    scratch_resolution_ = resolution;
    scratch_fresh_ = true;
  }

  // The sets' counters and points: this frame's versions where generated
  // now, else imported in the state the last frame left them.
  std::vector<SetRead> reads;
  for (size_t s = 0; s < 2; ++s) {
    PointSet& set = *sets_[s];
    if (split[s].empty() || !set.valid) continue;
    SetRead r;
    r.set = &set;
    r.offset = glm::vec3(set.origin - frame.camera_position);
    if (generated[s]) {
      r.counters = generated[s]->first;
      r.points = generated[s]->second;
    } else {
      const std::string prefix = s == 1 ? "vir_dynamic_" : "vir_static_";
      r.counters = graph.import_buffer(prefix + "counters", {set.counters.size}, physical_handle(set.counters), set.states[0]);
      r.points = graph.import_buffer(prefix + "points", {set.points.size}, physical_handle(set.points), set.states[1]);
      set.ids[0] = r.counters.id;
      set.ids[1] = r.points.id;
    }
    reads.push_back(r);
  }
  DescriptorArena* arena = arenas_.empty() ? nullptr : &arenas_.at(slot);
  shader::SplatPush base{};
  // With the worst-case rate every point is dense enough for every view, so
  // footprints are one texel and their per-view cost is skipped; the centre
  // rate leaves the corners to the footprint.
  const bool footprints = vir.footprint && vir.centre_rate;
  base.views = glm::vec4(0.0f, 0.0f, static_cast<float>(resolution), footprints ? 1.0f : 0.0f);
  base.offset.w = vir.density;
  base.source = glm::vec4(0.0f);  // slot 0: the set's first level is the splatted one
  fg::ImageDesc maps_desc{resolution, resolution, view_count, fg::Format::R32UI};
  maps_desc.array_view = true;

  // The static set's own maps, kept while they hold (static_maps.h): the
  // frame's maps start as their copy and only the dynamic points are splatted.
  // Not with the accumulation methods: each traversal's scratch overwrites
  // its layers of the maps, so they must see every point at once.
  const bool keep_static_maps = vir.cache_points && vir.cache_static_maps && !accumulate && !reads.empty() &&
                                reads.front().set == sets_[0].get();
  fg::ImageHandle maps;
  if (keep_static_maps) {
    static_maps_->ensure(view_count, resolution);
    shader::SplatPush static_push = base;
    static_push.offset = glm::vec4(reads.front().offset, base.offset.w);
    const uint64_t key = static_maps_key(sets_[0]->key, sets_[0]->generations, frame.views, static_push);
    fg::ImageHandle kept = static_maps_->import(graph);
    if (static_maps_->holds(key)) {
      graph.skip_pass("vir_clear_static_maps", "static points and views unchanged: cached maps");
      graph.skip_pass("vir_splat_static", "static points and views unchanged: cached maps");
    } else {
      kept = add_clear(graph, "vir_clear_static_maps", kept);
      kept = add_splat(graph, "vir_splat_static", {reads.front()}, kept, frame, base, views, arena, true);
      static_maps_->splatting(key);
    }
    const std::vector<SetRead> moving(reads.begin() + 1, reads.end());
    if (moving.empty() && !drawn_into_after) {
      maps = kept;  // nothing else to splat or draw: the resolve reads the kept maps themselves
    } else if (auto buffered = moving.empty() ? std::nullopt
                                              : add_buffer_splat(graph, moving, kept, maps_desc, frame, base, views,
                                                                 slot, arena)) {
      maps = *buffered;
    } else {
      struct Copy { fg::ImageHandle from, to; };
      const Copy& copy = graph.add_pass<Copy>(
          "vir_copy_static_maps",
          [&](PassBuilder& b, Copy& d) {
            d.from = b.read(kept, Use::TransferSrc);
            d.to = b.write(graph.create_image("splat_maps", maps_desc), Use::TransferDst);
          },
          [view_count, resolution](const Copy& d, PassContext& ctx) {
            VkImageCopy region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, view_count};
            region.dstSubresource = region.srcSubresource;
            region.extent = {resolution, resolution, 1};
            vkCmdCopyImage(ctx.backend<VulkanBackend>().command_buffer(), image_of(ctx.image(d.from).handle).image,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image_of(ctx.image(d.to).handle).image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
          });
      maps = moving.empty() ? copy.to : add_splat(graph, "vir_splat", moving, copy.to, frame, base, views, arena, false);
    }
  } else if (auto buffered = add_buffer_splat(graph, reads, std::nullopt, maps_desc, frame, base, views, slot, arena)) {
    maps = *buffered;
  } else {
    maps = add_clear(graph, "vir_clear_maps", graph.create_image("splat_maps", maps_desc));
    maps = add_splat(graph, "vir_splat", reads, maps, frame, base, views, arena, false);
  }

  stats_.lod = vir.lod;
  stats_.static_map_splats = static_maps_->splats();
  stats_.memory_bytes = 0;
  for (const auto& set : sets_)
    for (Buffer* b : set->buffers()) stats_.memory_bytes += b->buffer ? b->size : 0;
  Outputs outputs{maps, {}};
  if (vir.sampling_view != 0) outputs.counts = add_counts(graph, reads, views, base, arena);
  return outputs;
}

fg::ImageHandle VirPoints::add_clear(fg::FrameGraph& graph, const char* name, fg::ImageHandle maps) {
  struct Clear { fg::ImageHandle maps; };
  const Clear& clear = graph.add_pass<Clear>(
      name, [&](PassBuilder& b, Clear& d) { d.maps = b.write(maps, Use::TransferDst); },
      [](const Clear& d, PassContext& ctx) {
        VkClearColorValue empty{};
        empty.uint32[0] = PENUMBRA_EMPTY_DEPTH;
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS};
        vkCmdClearColorImage(ctx.backend<VulkanBackend>().command_buffer(), image_of(ctx.image(d.maps).handle).image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &empty, 1, &all);
      });
  return clear.maps;
}

fg::ImageHandle VirPoints::add_splat(fg::FrameGraph& graph, const char* name, const std::vector<SetRead>& reads,
                                     fg::ImageHandle into, const VirFrame& frame, const shader::SplatPush& base,
                                     const Buffer& views, DescriptorArena* arena, bool keep) {
  const VirSettings& vir = frame.vir;
  const auto view_count = static_cast<uint32_t>(frame.views.size());
  // Views per traversal of the points, by method (add_passes made the scratch).
  const uint32_t group = views_per_traversal(vir, view_count);
  const bool gs = vir.splat == SplatMethod::GeometryShader;
  const bool accumulate = vir.accumulate && !gs && group < view_count;
  const VkPipeline pipeline = splat_.pick(reads_before_min(vir.splat_read, device_));
  const Buffer* view_buffer = &views;
  struct Splat {
    std::vector<SetRead> sets;
    fg::ImageHandle maps;
  };
  Image* scratch = accumulate ? &scratch_ : nullptr;
  const bool scratch_fresh = accumulate && scratch_fresh_;
  if (accumulate) scratch_fresh_ = false;
  const Splat& splat = graph.add_pass<Splat>(
      name,
      [&](PassBuilder& b, Splat& d) {
        for (const SetRead& r : reads) d.sets.push_back(read_point_set(b, r, gs ? Stage::Vertex : Stage::Compute));
        d.maps = b.write(into, Use::StorageWrite, gs ? Stage::Fragment : Stage::Compute);
        if (keep) b.side_effect();  // the kept maps serve later frames, which the graph cannot see
      },
      [this, pipeline, view_buffer, arena, base, group, view_count, scratch, scratch_fresh, gs](const Splat& d,
                                                                                              PassContext& ctx) {
        VkCommandBuffer cmd = ctx.backend<VulkanBackend>().command_buffer();
        const Image& maps = image_of(ctx.image(d.maps).handle);
        const VkPipelineBindPoint bind_point = gs ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE;
        if (!gs) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        if (scratch_fresh) {
          const VkImageMemoryBarrier2 to_general =
              image_barrier(*scratch, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
          pipeline_barrier(cmd, std::span(&to_general, 1));
        }
        if (scratch)  // the maps' transition (by the graph, for compute) before the copies write them
          compute_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkImageView target = scratch ? scratch->view : maps.view;
        for (uint32_t first = 0; first < view_count; first += group) {
          const uint32_t count = std::min(group, view_count - first);
          if (scratch) {  // the accumulation methods: a cleared scratch per traversal
            VkClearColorValue empty{};
            empty.uint32[0] = PENUMBRA_EMPTY_DEPTH;
            const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS};
            vkCmdClearColorImage(cmd, scratch->image, VK_IMAGE_LAYOUT_GENERAL, &empty, 1, &all);
            compute_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                            VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
          }
          const auto level = static_cast<uint32_t>(base.source.x);
          for (const SetRead& r : d.sets) {
            const std::array<DescriptorWrite, 4> writes = {
                buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *view_buffer),
                buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, r.set->counters),
                level_descriptor(2, *r.set, level),
                image_descriptor(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, target, VK_IMAGE_LAYOUT_GENERAL)};
            bind_descriptors(device_, cmd, bind_point, splat_layout_, 0, splat_descriptors_, writes, arena);
            shader::SplatPush push = base;
            push.offset = glm::vec4(r.offset, base.offset.w);
            push.views.x = static_cast<float>(first);
            push.views.y = static_cast<float>(count);
            push.source.z = scratch ? 0.0f : static_cast<float>(first);
            vkCmdPushConstants(cmd, splat_layout_, kVirStages, 0, sizeof(push), &push);
            if (gs)
              graphics_->splat(cmd, r.set->counters.buffer, level, static_cast<uint32_t>(base.views.z));
            else
              vkCmdDispatchIndirect(cmd, r.set->counters.buffer,
                                    (PENUMBRA_COUNTER_SPLAT_DISPATCH + 4 * level) * sizeof(uint32_t));
          }
          if (scratch) {
            compute_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            VkImageCopy region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, count};
            region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, first, count};
            region.extent = {scratch_resolution_, scratch_resolution_, 1};
            vkCmdCopyImage(cmd, scratch->image, VK_IMAGE_LAYOUT_GENERAL, maps.image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
            compute_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
          }
        }
      });
  return splat.maps;
}

std::optional<fg::ImageHandle> VirPoints::add_buffer_splat(fg::FrameGraph& graph, const std::vector<SetRead>& reads,
                                                           std::optional<fg::ImageHandle> start,
                                                           const fg::ImageDesc& maps_desc, const VirFrame& frame,
                                                           const shader::SplatPush& base, const Buffer& views,
                                                           uint32_t slot, DescriptorArena* arena) {
  if (!frame.vir.splat_buffer) return std::nullopt;
  if (!buffer_splat_->fits(maps_desc.layers, maps_desc.width)) {
    if (!buffer_fallback_said_)
      PENUMBRA_WARN("vir: %u views at %u^2 exceed the storage-buffer splat's %d bindings of %u layers; "
                    "splatting into the image array instead", maps_desc.layers, maps_desc.width,
                    PENUMBRA_SPLAT_BUFFER_CHUNKS, buffer_splat_->layers_per_chunk(maps_desc.width));
    buffer_fallback_said_ = true;
    return std::nullopt;
  }
  std::vector<SplatSource> sources;
  const auto level = static_cast<uint32_t>(base.source.x);
  for (const SetRead& r : reads)
    sources.push_back({r.counters, r.points, &r.set->counters, level_descriptor(2, *r.set, level), r.offset});
  const uint32_t group = views_per_traversal(frame.vir, maps_desc.layers);
  return buffer_splat_->add_passes(graph, slot, sources, start, maps_desc, group, base, views, arena,
                                   reads_before_min(frame.vir.splat_read, device_));
}

fg::ImageHandle VirPoints::add_counts(fg::FrameGraph& graph, const std::vector<SetRead>& reads, const Buffer& views,
                                      const shader::SplatPush& base, DescriptorArena* arena) {
  const auto resolution = static_cast<uint32_t>(base.views.z);
  struct Clear { fg::ImageHandle counts; };
  const Clear& clear = graph.add_pass<Clear>(
      "vir_clear_counts",
      [&](PassBuilder& b, Clear& d) {
        fg::ImageDesc desc{resolution, resolution, 1, fg::Format::R32UI};
        desc.array_view = true;
        d.counts = b.write(b.create_image("sampling_counts", desc), Use::TransferDst);
      },
      [](const Clear& d, PassContext& ctx) {
        const VkClearColorValue zero{};
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(ctx.backend<VulkanBackend>().command_buffer(), image_of(ctx.image(d.counts).handle).image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &all);
      });
  struct Count { std::vector<SetRead> sets; fg::ImageHandle counts; };
  const Buffer* view_buffer = &views;
  const Count& count = graph.add_pass<Count>(
      "vir_sampling_count",
      [&](PassBuilder& b, Count& d) {
        for (const SetRead& r : reads) d.sets.push_back(read_point_set(b, r, Stage::Compute));
        d.counts = b.write(clear.counts, Use::StorageWrite, Stage::Compute);
      },
      [this, view_buffer, base, arena](const Count& d, PassContext& ctx) {
        VkCommandBuffer cmd = ctx.backend<VulkanBackend>().command_buffer();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, count_);
        const auto level = static_cast<uint32_t>(base.source.x);
        for (const SetRead& r : d.sets) {
          const std::array<DescriptorWrite, 4> writes = {
              buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *view_buffer),
              buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, r.set->counters),
              level_descriptor(2, *r.set, level),
              image_descriptor(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, image_of(ctx.image(d.counts).handle).view,
                               VK_IMAGE_LAYOUT_GENERAL)};
          bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, splat_layout_, 0, splat_descriptors_, writes,
                           arena);
          shader::SplatPush push = base;
          push.offset = glm::vec4(r.offset, 0.0f);
          push.views.x = 0.0f;  // view 0
          vkCmdPushConstants(cmd, splat_layout_, kVirStages, 0, sizeof(push), &push);
          vkCmdDispatchIndirect(cmd, r.set->counters.buffer, (PENUMBRA_COUNTER_SPLAT_DISPATCH + 4 * level) * sizeof(uint32_t));
        }
      });
  return count.counts;
}

void VirPoints::end_frame(const fg::FrameGraph& graph) {
  static_maps_->end_frame(graph);
  for (auto& set : sets_)
    for (size_t i = 0; i < set->ids.size(); ++i) {
      if (set->ids[i] == fg::kInvalidResource) continue;
      set->states[i] = graph.end_state(set->ids[i]);
      set->ids[i] = fg::kInvalidResource;
    }
}

glm::dvec3 VirPoints::origin(bool dynamic_set) const { return sets_.at(dynamic_set ? 1 : 0)->origin; }

std::vector<glm::uvec4> VirPoints::read_points(bool dynamic_set, uint32_t level) const {
  const PointSet& set = *sets_.at(dynamic_set ? 1 : 0);
  if (!set.points.buffer || level >= set.levels) return {};
  const std::vector<uint8_t> bytes = read_buffer(device_, set.points);
  const uint64_t count = set.stats.points(level);
  std::vector<glm::uvec4> out(count);
  std::memcpy(out.data(), bytes.data() + level * set.capacity * sizeof(glm::uvec4), count * sizeof(glm::uvec4));
  return out;
}

}  // namespace penumbra::points
