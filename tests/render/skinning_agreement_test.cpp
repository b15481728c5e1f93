// CPU skinning (engine/anim) and GPU skinning (skin.comp) agree within 1e-5
// of the model's bounding-box diagonal on every skinned sample model, posed
// mid-clip, under validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "anim/clip.h"
#include "anim/hierarchy.h"
#include "anim/skinning.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "render/gpu_skinning.h"
#include "scene/gltf_loader.h"

namespace penumbra::render {
namespace {

const std::string kShared = std::string(PENUMBRA_SHARED_DIR);

class SkinningAgreementTest : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(SkinningAgreementTest, CpuAndGpuAgree) {
  auto loaded = scene::load_gltf(kShared + "/" + GetParam());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const scene::Asset& asset = loaded.value();
  ASSERT_FALSE(asset.animations.empty());

  std::vector<anim::NodePose> poses;
  const scene::Animation& clip = asset.animations[0];
  anim::sample_animation(asset, 0, 0.5f * (clip.start_time + clip.end_time), poses);
  std::vector<glm::mat4> world;
  anim::compute_world_matrices(anim::make_hierarchy_order(asset), poses, world);

  auto skinning = GpuSkinning::create(device());
  ASSERT_TRUE(skinning.ok()) << skinning.error().message;
  struct Expected { uint32_t mesh; std::vector<glm::vec3> positions; };
  std::vector<Expected> expected;
  std::vector<std::vector<glm::mat4>> palettes;
  std::vector<std::vector<float>> weights;
  std::vector<SkinJob> jobs;
  glm::vec3 lo(1e30f), hi(-1e30f);
  palettes.reserve(asset.nodes.size() * 4);
  weights.reserve(asset.nodes.size() * 4);
  for (size_t n = 0; n < asset.nodes.size(); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.mesh == scene::kNone || node.skin == scene::kNone) continue;
    const scene::Skin& skin = asset.skins[node.skin];
    for (const scene::Primitive& primitive : asset.meshes[node.mesh].primitives) {
      palettes.emplace_back();
      anim::compute_joint_matrices(skin, world, palettes.back());
      weights.push_back(poses[n].weights);
      anim::SkinnedVertices cpu;
      anim::skin_primitive(primitive, palettes.back(), weights.back(), cpu);
      for (const glm::vec3& p : cpu.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      const uint32_t id =
          skinning.value()->add_mesh(make_skinned_mesh_data(primitive, static_cast<uint32_t>(skin.joints.size())));
      expected.push_back({id, cpu.positions});
      jobs.push_back({id, palettes.back(), weights.back()});
    }
  }
  ASSERT_FALSE(jobs.empty()) << "no skinned mesh in " << GetParam();
  {
    fg_vulkan::VulkanBackend backend(device(), {.frames_in_flight = 1});
    fg::FrameGraph graph;
    const std::vector<SkinGroup> groups = {{"skin", jobs}};
    skinning.value()->add_passes(graph, backend.frame_resources(backend.acquire_frame_slot(graph.frame_index())), groups);
    ASSERT_TRUE(graph.compile().ok());
    graph.execute(backend);
    backend.wait_all();
    graph.release_transients(backend);
  }
  const float tolerance = 1e-5f * glm::length(hi - lo);
  float worst = 0.0f;
  for (const Expected& e : expected) {
    const std::vector<uint8_t> bytes = read_buffer(device(), skinning.value()->skinned_vertices(e.mesh));
    std::vector<float> gpu(bytes.size() / 4);
    std::memcpy(gpu.data(), bytes.data(), bytes.size());
    ASSERT_EQ(gpu.size(), e.positions.size() * 6);
    for (size_t v = 0; v < e.positions.size(); ++v)
      worst = std::max(worst, glm::length(glm::vec3(gpu[v * 6], gpu[v * 6 + 1], gpu[v * 6 + 2]) - e.positions[v]));
  }
  std::printf("%s: worst CPU-GPU distance %.3g (tolerance %.3g)\n", GetParam(), worst, tolerance);
  EXPECT_LE(worst, tolerance);
}

INSTANTIATE_TEST_SUITE_P(SkinnedSamples, SkinningAgreementTest,
                         ::testing::Values("gltf-samples/SimpleSkin/glTF/SimpleSkin.gltf",
                                           "gltf-samples/RiggedSimple/glTF-Binary/RiggedSimple.glb",
                                           "gltf-samples/RiggedSimple/glTF/RiggedSimple.gltf",
                                           "gltf-samples/CesiumMan/glTF-Binary/CesiumMan.glb",
                                           "gltf-conformance/must-load/RiggedFigure-2018/RiggedFigure.glb"));

}  // namespace
}  // namespace penumbra::render
