// One generation of a point set: the passes that turn triangles into VIR
// points (generate, split, tile, cull), each a pass of the frame graph.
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
#include "points/generation/draw_windows.h"
#include "points/sets/set_reads.h"
#include "points/sets/static_maps.h"
#include "points/generation/vir_graphics.h"
#include "points/vir_points_detail.h"


namespace penumbra::points {

using namespace detail;

namespace {

// A pass's versions of a set's buffers as the buffers behind them.
std::array<const Buffer*, 8> resolved(const fg_vulkan::VkPass& ctx, const std::array<fg::BufferHandle, 8>& handles) {
  std::array<const Buffer*, 8> buffers{};
  for (size_t i = 0; i < handles.size(); ++i) buffers[i] = &ctx.buffer(handles[i]);
  return buffers;
}

}  // namespace

std::pair<fg::BufferHandle, fg::BufferHandle> VirPoints::add_generation(fg::FrameGraph& graph, PointSet& set,
                                                                        const VirFrame& frame, uint32_t slot,
                                                                        const TriangleSources& scene,
                                                                        std::vector<TriangleDraw> draws) {
  const VirSettings& vir = frame.vir;
  set.origin = frame.camera_position;

  SetHandles handles;
  const std::string& set_name = set.name;
  const auto buffers = set.buffers();
  for (size_t i = 0; i < handles.size(); ++i)
    handles[i] = graph.import_persistent_buffer("vir_" + set_name + "_" + PointSet::kBufferNames[i],
                                                {buffers[i]->size}, physical_handle(*buffers[i]));
  const GenerationBindings bindings{&set, write_params(set, frame), frame.resources->descriptors()};
  handles = add_clear_pass(graph, "vir_clear_" + set_name, handles);
  std::vector<SetStage> stages = split_tile_cull(set, slot);
  if (vir.generation_passes) {
    handles = add_generate_pass(graph, "vir_points_" + set_name, bindings, handles, scene, std::move(draws), vir, {});
    for (SetStage& stage : stages) {
      const std::string name = "vir_" + stage.name + "_" + set_name;
      if (stage.skip_reason.empty())
        handles = add_set_pass(graph, name, bindings, handles, std::move(stage.record));
      else
        graph.skip_pass(name, stage.skip_reason);
    }
  } else {
    std::erase_if(stages, [](const SetStage& stage) { return !stage.skip_reason.empty(); });
    handles = add_generate_pass(graph, "vir_points_" + set_name, bindings, handles, scene, std::move(draws), vir,
                                std::move(stages));
  }
  set.pending.at(slot) = true;
  set.valid = true;
  ++set.generations;
  return {handles[0], handles[1]};
}


// The set's VirParams for this generation, into the frame's upload ring.
BufferRange VirPoints::write_params(const PointSet& set, const VirFrame& frame) const {
  const VirSettings& vir = frame.vir;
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
  return frame.resources->upload(&params, sizeof(params)).range();
}

// After generation: split, tile and cull. With VirSettings::generation_passes
// each is a pass of its own, so the graph derives the barriers between them
// and the trace times each; otherwise they run at the end of the generation pass.
std::vector<VirPoints::SetStage> VirPoints::split_tile_cull(const PointSet& set, uint32_t slot) const {
  std::vector<SetStage> stages;
  const uint32_t split_levels = set.split_levels;
  const auto split = [this, split_levels, s = &set](VkCommandBuffer cmd) {
    // The split levels, breadth first: parts of depth d are read from queue
    // (d - 1) % 2 and split into the other. Levels nobody split into
    // dispatch no groups.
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
  };
  stages.push_back({"split", split, split_levels > 0 ? "" : "no split levels (VirSettings::max_splits is 0)"});
  stages.push_back({"tiles", [this, s = &set](VkCommandBuffer cmd) {
                      dispatch_args(cmd);
                      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tiles_);
                      vkCmdDispatchIndirect(cmd, s->counters.buffer,
                                            PENUMBRA_COUNTER_TILE_DISPATCH * sizeof(uint32_t));
                    }, ""});
  const Buffer* readback = &set.readback.at(slot);
  const auto cull = [this, readback, s = &set](VkCommandBuffer cmd) {
    // Spatial-coherence culling in two phases (vir_cull.comp), then the
    // counts the splat and the host read.
    dispatch_args(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cull_);
    for (uint32_t phase = 0; phase < 2; ++phase) {
      vkCmdPushConstants(cmd, point_layout_, kVirStages, 0, sizeof(phase), &phase);
      vkCmdDispatchIndirect(cmd, s->counters.buffer, PENUMBRA_COUNTER_DISPATCH * sizeof(uint32_t));
      after_compute(cmd);
    }
    dispatch_args(cmd);
    const VkBufferCopy copy{0, 0, PENUMBRA_COUNTER_COUNT * sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, s->counters.buffer, readback->buffer, 1, &copy);
    compute_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                    VK_ACCESS_2_HOST_READ_BIT);
  };
  stages.push_back({"cull", cull, ""});
  return stages;
}

