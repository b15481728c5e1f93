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
#include "render/skinning_system.h"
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
  auto skinning = GpuSkinning::create(device(), 1);
  ASSERT_TRUE(skinning.ok()) << skinning.error().message;
  upload_skinned_instance(registry, character, *skinning.value());
  const auto& refs = registry.get<GpuSkinnedInstance>(character).primitives;
  ASSERT_EQ(refs.size(), 1u);
  {
    fg_vulkan::VulkanBackend backend(device(), {.frames_in_flight = 1});
    fg::FrameGraph graph;
    auto render = [&]() {
      graph.reset();
      add_skinning_for_changed_poses(registry, *skinning.value(), graph, 0);
      EXPECT_TRUE(graph.compile().ok());
      graph.execute(backend);
      backend.wait_all();
      return fg::plan_text(graph).find("skin (declared") != std::string::npos;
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

}  // namespace
}  // namespace penumbra::render
