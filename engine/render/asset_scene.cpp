#include "render/asset_scene.h"

#include <algorithm>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "anim/animation_systems.h"
#include "anim/skinning.h"
#include "render/shadow_settings_schema.h"
#include "render/skinning_system.h"
#include "render/view_math.h"

namespace penumbra::render {
namespace {

// Positions of a primitive in draw order: non-indexed primitives get 0..n-1.
std::vector<uint32_t> draw_indices(const scene::Primitive& primitive) {
  if (!primitive.indices.empty()) return primitive.indices;
  std::vector<uint32_t> indices(primitive.positions.size());
  for (uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
  return indices;
}

Bounds include(Bounds b, const glm::vec3& p, bool& first) {
  if (first) {
    first = false;
    return {p, p};
  }
  return {glm::min(b.min, p), glm::max(b.max, p)};
}

// Each vertex's box: its position plus every target's displacement, for
// weights in [0, 1] (what animation tools write; weights outside that range
// could leave the box, which only loosens shadow-map fitting).
std::pair<glm::vec3, glm::vec3> vertex_extent(const scene::Primitive& primitive, size_t v) {
  glm::vec3 lo = primitive.positions[v], hi = lo;
  for (const scene::MorphTarget& target : primitive.targets) {
    if (v >= target.positions.size()) continue;
    lo += glm::min(target.positions[v], glm::vec3(0.0f));
    hi += glm::max(target.positions[v], glm::vec3(0.0f));
  }
  return {lo, hi};
}

Bounds primitive_bounds(const scene::Primitive& primitive) {
  Bounds b;
  bool first = true;
  for (size_t v = 0; v < primitive.positions.size(); ++v) {
    const auto [lo, hi] = vertex_extent(primitive, v);
    b = include(b, lo, first);
    b = include(b, hi, first);
  }
  return b;
}

std::vector<std::pair<uint32_t, Bounds>> joint_bounds(const scene::Primitive& primitive) {
  std::map<uint32_t, std::pair<Bounds, bool>> by_joint;  // bounds, "still empty"
  for (size_t v = 0; v < primitive.positions.size(); ++v) {
    const auto [lo, hi] = vertex_extent(primitive, v);
    for (uint32_t k = 0; k < primitive.influence_count; ++k) {
      if (primitive.weights[v][k] <= 0.0f) continue;
      auto [it, inserted] = by_joint.try_emplace(primitive.joints[v][k], Bounds{}, true);
      it->second.first = include(it->second.first, lo, it->second.second);
      it->second.first = include(it->second.first, hi, it->second.second);
    }
  }
  std::vector<std::pair<uint32_t, Bounds>> result;
  for (const auto& [joint, bounds] : by_joint) result.emplace_back(joint, bounds.first);
  return result;
}

glm::vec4 base_color(const scene::Asset& asset, const scene::Primitive& primitive) {
  if (primitive.material == scene::kNone) return glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);  // glTF's default material is white; a little darker reads better
  return asset.materials.at(static_cast<size_t>(primitive.material)).base_color_factor;
}

glm::vec3 bounds_center(const Bounds& b) { return 0.5f * (b.min + b.max); }

}  // namespace

AssetMeshes build_asset_meshes(ecs::Registry& registry, ecs::Entity instance, uint32_t first_mesh) {
  const scene::Asset& asset = *registry.get<anim::AssetInstance>(instance).asset;
  std::map<std::pair<int, int>, uint32_t> gpu_meshes;  // (node, primitive) -> GpuSkinning id
  if (const auto* gpu = registry.try_get<const GpuSkinnedInstance>(instance))
    for (const SkinnedPrimitiveRef& ref : gpu->primitives) gpu_meshes[{ref.node, ref.primitive}] = ref.gpu_mesh;

  AssetMeshes out;
  std::map<std::pair<int, int>, uint32_t> static_meshes;  // (mesh, primitive) -> renderer mesh, shared by nodes
  for (int n = 0; n < static_cast<int>(asset.nodes.size()); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.mesh == scene::kNone) continue;
    const std::vector<scene::Primitive>& primitives = asset.meshes[static_cast<size_t>(node.mesh)].primitives;
    for (int p = 0; p < static_cast<int>(primitives.size()); ++p) {
      const scene::Primitive& primitive = primitives[static_cast<size_t>(p)];
      // Points and lines cast no shadow and the passes draw triangles only (the
      // importer has already turned strips and fans into lists).
      if (primitive.positions.empty() || primitive.topology != scene::Topology::Triangles) continue;
      AssetPrimitiveDraw draw;
      draw.node = n;
      draw.primitive = p;
      draw.base_color = base_color(asset, primitive);
      draw.local_bounds = primitive_bounds(primitive);
      const auto gpu = gpu_meshes.find({n, p});
      if (gpu != gpu_meshes.end()) {
        draw.skinned_mesh = static_cast<int32_t>(gpu->second);
        draw.skin = node.skin;
        if (node.skin != scene::kNone) draw.joint_bounds = joint_bounds(primitive);
        draw.renderer_mesh = first_mesh + static_cast<uint32_t>(out.meshes.size());
        out.meshes.push_back(MeshData{{}, draw_indices(primitive)});
      } else {
        auto [it, inserted] = static_meshes.try_emplace({node.mesh, p}, 0u);
        if (inserted) {
          it->second = first_mesh + static_cast<uint32_t>(out.meshes.size());
          MeshData mesh;
          mesh.vertices.reserve(primitive.positions.size());
          for (size_t v = 0; v < primitive.positions.size(); ++v)
            mesh.vertices.push_back({primitive.positions[v], primitive.normals[v]});
          mesh.indices = draw_indices(primitive);
          out.meshes.push_back(std::move(mesh));
        }
        draw.renderer_mesh = it->second;
      }
      out.draws.primitives.push_back(std::move(draw));
    }
  }
  return out;
}

