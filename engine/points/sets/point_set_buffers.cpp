// A point set's buffers and counters: made to the sizes the last generation
// asked for, read back a frame or two later into PointSetStats, and described
// for the logs.
#include "points/vir_points.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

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
#include "points/generation/draw_windows.h"
#include "points/sets/set_reads.h"
#include "points/sets/static_maps.h"
#include "points/generation/vir_graphics.h"
#include "points/vir_points_detail.h"


namespace penumbra::points {

using namespace detail;

uint64_t PointSetStats::overflow() const {
  uint64_t lost = 0;
  for (uint32_t l = 0; l < levels; ++l) lost += appended[l] > capacity ? appended[l] - capacity : 0;
  if (candidates > candidate_capacity) lost += candidates - candidate_capacity;
  if (records > record_capacity) lost += records - record_capacity;
  if (tiles > tile_capacity) lost += tiles - tile_capacity;
  if (deferred > deferred_capacity) lost += deferred - deferred_capacity;
  return lost;
}

std::vector<const PointSetStats*> PointStats::sets() const {
  std::vector<const PointSetStats*> out;
  if (static_set.exists) out.push_back(&static_set);
  for (const NamedPointSetStats& set : dynamic_sets)
    if (set.stats.exists) out.push_back(&set.stats);
  return out;
}

uint64_t PointStats::splatted_points() const {
  uint64_t points = 0;
  for (const PointSetStats* set : sets()) points += set->points(0);
  return points;
}

uint64_t PointStats::dynamic_points(uint32_t slot) const {
  uint64_t points = 0;
  for (const NamedPointSetStats& set : dynamic_sets) points += set.stats.exists ? set.stats.points(slot) : 0;
  return points;
}

uint64_t PointStats::overflow() const {
  uint64_t lost = 0;
  for (const PointSetStats* set : sets()) lost += set->overflow();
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
  for (const NamedPointSetStats& dynamic : stats.dynamic_sets) set(dynamic.name.c_str(), dynamic.stats);
  if (stats.static_map_splats > 0) out += " static maps splatted " + std::to_string(stats.static_map_splats) + "x;";
  char memory[64];
  std::snprintf(memory, sizeof(memory), " %.1f MB", static_cast<double>(stats.memory_bytes) / 1e6);
  return out + memory;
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
                  set.name.c_str(), static_cast<unsigned long long>(range),
                  static_cast<unsigned long long>(s.overflow()));
  }
  if ((s.overflow() > 0 && growable) || s.pieces > s.piece_capacity) set.valid = false;
}

void VirPoints::collect_stats() {
  for (PointSet* set : all_sets())
    for (uint32_t slot = 0; slot < set->pending.size(); ++slot) read_counters(*set, slot);
  stats_.static_set = static_set_->stats;
  stats_.static_set.exists = static_in_frame_ && static_set_->stats.exists;
  for (NamedPointSetStats& named : stats_.dynamic_sets) named.stats = set_named(named.name).stats;
}

std::unique_ptr<VirPoints::PointSet> VirPoints::make_set(std::string name) const {
  auto set = std::make_unique<PointSet>();
  set->dynamic = name != "static";
  set->name = std::move(name);
  set->pending.assign(frames_in_flight_, false);
  for (uint32_t i = 0; i < frames_in_flight_; ++i) {
    set->readback.push_back(create_buffer(device_, PENUMBRA_COUNTER_COUNT * sizeof(uint32_t),
                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
  }
  return set;
}

VirPoints::PointSet& VirPoints::set_named(const std::string& name) {
  if (name == static_set_->name) return *static_set_;
  for (const auto& set : dynamic_sets_)
    if (set->name == name) return *set;
  return *dynamic_sets_.emplace_back(make_set(name));
}

// A character's set outlives frames it is hidden in (it may come back with
// the same pose); one whose character left the scene goes. Rare (a scene
// change), so the device is waited on rather than the frames in flight tracked.
void VirPoints::drop_departed_sets(std::span<const PointCharacter> characters) {
  auto departed = [&](const std::unique_ptr<PointSet>& set) {
    return set->name != "dynamic" && std::none_of(characters.begin(), characters.end(), [&](const PointCharacter& c) {
             return set->name == "dynamic_" + c.name;
           });
  };
  if (std::none_of(dynamic_sets_.begin(), dynamic_sets_.end(), departed)) return;
  vkDeviceWaitIdle(device_.device);
  for (auto& set : dynamic_sets_)
    if (departed(set)) destroy_set(*set);
  std::erase_if(dynamic_sets_, departed);
}

void VirPoints::destroy_set(PointSet& set) {
  for (Buffer* b : set.buffers())
    if (b->buffer) destroy_buffer(device_, *b);
  for (Buffer& b : set.readback) destroy_buffer(device_, b);
  set.readback.clear();
}

std::vector<VirPoints::PointSet*> VirPoints::all_sets() const {
  std::vector<PointSet*> sets{static_set_.get()};
  for (const auto& set : dynamic_sets_) sets.push_back(set.get());
  return sets;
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
  // A character's set starts at what its triangles are expected to make
  // (first_frame_points bounds skinned sets by their triangles), not at the
  // floor the static set gets: one set per character would otherwise hold
  // point_capacity points (16 MB by default) however small the character,
  // and clear a hash sized from them every generation. It never shrinks:
  // following the expectation down and up again as the resolution or the
  // density change would reallocate the set each time.
  const uint64_t initial = set.dynamic && first ? std::max(first, set.capacity)
                                                : std::max<uint64_t>(vir.point_capacity, first);
  uint64_t capacity = sized(set.wanted_points, initial, sizeof(glm::uvec4));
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
  const std::array<uint64_t, 6> scratch_bytes = {
      candidate_capacity * sizeof(glm::uvec4), record_capacity * record_bytes,  tile_capacity * sizeof(glm::uvec2),
      hash_size * 2 * sizeof(uint32_t),         piece_capacity * piece_bytes,   deferred_capacity * deferred_bytes};
  for (size_t i = 0; i < scratch_bytes.size(); ++i) {
    // The hash is cleared by a transfer (vir_clear_<set>).
    const bool hash = std::string_view(PointSet::kBufferNames[2 + i]) == "hash";
    const VkBufferUsageFlags usage = hash ? storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT : storage;
    set.scratch[i] = create_buffer(device_, scratch_bytes[i], usage, false);
  }
  const std::string prefix = "vir_" + set.name + "_";
  name_object(device_, set.points.buffer, (prefix + "points").c_str());
  name_object(device_, set.counters.buffer, (prefix + "counters").c_str());
  set.capacity = capacity;
  set.candidate_capacity = candidate_capacity;
  set.record_capacity = record_capacity;
  set.tile_capacity = tile_capacity;
  set.piece_capacity = piece_capacity;
  set.deferred_capacity = deferred_capacity;
  set.hash_size = hash_size;
  set.levels = vir.levels;
  set.valid = false;
}

DescriptorWrite VirPoints::level_descriptor(uint32_t binding, const PointSet& set, uint32_t level) const {
  const VkDeviceSize bytes = set.capacity * sizeof(glm::uvec4);
  const uint32_t bound = level < set.levels ? level : 0;  // an alias for the shaders' unused bindings
  return buffer_descriptor(device_, binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, set.points, bound * bytes, bytes);
}


}  // namespace penumbra::points
