// From the ECS to the GPU: SimpleSkin (real file) instantiated and animated by
// the anim systems, skinned by the GPU pass only when its pose changed, and
// the result equal to the hand values at 1.375 s (the two top vertices rotated
// 90 degrees about the joint at y = 1).
#include <gtest/gtest.h>

#include <cstring>

#include "anim/animation_systems.h"
#include "fg/plan_dump.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "render/components.h"
#include "render/skinning_system.h"
#include "render/view_math.h"
#include "scene/gltf_loader.h"

namespace penumbra::render {
namespace {

class SkinningSystemTest : public GpuTest {};

TEST_F(SkinningSystemTest, OnlyChangedPosesAreSkinnedAndTheResultMatchesTheHandValues) {
  auto loaded = scene::load_gltf(std::string(PENUMBRA_SHARED_DIR) + "/gltf-samples/SimpleSkin/glTF/SimpleSkin.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const auto asset = std::make_shared<const scene::Asset>(std::move(loaded).value());

  ecs::Registry registry;
  ecs::Schedule schedule;
  anim::register_animation_systems(schedule);
  const ecs::Entity character = anim::instantiate_asset(registry, asset, 0);
  auto skinning = GpuSkinning::create(device());
  ASSERT_TRUE(skinning.ok()) << skinning.error().message;
  upload_skinned_instance(registry, character, *skinning.value());
  const auto& refs = registry.get<GpuSkinnedInstance>(character).primitives;
  ASSERT_EQ(refs.size(), 1u);
  {
    fg_vulkan::VulkanBackend backend(device(), {.frames_in_flight = 1});
    fg::FrameGraph graph;
    auto render = [&]() {
      graph.reset();
      add_character_skinning(registry, *skinning.value(), graph,
                             backend.frame_resources(backend.acquire_frame_slot(graph.frame_index())));
      EXPECT_TRUE(graph.compile().ok());
      graph.execute(backend);
      backend.wait_all();
      return fg::plan_text(graph).find("] skin_" + registry.get<GpuSkinnedInstance>(character).characters.at(0).name + " (declared") != std::string::npos;
    };
    EXPECT_TRUE(render()) << "the first frame uploads the rest pose";
    EXPECT_FALSE(render()) << "no pose change, no skin pass";
    for (uint64_t f = 0; f < 11; ++f) schedule.run(registry, {f, 0.125 * static_cast<double>(f + 1), 0.125f});
    EXPECT_TRUE(render()) << "the pose changed";

    const std::vector<uint8_t> bytes = read_buffer(device(), skinning.value()->skinned_vertices(refs[0].gpu_mesh));
    std::vector<float> v(bytes.size() / 4);
    std::memcpy(v.data(), bytes.data(), bytes.size());
    // The importer generated flat normals, so vertices are per triangle corner;
    // find the corners that came from accessor vertices 8 and 9.
    const scene::Primitive& prim = asset->meshes[0].primitives[0];
    int checked = 0;
    for (size_t i = 0; i < prim.positions.size(); ++i) {
      const uint32_t source = prim.source_vertex.empty() ? static_cast<uint32_t>(i) : prim.source_vertex[i];
      checked += source == 8 || source == 9;
      if (source == 8) {
        EXPECT_NEAR(v[i * 6], -1.0f, 1e-5f);
        EXPECT_NEAR(v[i * 6 + 1], 0.5f, 1e-5f);
      }
      if (source == 9) {
        EXPECT_NEAR(v[i * 6], -1.0f, 1e-5f);
        EXPECT_NEAR(v[i * 6 + 1], 1.5f, 1e-5f);
      }
    }
    EXPECT_GE(checked, 2) << "vertices 8 and 9 must be among the skinned vertices";
    registry.get<anim::AnimationPlayback>(character).playing = false;
    schedule.run(registry, {11, 1.5, 0.125f});
    EXPECT_FALSE(render()) << "a paused character costs no skinning";
    graph.release_transients(backend);
  }
}

// The culling of hidden characters, on a packet made by hand: a 1 m box
// standing on a 20 m ground under a light 10 m up. Its draws leave the packet
// only when neither the box nor any shadow it can cast is in view.
TEST(CullHiddenCharacters, ACharacterLeavesThePacketOnlyWhenNeitherItNorItsShadowCanBeSeen) {
  auto cull = [](const glm::vec3& eye, const glm::vec3& target) {
    ecs::Registry registry;
    const ecs::Entity frame = registry.create();
    FramePacket packet;
    packet.scene_bounds = {glm::vec3(-10.0f, 0.0f, -10.0f), glm::vec3(10.0f, 2.0f, 10.0f)};
    packet.area_light = true;
    packet.area.shape.center = glm::vec3(0.0f, 10.0f, 0.0f);
    // Facing down: local -Z to world -Y.
    packet.area.shape.orientation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    packet.area.shape.width = packet.area.shape.height = 1.0f;
    packet.world.camera_view_proj = camera_view_projection(eye, target, glm::radians(40.0f), 1.0f, 0.1f, 100.0f);
    DrawItem body;
    body.skinned_vertices = 0;
    body.world_bounds = {glm::vec3(4.0f, 0.0f, 0.0f), glm::vec3(5.0f, 1.0f, 1.0f)};
    DrawItem ground;
    ground.world_bounds = packet.scene_bounds;
    packet.draws = {body, ground};
    registry.add(frame, std::move(packet));
    const ecs::Entity character = registry.create();
    GpuSkinnedInstance gpu;
    gpu.primitives = {{0, 0, 0, 0}};
    gpu.characters = {{"walker", {0}}};
    registry.add(character, std::move(gpu));
    ecs::CommandBuffer commands;
    cull_hidden_characters(registry, commands, {});
    return std::pair{registry.get<GpuSkinnedInstance>(character).characters[0].hidden,
                     registry.get<FramePacket>(frame).draws.size()};
  };
  // Looking at it: drawn.
  EXPECT_EQ(cull({4.5f, 1.5f, 8.0f}, {4.5f, 0.5f, 0.0f}), (std::pair{std::string(), size_t{2}}));
  // Looking at the ground just beyond it, away from the light, where its
  // shadow falls, the box itself out of view: drawn, for its shadow.
  EXPECT_EQ(cull({8.0f, 2.0f, 0.5f}, {7.0f, 0.0f, 0.5f}).second, 2u);
  {  // (that camera sees none of the box: every corner above its top plane)
    const glm::mat4 vp = camera_view_projection({8.0f, 2.0f, 0.5f}, {7.0f, 0.0f, 0.5f}, glm::radians(40.0f), 1.0f,
                                                0.1f, 100.0f);
    for (int c = 0; c < 8; ++c) {
      const glm::vec4 p = vp * glm::vec4((c & 1) ? 5.0f : 4.0f, (c & 2) ? 1.0f : 0.0f, (c & 4) ? 1.0f : 0.0f, 1.0f);
      EXPECT_TRUE(p.y > p.w || p.y < -p.w) << "corner " << c;
    }
  }
  // Looking at the far corner of the ground, on the light's other side: gone.
  const auto [hidden, draws] = cull({-6.0f, 3.0f, -6.0f}, {-8.0f, 0.0f, -8.0f});
  EXPECT_EQ(hidden.rfind("off-screen", 0), 0u) << hidden;
  EXPECT_EQ(draws, 1u) << "the ground stays";
}

}  // namespace
}  // namespace penumbra::render