void append_asset_draws(ecs::Registry& registry, std::vector<DrawItem>& draws) {
  registry.view<const anim::AssetInstance, const AssetDraws>().each(
      [&](ecs::Entity entity, const anim::AssetInstance& instance, const AssetDraws& asset_draws) {
        const auto* palettes = registry.try_get<const anim::SkinPalettes>(entity);
        for (const AssetPrimitiveDraw& p : asset_draws.primitives) {
          DrawItem item;
          item.mesh = p.renderer_mesh;
          item.skinned_vertices = p.skinned_mesh;
          item.base_color = p.base_color;
          if (p.skin == scene::kNone) {
            item.model = instance.world.at(static_cast<size_t>(p.node));
            item.world_bounds = transform_bounds(p.local_bounds, item.model);
          } else {
            // Skinned vertices are already in world space (glTF ignores the
            // skinned mesh node's own transform).
            item.model = glm::mat4(1.0f);
            PENUMBRA_ASSERT(palettes != nullptr, "append_asset_draws: a skinned draw without SkinPalettes");
            const std::vector<glm::mat4>& palette = palettes->by_skin.at(static_cast<size_t>(p.skin));
            bool first = true;
            for (const auto& [joint, bounds] : p.joint_bounds) {
              const Bounds moved = transform_bounds(bounds, palette.at(joint));
              item.world_bounds = first ? moved : merge_bounds(item.world_bounds, moved);
              first = false;
            }
            if (first) item.world_bounds = p.local_bounds;  // no weights at all: the bind pose
          }
          draws.push_back(item);
        }
      });
}

Camera camera_for_asset(const scene::Asset& asset, const std::vector<glm::mat4>& world, const Bounds& scene_bounds,
                        float aspect) {
  Camera camera;
  camera.aspect = aspect;
  const float radius = std::max(glm::length(scene_bounds.max - scene_bounds.min) * 0.5f, 1e-3f);
  for (size_t n = 0; n < asset.nodes.size(); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.camera == scene::kNone) continue;
    const scene::Camera& source = asset.cameras.at(static_cast<size_t>(node.camera));
    if (!source.perspective) continue;  // orthographic cameras: not yet, frame the scene instead
    const glm::mat4& m = world.at(n);
    camera.position = glm::vec3(m[3]);
    // glTF cameras look down their local -Z.
    const glm::vec3 forward = glm::normalize(glm::vec3(m * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f)));
    camera.target = camera.position + forward * radius;
    camera.up = glm::normalize(glm::vec3(m * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f)));  // its roll
    camera.vertical_fov_radians = source.yfov;
    camera.near_plane = source.znear;
    camera.far_plane = source.zfar > 0.0f ? source.zfar : std::max(1000.0f, radius * 8.0f);
    return camera;
  }
  camera.target = bounds_center(scene_bounds);
  camera.position = camera.target + glm::normalize(glm::vec3(0.0f, 0.5f, 1.0f)) * radius * 2.2f;
  camera.near_plane = radius * 0.01f;
  camera.far_plane = radius * 10.0f;
  return camera;
}