// Counters to 0, the hash's keys and inverted minima to 0 (empty;
// vir_common.glsl): a transfer pass of its own, so the graph derives the
// barrier into the generation.
VirPoints::SetHandles VirPoints::add_clear_pass(fg::FrameGraph& graph, const std::string& name, const SetHandles& in) {
  struct Clear {
    fg::BufferHandle counters, hash;
  };
  const Clear& pass = graph.add_pass<Clear>(
      name,
      [&](PassBuilder& b, Clear& d) {
        d.counters = b.write(in[0], Use::TransferDst, Stage::Transfer);
        d.hash = b.write(in[kHashHandle], Use::TransferDst, Stage::Transfer);
      },
      [](const Clear& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        for (fg::BufferHandle h : {d.counters, d.hash}) vkCmdFillBuffer(ctx.cmd(), ctx.buffer(h).buffer, 0, VK_WHOLE_SIZE, 0);
      });
  SetHandles out = in;
  out[0] = pass.counters;
  out[kHashHandle] = pass.hash;
  return out;
}

// Every draw through the fast pass (in pieces that fit one dispatch and one
// binding, points/generation/draw_windows.h), then the general path over what
// it deferred.
VirPoints::SetHandles VirPoints::add_generate_pass(fg::FrameGraph& graph, const std::string& name,
                                                   const GenerationBindings& bindings, const SetHandles& in,
                                                   const TriangleSources& scene, std::vector<TriangleDraw> draws,
                                                   const VirSettings& vir, std::vector<SetStage> tail) {
  struct Generation {
    TriangleSources scene;
    SetHandles out;
  };
  const glm::dmat4 to_origin = glm::translate(glm::dmat4(1.0), -bindings.set->origin);
  const VirGraphics* raster = vir.generator == PointGenerator::Raster ? graphics_.get() : nullptr;
  const Stage stages = raster ? Stage::Compute | Stage::Vertex | Stage::Geometry | Stage::Fragment : Stage::Compute;
  const Generation& pass = graph.add_pass<Generation>(
      name,
      [&](PassBuilder& b, Generation& d) {
        d.scene = scene;
        d.scene.vertices = b.read(scene.vertices, Use::StorageRead, stages);
        d.scene.indices = b.read(scene.indices, Use::StorageRead, stages);
        for (fg::BufferHandle& h : d.scene.skinned) h = b.read(h, Use::StorageRead, stages);
        for (size_t i = 0; i < in.size(); ++i) d.out[i] = b.write(in[i], Use::StorageWrite, stages);
        b.side_effect();  // the points are kept for later frames, which the graph cannot see
      },
      [this, bindings, raster, draws = std::move(draws), to_origin, fast_pass = vir.fast_pass,
       tail = std::move(tail)](const Generation& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const PointSet* s = bindings.set;
        std::vector<const Buffer*> skinned;
        for (const fg::BufferHandle& h : d.scene.skinned) skinned.push_back(&ctx.buffer(h));
        const Buffer& vertices = ctx.buffer(d.scene.vertices);
        const Buffer& indices = ctx.buffer(d.scene.indices);
        std::vector<DescriptorWrite> writes = generation_writes(bindings, resolved(ctx, d.out), vertices, indices);
        record_draws(cmd, writes, bindings.arena, raster, draws, skinned, vertices, indices, to_origin, fast_pass);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, point_layout_, 0, point_descriptors_, writes,
                         bindings.arena);
        // The triangles the fast pass left to the general path.
        dispatch_args(cmd);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, generate_full_);
        vkCmdDispatchIndirect(cmd, s->counters.buffer, PENUMBRA_COUNTER_DEFERRED_DISPATCH * sizeof(uint32_t));
        for (const SetStage& stage : tail) stage.record(cmd);  // without generation_passes
      });
  return pass.out;
}

