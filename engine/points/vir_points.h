#pragma once
// VIR, View Independent Rasterization (docs/ARCHITECTURE.md, "VIR points"):
// every triangle becomes points dense enough for all V light-sample views,
// and all V depth buffers are splatted from them.
//
//   vir_points_static   static meshes + light   → static point set    (skipped while meshes and light hold still)
//   vir_points_dynamic  the moving characters'  → their point set     (points/sets/point_character.h)
//   vir_points_dynamic_<character>              a still character's own set (made when it stops, then skipped)
//   vir_clear_maps                              → splat_maps (V layers, r32ui, +inf)
//   vir_splat           point sets + V views    → splat_maps          (shadow_resolve reads them)
//
// With VirSettings::cache_static_maps the static points get maps of their own,
// kept across frames like the point sets (static_maps.h says when they hold):
//
//   vir_clear_static_maps                       → vir_static_maps     (skipped while they hold)
//   vir_splat_static    static set + V views    → vir_static_maps     (skipped while they hold)
//   vir_copy_static_maps vir_static_maps        → splat_maps          (instead of vir_clear_maps)
//   vir_splat           dynamic sets + V views  → splat_maps
//
// Point sets live across frames (they are caches); the maps are a transient.
// Each set holds `levels` LoD levels made in one traversal of the triangles,
// from level `lod` (the one the views splat, in slot 0) on: by default only
// that one is made.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/frame_resources.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "lights/area_light.h"
#include "points/splat/buffer_splat.h"
#include "points/splat/splat_pipelines.h"
#include "points/sets/point_character.h"
#include "points/vir_settings.h"
#include "shared/shadow_types.h"
#include "shared/point_types.h"

namespace penumbra::points {

// Every stage of VIR's pipeline layouts (compute passes, the raster generator
// and the geometry-shader splat share them); push constants name all of them.
inline constexpr VkShaderStageFlags kVirStages = VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_VERTEX_BIT |
                                                 VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// One draw as point generation reads it.
struct TriangleDraw {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  int32_t vertex_offset = 0;
  uint32_t vertex_count = 0;      // from vertex_offset on; 0: to the end of the buffer (skinned meshes)
  int32_t skinned_vertices = -1;  // GpuSkinning mesh; -1: the static vertex buffer
  glm::mat4 model{1.0f};          // world
  uint32_t mesh = 0;              // for the cache key
  int32_t character = -1;         // skinned draws: index into VirFrame::characters; -1: none
  // For the hybrid's cost model (points/hybrid/raster_or_points.h).
  uint32_t draw_item = 0;            // its index in the frame's draws
  OutlineLevels outlines;            // its raster outlines (index_count / 3 at level 0 where it has none)
  glm::vec3 axis_areas{0.0f};        // object-space Σ area·|n| per axis
  glm::vec3 centre{0.0f};            // of its world bounds
  glm::vec3 half_extent{0.0f};
};

// What the counters said after a set was last generated.
struct PointSetStats {
  bool exists = false;
  uint64_t generations = 0;  // how often the set was made (the rest of the frames reused it)
  uint32_t levels = 0;                                          // slots made: levels lod, lod + 1, ...
  uint64_t capacity = 0;                                        // points per level
  std::array<uint64_t, PENUMBRA_MAX_POINT_LEVELS> appended{};   // may exceed capacity
  std::array<uint64_t, PENUMBRA_MAX_POINT_LEVELS> culled{};     // by spatial-coherence culling
  uint64_t candidates = 0, candidate_capacity = 0;
  uint64_t records = 0, record_capacity = 0, tiles = 0, tile_capacity = 0;
  uint64_t pieces = 0, piece_capacity = 0;  // parts of split triangles: the most one level asked for, per queue
  uint64_t deferred = 0, deferred_capacity = 0;  // triangles the fast pass left to the full one
  uint32_t split_levels = 0;                 // the deepest level steep big triangles were split to
  uint64_t triangles = 0, sub_pixel = 0, peri_pixel = 0, supra_pixel = 0;
  uint64_t degenerate = 0, behind = 0, clamped = 0, probe_full = 0;
  // Slot 0 is the splatted level (VirSettings::lod), slot k level lod + k.
  uint64_t points(uint32_t level) const { return std::min<uint64_t>(appended.at(level), capacity); }
  // Points, candidates, records or tiles that did not fit (reported, never written).
  uint64_t overflow() const;
  bool overflow_at_limit = false;  // the overflow is of buffers as large as one binding holds: growth cannot fix it
};

struct NamedPointSetStats {
  std::string name;  // "dynamic_<character>" (points/sets/point_character.h)
  PointSetStats stats;
};

struct PointStats {
  PointSetStats static_set;
  std::vector<NamedPointSetStats> dynamic_sets;  // the sets the last frame read, in its characters' order
  uint32_t lod = 0;  // the level splatted (slot 0 of each set)
  uint64_t static_map_splats = 0;  // how often the cached static maps were splatted (cache_static_maps)
  uint64_t memory_bytes = 0;  // point sets and their working buffers
  // Every set that exists, static first.
  std::vector<const PointSetStats*> sets() const;
  // Summed over sets(): points at slot 0 (the splatted level), the dynamic sets' at `slot`, what overflowed.
  uint64_t splatted_points() const;
  uint64_t dynamic_points(uint32_t slot) const;
  uint64_t overflow() const;
};

// One line for logs: points per set at the splatted level, culled, overflow, memory.
std::string describe(const PointStats& stats);

class VirGraphics;
class StaticMaps;

// The triangles' buffers as this frame's graph knows them: the static vertex
// and index buffers, and GpuSkinning's outputs by mesh id.
struct TriangleSources {
  fg::BufferHandle vertices, indices;
  std::vector<fg::BufferHandle> skinned;
};

// What one frame's light asks of VIR.
struct VirFrame {
  const VirSettings& vir;
  uint32_t resolution = 0;                   // R of the views
  const lights::AreaLightShape& shape;
  std::span<const shader::ShadowView> views; // camera-relative
  glm::dvec3 camera_position{0.0};           // world
  std::span<const PointCharacter> characters = {};  // TriangleDraw::character indexes them
  // The frame slot's upload ring and descriptor arena (VulkanBackend::frame_resources):
  // the generations' parameters and every pass's descriptor sets.
  fg_vulkan::FrameResources* resources = nullptr;
};

class VirPoints {
 public:
  static Result<std::unique_ptr<VirPoints>> create(Device& device, uint32_t frames_in_flight);
  ~VirPoints();
  VirPoints(const VirPoints&) = delete;
  VirPoints& operator=(const VirPoints&) = delete;

