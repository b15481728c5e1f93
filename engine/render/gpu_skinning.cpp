#include "render/gpu_skinning.h"

#include <array>
#include <cstring>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"

namespace penumbra::render {
namespace {

constexpr VkBufferUsageFlags kStaticUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

Buffer upload_static(Device& device, const void* data, size_t bytes, const Buffer& empty, const char* name) {
  if (bytes == 0) return empty;
  Buffer buffer = create_buffer(device, bytes, kStaticUsage, false);
  upload_buffer(device, buffer, data, bytes);
  name_object(device, buffer.buffer, name);
  return buffer;
}

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
  return alignment ? (value + alignment - 1) / alignment * alignment : value;
}

}  // namespace

SkinnedMeshData make_skinned_mesh_data(const scene::Primitive& primitive, uint32_t joint_count) {
  SkinnedMeshData data;
  data.vertex_count = static_cast<uint32_t>(primitive.positions.size());
  data.influence_count = joint_count > 0 ? primitive.influence_count : 0;
  data.joint_count = joint_count;
  data.target_count = static_cast<uint32_t>(primitive.targets.size());
  for (uint32_t v = 0; v < data.vertex_count; ++v) {
    const glm::vec3& p = primitive.positions[v];
    const glm::vec3 n = v < primitive.normals.size() ? primitive.normals[v] : glm::vec3(0.0f);
    data.bind_vertices.insert(data.bind_vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    if (data.influence_count == 0) continue;
    for (uint32_t k = 0; k < scene::kMaxInfluences; k += 2)
      data.joints_packed.push_back(uint32_t{primitive.joints[v][k]} | (uint32_t{primitive.joints[v][k + 1]} << 16));
    data.weights.insert(data.weights.end(), primitive.weights[v].begin(), primitive.weights[v].end());
  }
  for (const scene::MorphTarget& target : primitive.targets) {
    for (uint32_t v = 0; v < data.vertex_count; ++v) {
      const glm::vec3 dp = v < target.positions.size() ? target.positions[v] : glm::vec3(0.0f);
      const glm::vec3 dn = v < target.normals.size() ? target.normals[v] : glm::vec3(0.0f);
      data.morph_deltas.insert(data.morph_deltas.end(), {dp.x, dp.y, dp.z, dn.x, dn.y, dn.z});
    }
  }
  return data;
}

Result<std::unique_ptr<GpuSkinning>> GpuSkinning::create(Device& device) {
  std::unique_ptr<GpuSkinning> skinning(new GpuSkinning(device));
  const std::string shaders[] = {"skin.comp"};
  auto descriptors = create_reflected_layout(device, shaders);
  if (!descriptors) return descriptors.error();
  skinning->descriptors_ = descriptors.value();
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(shader::SkinningPushConstants)};
  skinning->layout_ = create_pipeline_layout(device, std::span(&skinning->descriptors_.layout, 1), std::span(&push, 1));
  auto shader = load_shader(device, "skin.comp");
  if (!shader) return shader.error();
  skinning->pipeline_ = create_compute_pipeline(device, skinning->layout_, shader.value());
  vkDestroyShaderModule(device.device, shader.value(), nullptr);
  name_object(device, skinning->pipeline_, "skin");
  skinning->empty_ = create_buffer(device, 64, kStaticUsage, false);
  return skinning;
}

GpuSkinning::~GpuSkinning() {
  vkDeviceWaitIdle(device_.device);
  for (MeshBuffers& mesh : meshes_) {
    for (Buffer* b : {&mesh.bind_vertices, &mesh.joints, &mesh.weights, &mesh.morph_deltas})
      if (b->buffer != empty_.buffer) destroy_buffer(device_, *b);
    destroy_buffer(device_, mesh.output);
  }
  destroy_buffer(device_, empty_);
  vkDestroyPipeline(device_.device, pipeline_, nullptr);
  vkDestroyPipelineLayout(device_.device, layout_, nullptr);
  destroy_descriptor_layout(device_, descriptors_);
}