void collect_world_triangles(const anim::AssetInstance& instance, std::vector<glm::vec3>& positions,
                             std::vector<uint32_t>& indices, const glm::dvec3& origin) {
  const scene::Asset& asset = *instance.asset;
  std::vector<glm::vec3> world_positions;
  anim::SkinnedVertices morphed;
  for (int n = 0; n < static_cast<int>(asset.nodes.size()); ++n) {
    const scene::Node& node = asset.nodes[static_cast<size_t>(n)];
    if (node.mesh == scene::kNone) continue;
    const std::vector<scene::Primitive>& primitives = asset.meshes[static_cast<size_t>(node.mesh)].primitives;
    for (int p = 0; p < static_cast<int>(primitives.size()); ++p) {
      const scene::Primitive& primitive = primitives[static_cast<size_t>(p)];
      if (primitive.positions.empty() || primitive.topology != scene::Topology::Triangles) continue;
      const auto base = static_cast<uint32_t>(positions.size());
      if (node.skin != scene::kNone && primitive.influence_count > 0) {
        // Skinned vertices come out in world space (float, as the GPU's do).
        anim::world_positions_of_primitive(asset, n, p, instance.poses, instance.world, world_positions);
        for (const glm::vec3& w : world_positions) positions.push_back(glm::vec3(glm::dvec3(w) - origin));
      } else {
        anim::morph_primitive(primitive, instance.poses[static_cast<size_t>(n)].weights, morphed);
        const glm::dmat4 placed = glm::translate(glm::dmat4(1.0), -origin) * glm::dmat4(instance.world[static_cast<size_t>(n)]);
        for (const glm::vec3& local : morphed.positions)
          positions.push_back(glm::vec3(placed * glm::dvec4(glm::dvec3(local), 1.0)));
      }
      for (uint32_t index : draw_indices(primitive)) indices.push_back(base + index);
    }
  }
}

RayTracingFrame ray_tracing_frame(ecs::Registry& registry, ecs::Entity instance, const FramePacket& packet) {
  RayTracingFrame frame;
  const glm::dvec3 camera(packet.world.camera_position);
  collect_world_triangles(registry.get<anim::AssetInstance>(instance), frame.positions, frame.indices, camera);
  frame.view_proj = packet.uniforms.camera_view_proj;
  const lights::AreaLightShape& shape = packet.area.shape;
  frame.light_center = glm::vec3(glm::dvec3(shape.center) - camera);
  frame.light_axis_u = shape.axis_u();
  frame.light_axis_v = shape.axis_v();
  frame.light_half_width = 0.5f * shape.width;
  frame.light_half_height = 0.5f * shape.height;
  for (const glm::vec3& s : packet.area.samples) frame.light_samples.push_back(glm::vec3(glm::dvec3(s) - camera));
  return frame;
}

Result<ShadowTechnique> parse_shadow_technique(std::string_view name) {
  if (name == "off" || name == "none") return ShadowTechnique::Off;
  if (name == "mvr") return ShadowTechnique::Mvr;
  if (name == "mvr_layered") return ShadowTechnique::MvrLayered;
  if (name == "mvr_multiview") return ShadowTechnique::MvrMultiview;
  if (name == "pcss") return ShadowTechnique::Pcss;
  if (name == "vir") return ShadowTechnique::Vir;
  return Error{"unknown shadow technique \"" + std::string(name) + "\" (off, vir, mvr, mvr_layered, mvr_multiview, pcss)"};
}

