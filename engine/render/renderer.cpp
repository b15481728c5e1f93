#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <iterator>

#include "gpu/debug_label.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"
#include "gpu/shader_reflection.h"
#include "gpu/vk_check.h"
#include "render/mesh_outline.h"

namespace penumbra::render {
namespace {

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

std::vector<VkVertexInputAttributeDescription> vertex_attributes(bool with_normal) {
  std::vector<VkVertexInputAttributeDescription> attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
  if (with_normal) attributes.push_back({1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)});
  return attributes;
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create(Device& device, const std::vector<MeshData>& meshes) {
  std::unique_ptr<Renderer> renderer(new Renderer(device));
  if (Status status = renderer->create_pipelines(); !status) return status.error();
  auto debug_view = DebugViewPass::create(device);
  if (!debug_view) return debug_view.error();
  renderer->debug_view_pass_ = std::move(debug_view).value();
  renderer->upload_meshes(meshes);
  return renderer;
}

Renderer::~Renderer() {
  vkDeviceWaitIdle(device_.device);
  debug_view_pass_.destroy(device_);
  for (VkPipeline p : {pipelines_.depth, pipelines_.shadow, pipelines_.shade_shadowed, pipelines_.shade_unshadowed,
                       pipelines_.shade_visibility})
    vkDestroyPipeline(device_.device, p, nullptr);
  vkDestroyPipelineLayout(device_.device, pipelines_.layout, nullptr);
  vkDestroySampler(device_.device, shadow_sampler_, nullptr);
  vkDestroySampler(device_.device, visibility_sampler_, nullptr);
  destroy_descriptor_layout(device_, descriptors_);
  destroy_buffer(device_, vertices_);
  destroy_buffer(device_, indices_);
}

Status Renderer::create_pipelines() {
  // The draw layout every mesh-drawing pipeline shares, as its shaders
  // declare it (gpu/shader_reflection.h): 0 the frame's uniforms, 1 the
  // hard shadow map, 2 the shadow views, 3 the area light's visibility, 4
  // VIR's maps (shadows/hybrid_raster.h).
  const std::string draw_shaders[] = {"depth.vert",           "shade.vert",           "shade_shadowed.frag",
                                      "shade_unshadowed.frag", "shade_visibility.frag", "shadow_view.vert",
                                      "shadow_layered.vert",  "shadow_layered.geom",  "shadow_multiview.vert",
                                      "vir_raster_meshes.vert", "vir_raster_meshes.frag"};
  auto descriptors = create_reflected_layout(device_, draw_shaders);
  if (!descriptors) return descriptors.error();
  descriptors_ = descriptors.value();
  const VkPushConstantRange push{kDrawPushStages, 0, sizeof(shader::DrawPushConstants)};
  pipelines_.layout = create_pipeline_layout(device_, std::span(&descriptors_.layout, 1), std::span(&push, 1));

  // Comparison sampler for the hard shadow test; nearest, the shader filters (3x3 PCF).
  shadow_sampler_ = create_sampler(device_, VK_FILTER_NEAREST, true);
  visibility_sampler_ = create_sampler(device_, VK_FILTER_NEAREST, false);  // fetched one texel per pixel

  auto depth_vert = load_shader(device_, "depth.vert");
  auto shade_vert = load_shader(device_, "shade.vert");
  auto shadowed = load_shader(device_, "shade_shadowed.frag");
  auto unshadowed = load_shader(device_, "shade_unshadowed.frag");
  auto visibility = load_shader(device_, "shade_visibility.frag");
  for (auto* s : {&depth_vert, &shade_vert, &shadowed, &unshadowed, &visibility})
    if (!s->ok()) return s->error();

  GraphicsPipelineInfo depth;
  depth.vertex = depth_vert.value();
  depth.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  depth.vertex_attributes = vertex_attributes(false);
  // No culling: the built-in shapes are closed, and a depth-only pass without
  // culling cannot lose a face to a winding mistake.
  depth.cull_mode = VK_CULL_MODE_NONE;
  depth.depth_test = depth.depth_write = true;
  depth.depth_format = kDepthFormat;
  pipelines_.depth = create_graphics_pipeline(device_, pipelines_.layout, depth);
  name_object(device_, pipelines_.depth, "depth_prepass");

  GraphicsPipelineInfo shadow = depth;
  shadow.depth_bias = true;
  pipelines_.shadow = create_graphics_pipeline(device_, pipelines_.layout, shadow);
  name_object(device_, pipelines_.shadow, "shadow_map");

  GraphicsPipelineInfo shade;
  shade.vertex = shade_vert.value();
  shade.vertex_bindings = depth.vertex_bindings;
  shade.vertex_attributes = vertex_attributes(true);
  shade.cull_mode = VK_CULL_MODE_NONE;
  shade.depth_test = true;
  shade.depth_write = false;  // the prepass wrote depth; shading only tests against it
  shade.color_formats = {kColorFormat};
  shade.depth_format = kDepthFormat;
  shade.fragment = shadowed.value();
  pipelines_.shade_shadowed = create_graphics_pipeline(device_, pipelines_.layout, shade);
  shade.fragment = unshadowed.value();
  pipelines_.shade_unshadowed = create_graphics_pipeline(device_, pipelines_.layout, shade);
  shade.fragment = visibility.value();
  pipelines_.shade_visibility = create_graphics_pipeline(device_, pipelines_.layout, shade);

  for (auto* s : {&depth_vert, &shade_vert, &shadowed, &unshadowed, &visibility})
    vkDestroyShaderModule(device_.device, s->value(), nullptr);
  return Ok{};
}

void Renderer::upload_meshes(const std::vector<MeshData>& meshes) {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (const MeshData& mesh : meshes) {
    // Index-only meshes are drawn from their own skinned-vertex buffer, from vertex 0.
    const int32_t vertex_offset = mesh.vertices.empty() ? 0 : static_cast<int32_t>(vertices.size());
    const auto first = static_cast<uint32_t>(indices.size()), count = static_cast<uint32_t>(mesh.indices.size());
    MeshRange range{first, count, vertex_offset, static_cast<uint32_t>(mesh.vertices.size())};
    range.outlines.triangles[0] = count / 3;
    range.outline_first[0] = first;
    range.axis_areas = axis_projected_areas(mesh);
    meshes_.push_back(range);
    vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
  }
  // The outlines VIR's hybrid rasterizes (render/mesh_outline.h), after every
  // mesh's own indices. Skinned meshes have none: a pose bends their planes.
  static_assert(std::size(kOutlineErrors) <= points::kOutlineLevels, "OutlineLevels holds every outline level");
  for (size_t m = 0; m < meshes.size(); ++m) {
    if (meshes[m].vertices.empty()) continue;  // skinned: drawn from its own vertices, no outline
    const std::vector<MeshOutline> levels = mesh_outlines(meshes[m]);
    MeshRange& range = meshes_[m];
    range.outlines.count = static_cast<uint32_t>(std::min(levels.size(), points::kOutlineLevels));
    for (uint32_t k = 0; k < range.outlines.count; ++k) {
      const MeshOutline& outline = levels[k];
      range.outlines.error[k] = outline.error;
      range.outlines.triangles[k] = static_cast<uint32_t>(outline.indices.size() / 3);
      if (outline.indices.size() >= meshes[m].indices.size()) continue;  // the mesh's own range
      range.outline_first[k] = static_cast<uint32_t>(indices.size());
      indices.insert(indices.end(), outline.indices.begin(), outline.indices.end());
    }
  }
  // (A scene of skinned meshes only has no static vertices; Vulkan buffers cannot be empty.)
  const VkDeviceSize vertex_bytes = std::max<VkDeviceSize>(vertices.size() * sizeof(Vertex), sizeof(Vertex));
  const VkDeviceSize index_bytes = std::max<VkDeviceSize>(indices.size() * sizeof(uint32_t), sizeof(uint32_t));
  vertices.resize(vertex_bytes / sizeof(Vertex));
  indices.resize(index_bytes / sizeof(uint32_t));
  // Storage too: VIR's point generation reads the triangles in a compute
  // shader, through windows of at most maxStorageBufferRange (points/generation/draw_windows.h).
  const VkDeviceSize window = device_.limits.maxStorageBufferRange;
  vertices_ = create_buffer(device_, vertex_bytes,
                            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            false, window);
  indices_ = create_buffer(device_, index_bytes,
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           false, window);
  upload_buffer(device_, vertices_, vertices.data(), vertex_bytes);
  upload_buffer(device_, indices_, indices.data(), index_bytes);
  name_object(device_, vertices_.buffer, "mesh_vertices");
  name_object(device_, indices_.buffer, "mesh_indices");
}

}  // namespace penumbra::render

namespace penumbra::render {



}  // namespace penumbra::render
