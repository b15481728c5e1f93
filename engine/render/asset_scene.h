#pragma once
// An imported glTF asset as a drawable scene. Static primitives become
// renderer meshes (one per mesh primitive, shared by every node that uses the
// mesh); skinned and morphed primitives are drawn from GpuSkinning's output
// buffers, one per node and primitive, with only their indices in the
// renderer's tables. The instance entity carries the draw list (AssetDraws),
// which the Extract phase turns into the frame packet's DrawItems.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "anim/animation_systems.h"
#include "ecs/ecs.h"
#include "render/components.h"
#include "render/mesh_shapes.h"
#include "scene/asset.h"

namespace penumbra::render {

class GpuSkinning;

struct AssetPrimitiveDraw {
  int node = -1;
  int primitive = -1;
  uint32_t renderer_mesh = 0;     // index range in the Renderer's tables
  int32_t skinned_mesh = -1;      // GpuSkinning mesh id, -1: static vertices in the renderer's buffer
  int skin = -1;                  // skinned: vertices come out in world space (the node's transform is ignored)
  glm::vec4 base_color{1.0f};
  Bounds local_bounds;            // mesh space, widened by the morph targets' extents
  // Skinned only: for each joint that moves any vertex, the bind-pose bounds of
  // the vertices it moves. A skinned vertex is a convex combination of its
  // joints' transforms of it, so the union of these boxes, each transformed by
  // its joint matrix, bounds the skinned primitive conservatively.
  std::vector<std::pair<uint32_t, Bounds>> joint_bounds;
};

// On an asset-instance entity: what to draw of it.
struct AssetDraws {
  std::vector<AssetPrimitiveDraw> primitives;
};

// Meshes for the renderer's table and the draw list, for an instance whose
// skinned/morphed primitives were uploaded by upload_skinned_instance (their
// GpuSkinning ids come from its GpuSkinnedInstance). `first_mesh` is the
// renderer index the first returned mesh will get.
struct AssetMeshes {
  std::vector<MeshData> meshes;  // skinned ones hold indices only
  AssetDraws draws;
};
AssetMeshes build_asset_meshes(ecs::Registry& registry, ecs::Entity instance, uint32_t first_mesh);

// The instance's draws this frame, appended to `draws`, with world bounds.
void append_asset_draws(ecs::Registry& registry, std::vector<DrawItem>& draws);

// A camera for the asset: its first camera node if it has one, else a view
// from the front and above that frames `scene_bounds`.
Camera camera_for_asset(const scene::Asset& asset, const std::vector<glm::mat4>& world, const Bounds& scene_bounds,
                        float aspect);

// The scene's area light: the asset's first one (Penumbra's extras schema,
// docs/CONTENT.md) placed by its node, or, when it has none, a default light
// above the scene's centre, facing down, a tenth of the scene's size across.
// The file's "penumbra_shadow_*" keys set the shadow settings
// (render/shadow_settings_schema.h); an error names the file, key and limit.
struct SceneAreaLight {
  AreaLight light;
  ShadowSettings settings;
  bool from_file = false;
  std::vector<std::string> notes;     // what was substituted, for the log
  std::vector<std::string> warnings;  // what the file has that is not used, naming file and lights
};
Result<SceneAreaLight> area_light_for_asset(const scene::Asset& asset, const std::vector<glm::mat4>& world,
                                            const Bounds& scene_bounds);

// Triangles of every primitive the instance draws, in its current pose, minus
// `origin`: the CPU twin of the skinning pass (anim::world_positions_of_primitive),
// for the ray-traced ground truth. Unskinned primitives are placed in double
// precision, so with the camera as the origin a scene far from the world's
// origin keeps its detail. Appends to both vectors.
void collect_world_triangles(const anim::AssetInstance& instance, std::vector<glm::vec3>& positions,
                             std::vector<uint32_t>& indices, const glm::dvec3& origin = glm::dvec3(0.0));

// Everything a ray tracer needs to reproduce the last frame's area-light
// visibility, relative to the camera like the GPU's own data: triangles,
// the camera (at the origin), the light's rectangle and its samples.
struct RayTracingFrame {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  glm::mat4 view_proj{1.0f};  // camera-relative: world minus camera position in, Vulkan clip out
  glm::vec3 light_center{0.0f}, light_axis_u{1.0f, 0.0f, 0.0f}, light_axis_v{0.0f, 1.0f, 0.0f};
  float light_half_width = 0.0f, light_half_height = 0.0f;
  std::vector<glm::vec3> light_samples;
};
RayTracingFrame ray_tracing_frame(ecs::Registry& registry, ecs::Entity instance, const FramePacket& packet);

// "off", "mvr", "mvr_layered", "mvr_multiview", "pcss" (and the file schema's "none").
Result<ShadowTechnique> parse_shadow_technique(std::string_view name);
std::string_view shadow_technique_name(ShadowTechnique technique);

}  // namespace penumbra::render