std::string_view shadow_technique_name(ShadowTechnique technique) {
  switch (technique) {
    case ShadowTechnique::Off: return "off";
    case ShadowTechnique::Mvr: return "mvr";
    case ShadowTechnique::MvrLayered: return "mvr_layered";
    case ShadowTechnique::MvrMultiview: return "mvr_multiview";
    case ShadowTechnique::Pcss: return "pcss";
    case ShadowTechnique::Vir: return "vir";
  }
  return "?";
}

// A file's area light starts from these and takes its "penumbra_shadow_*"
// keys through the settings table; a key the table refuses fails the scene
// with the file, the node's key and the limit. The group may be written with
// an underscore ("vir_density") for tools that keep dots out of names.
namespace {
// What a light plays with when the file says nothing: the engine's own technique.
ShadowSettings default_light_settings() {
  ShadowSettings settings;
  settings.technique = ShadowTechnique::Vir;
  settings.slope_bias = 1.5f;
  return settings;
}

Result<ShadowSettings> file_light_settings(const scene::Asset& asset, const scene::AreaLight& source) {
  ShadowSettings settings = default_light_settings();
  for (const scene::AreaLight::ShadowSetting& key : source.shadow_settings) {
    std::string name = key.name;
    if (find_shadow_setting(name) == nullptr && name.starts_with("vir_")) name = "vir." + name.substr(4);
    if (Status set = set_shadow_setting(settings, name, key.value); !set) {
      std::string why = set.error().message;  // "views: 0 is outside 1..256": the key names the setting
      if (why.starts_with(name + ": ")) why.erase(0, name.size() + 2);
      return Error{asset.source_name + ": " + key.where + ": " + why};
    }
  }
  return settings;
}
}  // namespace

Result<SceneAreaLight> area_light_for_asset(const scene::Asset& asset, const std::vector<glm::mat4>& world,
                                            const Bounds& scene_bounds) {
  SceneAreaLight result;
  std::vector<std::string> lights;  // every area light's node, in node order
  for (const scene::Node& node : asset.nodes)
    if (node.area_light != scene::kNone)
      lights.push_back("'" + asset.area_lights.at(static_cast<size_t>(node.area_light)).name + "'");
  if (lights.size() > 1) {
    std::string rest;
    for (size_t i = 1; i < lights.size(); ++i) rest += (i > 1 ? ", " : "") + lights[i];
    result.warnings.push_back(asset.source_name + ": " + std::to_string(lights.size()) + " area lights; the first, " +
                              lights[0] + ", lights the scene and casts the shadows, and " + rest +
                              (lights.size() > 2 ? " are" : " is") + " not used (one area light a scene for now)");
  }
  for (size_t n = 0; n < asset.nodes.size(); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.area_light == scene::kNone) continue;
    const scene::AreaLight& source = asset.area_lights.at(static_cast<size_t>(node.area_light));
    const glm::mat4& m = world.at(n);
    const glm::vec3 x(m[0]), y(m[1]), z(m[2]);
    // The node's scale sizes the rectangle; its rotation orients it.
    const glm::mat3 rotation(glm::normalize(x), glm::normalize(y), glm::normalize(z));
    result.light.shape = {glm::vec3(m[3]), glm::normalize(glm::quat_cast(rotation)), source.width * glm::length(x),
                          source.height * glm::length(y)};
    result.light.color = source.color;
    auto settings = file_light_settings(asset, source);
    if (!settings) return settings.error();
    result.settings = settings.value();
    result.from_file = true;
    return result;
  }
  const glm::vec3 centre = bounds_center(scene_bounds);
  const float size = std::max(glm::length(scene_bounds.max - scene_bounds.min), 1e-3f);
  // Facing down: -90 degrees about X takes the light's local -Z to world -Y.
  const glm::quat down = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  result.light.shape = {glm::vec3(centre.x, scene_bounds.max.y + 0.5f * size, centre.z), down, 0.1f * size,
                        0.1f * size};
  result.settings = default_light_settings();
  result.notes.push_back(asset.source_name + ": no area light; added one above the scene, with the engine's default "
                         "shadow settings (VIR)");
  return result;
}

}  // namespace penumbra::render