// Each draw in pieces that fit one dispatch and one binding, its vertices and
// indices bound as windows (points/generation/draw_windows.h); `writes` is left with the
// last window bound.
void VirPoints::record_draws(VkCommandBuffer cmd, std::vector<DescriptorWrite>& writes, DescriptorArena* arena,
                             const VirGraphics* raster, const std::vector<TriangleDraw>& draws,
                             const std::vector<const Buffer*>& skinned, const Buffer& vertices, const Buffer& indices,
                             const glm::dmat4& to_origin, bool fast_pass) {
  const VkPipelineBindPoint bind_point = raster ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE;
  if (!raster) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, generate_);
  bool first_draw = true;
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
      const std::optional<DrawWindow> window = draw_window(draw.first_index, draw.vertex_offset, vertex_count, piece,
                                                           source.size, indices.size, PENUMBRA_VERTEX_STRIDE, limits);
      if (!window) {  // its vertices fit no binding: the mesh makes no points (said once)
        if (unbindable_meshes_.insert(draw.mesh).second)
          PENUMBRA_WARN("vir: mesh %u: its %llu vertices exceed one storage binding (%llu bytes): it makes no "
                        "points and casts no VIR shadow",
                        draw.mesh, static_cast<unsigned long long>(vertex_count),
                        static_cast<unsigned long long>(limits.max_range));
        break;
      }
      writes[7] = buffer_descriptor(device_, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, source, window->vertex_offset_bytes,
                                    window->vertex_range);
      writes[8] = buffer_descriptor(device_, 8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, indices, window->index_offset_bytes,
                                    window->index_range);
      bind_descriptors(device_, cmd, bind_point, point_layout_, 0, point_descriptors_, writes, arena);
      push.range = glm::uvec4(window->first_index, piece.triangles * 3, static_cast<uint32_t>(window->vertex_offset), 0u);
      vkCmdPushConstants(cmd, point_layout_, kVirStages, 0, sizeof(push), &push);
      if (raster) {
        // The dissertation's form: geometry shader, rasterizer, fragments
        // append. One rendering scope per draw with a barrier between: draws
        // append to the same buffers (atomics, but the validation layer
        // cannot tell), and no barrier may sit inside a scope.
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
}

std::vector<DescriptorWrite> VirPoints::generation_writes(const GenerationBindings& bindings,
                                                          const std::array<const Buffer*, 8>& buffers,
                                                          const Buffer& vertices, const Buffer& indices) const {
  const PointSet& set = *bindings.set;
  auto scratch = [&](uint32_t binding, size_t i) {
    return buffer_descriptor(device_, binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *buffers[2 + i]);
  };
  return {buffer_descriptor(device_, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindings.params),
          buffer_descriptor(device_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *buffers[0]),
          level_descriptor(2, set, 0),
          scratch(3, 0),
          scratch(4, 1),
          scratch(5, 2),
          scratch(6, 3),
          // 7, 8: a draw's windows (add_generate_pass); until then the first binding's worth.
          buffer_descriptor(device_, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vertices, 0,
                            std::min<VkDeviceSize>(vertices.size, device_.limits.maxStorageBufferRange)),
          buffer_descriptor(device_, 8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, indices, 0,
                            std::min<VkDeviceSize>(indices.size, device_.limits.maxStorageBufferRange)),
          level_descriptor(9, set, 1),
          level_descriptor(10, set, 2),
          level_descriptor(11, set, 3),
          scratch(12, 4),
          scratch(13, 5)};
}

// The indirect arguments of the next dispatch from the counters (vir_args.comp).
void VirPoints::dispatch_args(VkCommandBuffer cmd) const {
  after_compute(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, args_);
  vkCmdDispatch(cmd, 1, 1, 1);
  after_compute(cmd);
}

// The passes after generation read and rewrite the set's buffers only.
// Bindings 7 and 8 (the scene's vertices and indices) get the set's counters
// (small, within any binding range): the layout has them, but no shader after generation reads them, and
// so the scene stays out of these passes' declared reads.
VirPoints::SetHandles VirPoints::add_set_pass(fg::FrameGraph& graph, const std::string& name,
                                              const GenerationBindings& bindings, const SetHandles& in,
                                              std::function<void(VkCommandBuffer)> record) {
  struct SetPass {
    fg::BufferHandle vertices, indices;
    SetHandles out;
  };
  const GenerationBindings b = bindings;
  const SetPass& pass = graph.add_pass<SetPass>(
      name,
      [&](PassBuilder& builder, SetPass& d) {
        for (size_t i = 0; i < in.size(); ++i) d.out[i] = builder.write(in[i], Use::StorageWrite, Stage::Compute);
        builder.side_effect();  // the points are kept for later frames, which the graph cannot see
      },
      [this, b, record = std::move(record)](const SetPass& d, PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        const std::vector<DescriptorWrite> writes =
            generation_writes(b, resolved(ctx, d.out), b.set->counters, b.set->counters);
        bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, point_layout_, 0, point_descriptors_, writes,
                         b.arena);
        record(cmd);
      });
  return pass.out;
}

}  // namespace penumbra::points
