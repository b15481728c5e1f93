#include "render/skinning_system.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <optional>

#include "anim/animation_systems.h"
#include "lights/hash.h"
#include "render/components.h"
#include "render/view_math.h"

namespace penumbra::render {
namespace {

// Characters: one per skin, then one per morphed node without a skin, in
// file order; names made unique across the scene with "#2", "#3", ...
std::vector<SkinnedCharacter> group_characters(const scene::Asset& asset, const std::vector<SkinnedPrimitiveRef>& refs,
                                               std::map<std::string, int>& names_used) {
  std::vector<SkinnedCharacter> characters;
  std::map<std::pair<int, int>, size_t> by_key;  // (skin, node or -1) -> character
  for (size_t i = 0; i < refs.size(); ++i) {
    const SkinnedPrimitiveRef& ref = refs[i];
    const std::pair<int, int> key = ref.skin != scene::kNone ? std::pair{ref.skin, -1} : std::pair{-1, ref.node};
    auto [it, inserted] = by_key.try_emplace(key, characters.size());
    if (inserted) {
      SkinnedCharacter character;
      if (ref.skin != scene::kNone) {
        const std::string& name = asset.skins[static_cast<size_t>(ref.skin)].name;
        character.name = name.empty() ? "skin" + std::to_string(ref.skin) : name;
      } else {
        const std::string& name = asset.nodes[static_cast<size_t>(ref.node)].name;
        character.name = name.empty() ? "node" + std::to_string(ref.node) : name;
      }
      const int seen = ++names_used[character.name];
      if (seen > 1) character.name += "#" + std::to_string(seen);
      characters.push_back(std::move(character));
    }
    characters[it->second].primitives.push_back(i);
  }
  return characters;
}

uint64_t hash_floats(uint64_t h, std::span<const float> values) {
  for (float f : values) {
    uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof(bits));
    h = lights::hash_combine(h, bits);
  }
  return h;
}

// Whether the box is wholly outside one plane of the clip volume of `view_proj`
// (Vulkan depth 0..w).
bool outside_frustum(const Bounds& box, const glm::mat4& view_proj) {
  std::array<glm::vec4, 8> clip;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                           (c & 4) ? box.max.z : box.min.z);
    clip[static_cast<size_t>(c)] = view_proj * glm::vec4(corner, 1.0f);
  }
  auto all = [&](auto outside) { return std::all_of(clip.begin(), clip.end(), outside); };
  return all([](const glm::vec4& p) { return p.x < -p.w; }) || all([](const glm::vec4& p) { return p.x > p.w; }) ||
         all([](const glm::vec4& p) { return p.y < -p.w; }) || all([](const glm::vec4& p) { return p.y > p.w; }) ||
         all([](const glm::vec4& p) { return p.z < 0.0f; }) || all([](const glm::vec4& p) { return p.z > p.w; });
}

// The box that holds every point the character can shadow, or nullopt when
// there is none to give (the character reaches the light's plane). A point p
// in the shadow of corner b from light point l is b + s (b - l), s >= 0; for
// receivers within D of b, s <= D / dist(b, light) <= D / (b's height over the
// light's plane), so the hull of b + S_b (b - l_i) over the light's corners
// l_i holds them all.
std::optional<Bounds> shadow_reach(const Bounds& body, const FramePacket& packet) {
  const Bounds& scene = packet.scene_bounds;
  const float reach = glm::length(scene.max - scene.min);
  Bounds box = body;
  auto add = [&](const glm::vec3& p) {
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  };
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 b((c & 1) ? body.max.x : body.min.x, (c & 2) ? body.max.y : body.min.y,
                      (c & 4) ? body.max.z : body.min.z);
    if (!packet.area_light) {  // the directional light: away from it
      add(b - reach * glm::normalize(glm::vec3(packet.uniforms.light_direction)));
      continue;
    }
    const lights::AreaLightShape& light = packet.area.shape;
    const float height = glm::dot(b - light.center, light.normal());
    if (!(height > 1e-4f * reach)) return std::nullopt;
    const glm::vec3 u = 0.5f * light.width * light.axis_u(), v = 0.5f * light.height * light.axis_v();
    for (const glm::vec3& l : {light.center - u - v, light.center + u - v, light.center - u + v, light.center + u + v})
      add(b + (reach / height) * (b - l));
  }
  // Receivers lie within the scene's bounds.
  box.min = glm::max(box.min, scene.min);
  box.max = glm::min(box.max, scene.max);
  return box;
}

}  // namespace

