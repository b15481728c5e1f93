// One generation of a point set: the passes that turn triangles into VIR
// points (culling, splitting and tiling inside one generation callback).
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
#include "points/vir_points_detail.h"


namespace penumbra::points {

using namespace detail;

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


}  // namespace penumbra::points