uint32_t GpuSkinning::add_mesh(const SkinnedMeshData& mesh) {
  PENUMBRA_ASSERT(mesh.vertex_count > 0 && mesh.bind_vertices.size() == size_t{mesh.vertex_count} * 6,
                  "GpuSkinning::add_mesh: bind_vertices must hold 6 floats per vertex");
  PENUMBRA_ASSERT(mesh.influence_count == 0 || (mesh.joints_packed.size() == size_t{mesh.vertex_count} * 4 &&
                                                mesh.weights.size() == size_t{mesh.vertex_count} * 8 &&
                                                mesh.joint_count > 0),
                  "GpuSkinning::add_mesh: influences need 4 packed joint words and 8 weights per vertex");
  PENUMBRA_ASSERT(mesh.morph_deltas.size() == size_t{mesh.vertex_count} * 6 * mesh.target_count,
                  "GpuSkinning::add_mesh: morph_deltas must hold 6 floats per vertex per target");
  MeshBuffers buffers;
  buffers.params = {mesh.vertex_count, mesh.influence_count, mesh.target_count, mesh.joint_count};
  buffers.bind_vertices = upload_static(device_, mesh.bind_vertices.data(), mesh.bind_vertices.size() * 4, empty_,
                                        "skin_bind_vertices");
  buffers.joints = upload_static(device_, mesh.joints_packed.data(), mesh.joints_packed.size() * 4, empty_,
                                 "skin_joints");
  buffers.weights = upload_static(device_, mesh.weights.data(), mesh.weights.size() * 4, empty_, "skin_weights");
  buffers.morph_deltas = upload_static(device_, mesh.morph_deltas.data(), mesh.morph_deltas.size() * 4, empty_,
                                       "skin_morph_deltas");
  buffers.output = create_buffer(device_, mesh.bind_vertices.size() * 4,
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 false);
  name_object(device_, buffers.output.buffer, "skinned_vertices");
  meshes_.push_back(std::move(buffers));
  return static_cast<uint32_t>(meshes_.size() - 1);
}

std::vector<fg::BufferHandle> GpuSkinning::add_passes(fg::FrameGraph& graph, fg_vulkan::FrameResources& frame,
                                                      std::span<const SkinGroup> groups) {
  std::vector<SkinJob> jobs;
  for (const SkinGroup& group : groups) jobs.insert(jobs.end(), group.jobs.begin(), group.jobs.end());
  std::vector<fg::BufferHandle> outputs;
  for (size_t i = 0; i < meshes_.size(); ++i) {
    MeshBuffers& mesh = meshes_[i];
    outputs.push_back(graph.import_persistent_buffer("skinned_vertices[" + std::to_string(i) + "]", {mesh.output.size},
                                                     fg_vulkan::physical_handle(mesh.output)));
  }
  if (jobs.empty()) return outputs;

  // Pack this frame's palettes and morph weights, each job's range aligned
  // for use as a descriptor offset. They are host-written before submission
  // (which makes them visible) into the frame's upload ring, so the graph
  // needs no barrier for them and they are not imported.
  const VkDeviceSize alignment = device_.limits.minStorageBufferOffsetAlignment;
  std::vector<Range> ranges;
  VkDeviceSize palette_end = 0, weight_end = 0;
  for (const SkinJob& job : jobs) {
    const MeshBuffers& mesh = meshes_.at(job.mesh);
    PENUMBRA_ASSERT(job.palette.size() == mesh.params.joint_count && job.morph_weights.size() == mesh.params.target_count,
                    "SkinJob for mesh " + std::to_string(job.mesh) + ": palette or morph weight count does not match");
    Range r{align_up(palette_end, alignment), job.palette.size_bytes(), align_up(weight_end, alignment),
            job.morph_weights.size_bytes()};
    palette_end = r.palette_offset + r.palette_bytes;
    weight_end = r.weight_offset + r.weight_bytes;
    ranges.push_back(r);
  }
  // At least 64 and 4 bytes: what a job without joints or targets binds.
  const fg_vulkan::UploadSpan palettes = frame.allocate(std::max<VkDeviceSize>(palette_end + 64, 256));
  const fg_vulkan::UploadSpan weights = frame.allocate(std::max<VkDeviceSize>(weight_end + 4, 256));
  const FrameUploads uploads{palettes.range(), weights.range()};
  // (An empty span may have a null data pointer, which memcpy must not see.)
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (ranges[i].palette_bytes)
      std::memcpy(static_cast<uint8_t*>(palettes.mapped) + ranges[i].palette_offset, jobs[i].palette.data(),
                  ranges[i].palette_bytes);
    if (ranges[i].weight_bytes)
      std::memcpy(static_cast<uint8_t*>(weights.mapped) + ranges[i].weight_offset, jobs[i].morph_weights.data(),
                  ranges[i].weight_bytes);
  }
  DescriptorArena* arena = frame.descriptors();

  // One pass per group (a character), each reading its jobs' ranges of the one upload.
  size_t first = 0;
  for (const SkinGroup& group : groups) {
    const std::vector<Range> group_ranges(ranges.begin() + static_cast<std::ptrdiff_t>(first),
                                          ranges.begin() + static_cast<std::ptrdiff_t>(first + group.jobs.size()));
    add_group_pass(graph, group, group_ranges, uploads, arena, outputs);
    first += group.jobs.size();
  }
  return outputs;
}