void upload_skinned_instance(ecs::Registry& registry, ecs::Entity instance, GpuSkinning& skinning) {
  const scene::Asset& asset = *registry.get<anim::AssetInstance>(instance).asset;
  GpuSkinnedInstance gpu;
  for (int n = 0; n < static_cast<int>(asset.nodes.size()); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.mesh == scene::kNone) continue;
    const auto joints = node.skin == scene::kNone ? 0u : static_cast<uint32_t>(asset.skins[node.skin].joints.size());
    const std::vector<scene::Primitive>& primitives = asset.meshes[node.mesh].primitives;
    for (int p = 0; p < static_cast<int>(primitives.size()); ++p) {
      // Morph targets need the pass too (their weights are part of the pose);
      // an unskinned one stays in mesh space and is drawn with the node's matrix.
      if (node.skin == scene::kNone && primitives[p].targets.empty()) continue;
      gpu.primitives.push_back({n, p, node.skin, skinning.add_mesh(make_skinned_mesh_data(primitives[p], joints))});
    }
  }
  std::map<std::string, int> names_used;
  registry.view<const GpuSkinnedInstance>().each([&](ecs::Entity, const GpuSkinnedInstance& other) {
    for (const SkinnedCharacter& c : other.characters) ++names_used[c.name.substr(0, c.name.find('#'))];
  });
  gpu.characters = group_characters(asset, gpu.primitives, names_used);
  registry.add(instance, std::move(gpu));
}

void cull_hidden_characters(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext&) {
  registry.view<FramePacket>().each([&](ecs::Entity, FramePacket& packet) {
    packet.characters.clear();
    registry.view<GpuSkinnedInstance>().each([&](ecs::Entity, GpuSkinnedInstance& gpu) {
      for (SkinnedCharacter& character : gpu.characters) {
        character.hidden.clear();
        std::optional<Bounds> body;
        auto is_mine = [&](const DrawItem& draw) {
          return std::any_of(character.primitives.begin(), character.primitives.end(), [&](size_t i) {
            return draw.skinned_vertices == static_cast<int32_t>(gpu.primitives[i].gpu_mesh);
          });
        };
        for (const DrawItem& draw : packet.draws)
          if (is_mine(draw)) body = body ? merge_bounds(*body, draw.world_bounds) : draw.world_bounds;
        const std::optional<Bounds> reach = body ? shadow_reach(*body, packet) : std::nullopt;
        if (body && reach && outside_frustum(*reach, packet.world.camera_view_proj)) {
          character.hidden = "off-screen: neither the character nor its shadow can reach the view";
          std::erase_if(packet.draws, is_mine);
        }
        const auto index = static_cast<int32_t>(packet.characters.size());
        packet.characters.push_back({character.name, character.hidden});
        for (DrawItem& draw : packet.draws)
          if (is_mine(draw)) draw.character = index;
      }
    });
  });
}

std::vector<fg::BufferHandle> add_character_skinning(ecs::Registry& registry, GpuSkinning& skinning,
                                                     fg::FrameGraph& graph, fg_vulkan::FrameResources& frame) {
  std::vector<SkinGroup> groups;
  registry.view<const anim::AssetInstance, GpuSkinnedInstance>().each(
      [&](ecs::Entity entity, const anim::AssetInstance& instance, GpuSkinnedInstance& gpu) {
        const auto* palettes = registry.try_get<const anim::SkinPalettes>(entity);
        for (SkinnedCharacter& character : gpu.characters) {
          const std::string pass = "skin_" + character.name;
          if (!character.hidden.empty()) {
            graph.skip_pass(pass, character.hidden);
            continue;
          }
          SkinGroup group{pass, {}};
          uint64_t pose = 0x534b494e;
          for (size_t i : character.primitives) {
            const SkinnedPrimitiveRef& ref = gpu.primitives[i];
            std::span<const glm::mat4> palette;
            if (ref.skin != scene::kNone) palette = palettes->by_skin.at(static_cast<size_t>(ref.skin));
            const std::span<const float> weights = instance.poses[static_cast<size_t>(ref.node)].weights;
            pose = hash_floats(pose, {reinterpret_cast<const float*>(palette.data()), palette.size() * 16});
            pose = hash_floats(pose, weights);
            group.jobs.push_back({ref.gpu_mesh, palette, weights});
          }
          if (character.dispatched && pose == character.dispatched_pose) {
            graph.skip_pass(pass, "pose unchanged since its last dispatch (paused or still)");
            continue;
          }
          character.dispatched = true;
          character.dispatched_pose = pose;
          groups.push_back(std::move(group));
        }
      });
  // The spans in the jobs point into the components, which stay put until
  // the passes' setups (inside add_passes) have copied what they need.
  return skinning.add_passes(graph, frame, groups);
}

}  // namespace penumbra::render