  Status check_settings(const VirSettings& vir) const;

  struct PointSet;
  // A set as one frame's traversals read it.
  struct SetRead {
    fg::BufferHandle counters, points;
    const PointSet* set = nullptr;
    glm::vec3 offset{0.0f};  // set origin minus this frame's camera
  };
  // The sets the frame's splat reads (static first), this frame's versions.
  struct FramePoints {
    std::vector<SetRead> reads;
  };
  // The point sets' passes (the vir_points system's work): each set made
  // again where its inputs changed (vir_points_<set>, vir_split_<set>,
  // vir_tiles_<set>, vir_cull_<set>) or skipped with the reason. The slot's
  // previous frame has finished: its counters are read first.
  FramePoints add_point_sets(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot,
                             const TriangleSources& scene, std::span<const TriangleDraw> draws);
  // The splat of `points` into the V maps (the shadow_maps system's work) and
  // with VirSettings::sampling_view the counts. `views` is the slot's
  // ShadowView buffer (host-written before submission). `drawn_into_after`:
  // a later pass writes the returned maps (the hybrid's atomic raster form),
  // so they are never the kept static maps themselves but this frame's copy.
  struct Outputs {
    fg::ImageHandle maps;
    fg::ImageHandle counts;  // points per texel of view 0 (r32ui, 1 layer), with VirSettings::sampling_view
  };
  Outputs add_splat_passes(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot, const FramePoints& points,
                           const BufferRange& views, bool drawn_into_after);

  // After the GPU is idle: the counters of every finished frame.
  void collect_stats();
  const PointStats& stats() const { return stats_; }
  // The points of one slot of every set the last frame read, static first
  // (0: the splatted level; xyz relative to `origin`; w packed), after the GPU is idle.
  struct SetPoints {
    std::string name;
    glm::dvec3 origin{0.0};  // world
    std::vector<glm::uvec4> points;
  };
  std::vector<SetPoints> read_points(uint32_t level) const;