void GpuSkinning::add_group_pass(fg::FrameGraph& graph, const SkinGroup& group, const std::vector<Range>& ranges,
                                 const FrameUploads& uploads, DescriptorArena* arena,
                                 std::vector<fg::BufferHandle>& outputs) {
  struct SkinPass { std::vector<std::pair<uint32_t, fg::BufferHandle>> targets; };
  graph.add_pass<SkinPass>(
      group.pass_name,
      [&](fg::PassBuilder& b, SkinPass& d) {
        for (const SkinJob& job : group.jobs) {
          outputs[job.mesh] = b.write(outputs[job.mesh], fg::Use::StorageWrite, fg::Stage::Compute);
          d.targets.emplace_back(job.mesh, outputs[job.mesh]);
        }
      },
      [this, ranges, uploads, arena](const SkinPass& d, fg::PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkCommandBuffer cmd = ctx.cmd();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
        for (size_t i = 0; i < d.targets.size(); ++i) {
          const MeshBuffers& mesh = meshes_.at(d.targets[i].first);
          const Range& r = ranges[i];
          const Buffer& output = ctx.buffer(d.targets[i].second);
          const VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
          const std::array<DescriptorWrite, 7> writes = {
              buffer_descriptor(device_, 0, type, mesh.bind_vertices),
              buffer_descriptor(device_, 1, type, mesh.joints),
              buffer_descriptor(device_, 2, type, mesh.weights),
              buffer_descriptor(device_, 3, type, *uploads.palettes.buffer, uploads.palettes.offset + r.palette_offset,
                                std::max<VkDeviceSize>(r.palette_bytes, 64)),
              buffer_descriptor(device_, 4, type, mesh.morph_deltas),
              buffer_descriptor(device_, 5, type, *uploads.morph_weights.buffer, uploads.morph_weights.offset + r.weight_offset,
                                std::max<VkDeviceSize>(r.weight_bytes, 4)),
              buffer_descriptor(device_, 6, type, output)};
          bind_descriptors(device_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, descriptors_, writes, arena);
          vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(mesh.params), &mesh.params);
          vkCmdDispatch(cmd, (mesh.params.vertex_count + PENUMBRA_SKINNING_GROUP_SIZE - 1) / PENUMBRA_SKINNING_GROUP_SIZE,
                        1, 1);
        }
      });
}


}  // namespace penumbra::render