 private:
  // Clears `maps` to +inf (lit): pass `name`.
  fg::ImageHandle add_clear(fg::FrameGraph& graph, const char* name, fg::ImageHandle maps);
  // Splats every point of `reads` into every view of `maps`: pass `name`.
  // `keep` marks the pass a side effect (its maps outlive the frame).
  fg::ImageHandle add_splat(fg::FrameGraph& graph, const char* name, const std::vector<SetRead>& reads,
                            fg::ImageHandle maps, const VirFrame& frame, const shader::SplatPush& base,
                            const BufferRange& views, DescriptorArena* arena, bool keep);
  // The frame's maps through the storage-buffer splat when VirSettings::splat_buffer
  // asks for it and V layers fit its bindings; nullopt: the image path.
  std::optional<fg::ImageHandle> add_buffer_splat(fg::FrameGraph& graph, const std::vector<SetRead>& reads,
                                                  std::optional<fg::ImageHandle> start, const fg::ImageDesc& maps_desc,
                                                  const VirFrame& frame, const shader::SplatPush& base,
                                                  const BufferRange& views, uint32_t slot, DescriptorArena* arena);
  fg::ImageHandle add_counts(fg::FrameGraph& graph, const std::vector<SetRead>& reads, const BufferRange& views,
                             const shader::SplatPush& base, DescriptorArena* arena);
  explicit VirPoints(Device& device);
  Status create_pipelines();
  void read_counters(PointSet& set, uint32_t slot);
  void ensure_buffers(PointSet& set, const VirSettings& vir, uint64_t triangles, uint64_t expected_points);
  // Binding `binding` to level `level` of the set's points (levels are ranges of one buffer).
  DescriptorWrite level_descriptor(uint32_t binding, const PointSet& set, uint32_t level) const;
  // The draws of one set (static, or one character's) and what its points depend on.
  struct SetInput {
    std::string name;  // point_set_name
    std::vector<TriangleDraw> draws;
    uint64_t key = 0;
    uint64_t triangles = 0;
  };
  // Static first, then the moving characters', then the still ones' in the frame's order.
  std::vector<SetInput> set_inputs(const VirFrame& frame, std::span<const TriangleDraw> draws,
                                   const TriangleSources& scene) const;
  std::vector<SetRead> add_generations(fg::FrameGraph& graph, const VirFrame& frame, uint32_t slot,
                                       const TriangleSources& scene, const std::vector<SetInput>& inputs);
  // A set with its per-slot parameter and readback buffers, its points not yet made.
  std::unique_ptr<PointSet> make_set(std::string name) const;
  // The set of that name, made on first use.
  PointSet& set_named(const std::string& name);
  // Sets of characters no longer in the scene (not merely hidden) are destroyed.
  void drop_departed_sets(std::span<const PointCharacter> characters);
  void destroy_set(PointSet& set);
  std::vector<PointSet*> all_sets() const;
  void ensure_scratch(uint32_t layers, uint32_t resolution);
  fg::ImageHandle add_maps(fg::FrameGraph& graph, const VirFrame& frame, const std::vector<SetRead>& reads,
                           const shader::SplatPush& base, const BufferRange& views, uint32_t slot, DescriptorArena* arena,
                           bool accumulate, bool drawn_into_after);
  fg::ImageHandle add_copy_static_maps(fg::FrameGraph& graph, fg::ImageHandle kept, const fg::ImageDesc& maps_desc);
  // One generation of a set (point_generation.cpp): vir_points_<set>
  // (generate), vir_split_<set>, vir_tiles_<set>, vir_cull_<set>, each a
  // pass that rewrites the set's buffers, so the graph orders them, derives
  // the barriers between them and times each. Returns this frame's versions
  // of the set's counters and points.
  std::pair<fg::BufferHandle, fg::BufferHandle> add_generation(fg::FrameGraph& graph, PointSet& set,
                                                               const VirFrame& frame, uint32_t slot,
                                                               const TriangleSources& scene,
                                                               std::vector<TriangleDraw> draws);
  // In PointSet::buffers() order (PointSet::kBufferNames).
  using SetHandles = std::array<fg::BufferHandle, 8>;
  static constexpr size_t kHashHandle = 5;
  struct GenerationBindings {  // what the generation's passes bind, for one slot
    const PointSet* set = nullptr;
    BufferRange params;  // this generation's shader::VirParams, in the frame's upload ring
    DescriptorArena* arena = nullptr;
  };
  BufferRange write_params(const PointSet& set, const VirFrame& frame) const;
  struct SetStage {  // one step after generation: its name in vir_<name>_<set>, its commands
    std::string name;
    std::function<void(VkCommandBuffer)> record;
    std::string skip_reason;  // not empty: nothing to do this generation
  };
  std::vector<SetStage> split_tile_cull(const PointSet& set, uint32_t slot) const;
  // `tail`: stages recorded at the end of the pass (without generation_passes).
  SetHandles add_generate_pass(fg::FrameGraph& graph, const std::string& name, const GenerationBindings& bindings,
                               const SetHandles& in, const TriangleSources& scene, std::vector<TriangleDraw> draws,
                               const VirSettings& vir, std::vector<SetStage> tail);
  void record_draws(VkCommandBuffer cmd, std::vector<DescriptorWrite>& writes, DescriptorArena* arena,
                    const VirGraphics* raster, const std::vector<TriangleDraw>& draws,
                    const std::vector<const Buffer*>& skinned, const Buffer& vertices, const Buffer& indices,
                    const glm::dmat4& to_origin, bool fast_pass);
  SetHandles add_set_pass(fg::FrameGraph& graph, const std::string& name, const GenerationBindings& bindings,
                          const SetHandles& in, std::function<void(VkCommandBuffer)> record);
  // Clears the counters and the hash: vir_clear_<set>.
  SetHandles add_clear_pass(fg::FrameGraph& graph, const std::string& name, const SetHandles& in);
  // `buffers`: this frame's SetHandles, resolved by the pass.
  std::vector<DescriptorWrite> generation_writes(const GenerationBindings& bindings,
                                                 const std::array<const Buffer*, 8>& buffers, const Buffer& vertices,
                                                 const Buffer& indices) const;
  void dispatch_args(VkCommandBuffer cmd) const;

  Device& device_;
  DescriptorLayout point_descriptors_, splat_descriptors_;
  VkPipelineLayout point_layout_ = VK_NULL_HANDLE, splat_layout_ = VK_NULL_HANDLE;
  VkPipeline generate_ = VK_NULL_HANDLE, generate_full_ = VK_NULL_HANDLE;  // the fast pass and the general path
  VkPipeline split_ = VK_NULL_HANDLE, split_args_ = VK_NULL_HANDLE, tiles_ = VK_NULL_HANDLE, cull_ = VK_NULL_HANDLE,
             args_ = VK_NULL_HANDLE;
  std::set<uint32_t> unbindable_meshes_;  // meshes whose vertices fit no storage binding, warned about once
  SplatPipelines splat_;  // vir_splat.comp, with and without the read before the atomic min
  VkPipeline count_ = VK_NULL_HANDLE;  // vir_count.comp, the sampling-rate view
  // The graphics-pipeline generator and splat; null where the device lacks their features.
  std::unique_ptr<VirGraphics> graphics_;
  Status graphics_support_ = Ok{};
  std::unique_ptr<PointSet> static_set_;
  std::vector<std::unique_ptr<PointSet>> dynamic_sets_;  // one per character seen, in the order they first came
  bool static_in_frame_ = false;  // the last frame's draws had static triangles
  // Serial and partial splats with accumulation: a K-layer scratch image.
  Image scratch_{};
  uint32_t scratch_layers_ = 0, scratch_resolution_ = 0;
  bool scratch_fresh_ = false;  // still in its creation layout
  std::unique_ptr<StaticMaps> static_maps_;
  std::unique_ptr<BufferSplat> buffer_splat_;  // VirSettings::splat_buffer
  bool buffer_fallback_said_ = false;          // the fall back to the image was logged
  PointStats stats_;
  uint32_t frames_in_flight_ = 1;
};

}  // namespace penumbra::points
