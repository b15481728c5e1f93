// penumbra-gltf dump-skinned on the real SimpleSkin file (read in place from
// ../shared): the values worked out by hand from the specification. The two
// top vertices carry joint 1 alone and rotate about it (at y = 1) by the keyed
// angle; at 1.375 s the clip sits between its two 90-degree keys (1.0 and
// 1.5 s), at 2.75 s between two identity keys (the bind pose).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dump_skinned.h"
#include "scene/gltf_loader.h"

namespace penumbra::tools {
namespace {

std::array<float, 3> vertex(const nlohmann::json& flat, size_t v) {
  return {flat[v * 3].get<float>(), flat[v * 3 + 1].get<float>(), flat[v * 3 + 2].get<float>()};
}

void expect_vertex(const nlohmann::json& flat, size_t v, float x, float y, float z) {
  const auto p = vertex(flat, v);
  EXPECT_NEAR(p[0], x, 1e-5) << "vertex " << v;
  EXPECT_NEAR(p[1], y, 1e-5) << "vertex " << v;
  EXPECT_NEAR(p[2], z, 1e-5) << "vertex " << v;
}

TEST(DumpSkinned, SimpleSkinMatchesHandValues) {
  auto asset = scene::load_gltf(std::string(PENUMBRA_SHARED_DIR) + "/gltf-samples/SimpleSkin/glTF/SimpleSkin.gltf");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  auto text = dump_skinned_json(asset.value(), {0, {0.0f, 1.375f, 2.75f, 100.0f}});
  ASSERT_TRUE(text.ok()) << text.error().message;
  const nlohmann::json out = nlohmann::json::parse(text.value());

  ASSERT_EQ(out["times"].size(), 4u);
  EXPECT_FLOAT_EQ(out["times"][3].get<float>(), 5.5f) << "times are clamped to the clip's range";
  ASSERT_EQ(out["primitives"].size(), 1u);
  const nlohmann::json& prim = out["primitives"][0];
  EXPECT_EQ(prim["node"], 0);
  EXPECT_TRUE(prim["skinned"].get<bool>());
  const nlohmann::json& by_time = prim["positions_by_time"];
  ASSERT_EQ(by_time.size(), 4u);
  ASSERT_EQ(by_time[0].size(), 30u) << "10 vertices in POSITION accessor order";

  // t = 0: bind pose, a 1 x 2 strip: vertex 2k at (-0.5, k/2), 2k+1 at (0.5, k/2).
  for (size_t v = 0; v < 10; ++v) expect_vertex(by_time[0], v, v % 2 ? 0.5f : -0.5f, 0.5f * static_cast<float>(v / 2), 0);
  // t = 1.375: 90 degrees about (0, 1): vertex 8 (-0.5, 2) -> relative (-0.5, 1) -> (-1, -0.5) -> (-1, 0.5);
  expect_vertex(by_time[1], 8, -1.0f, 0.5f, 0);
  // vertex 9 (0.5, 2) -> relative (0.5, 1) -> (-1, 0.5) -> (-1, 1.5);
  expect_vertex(by_time[1], 9, -1.0f, 1.5f, 0);
  // vertex 4 (-0.5, 1), weights 0.5 / 0.5: 0.5 (-0.5, 1) + 0.5 (0, 0.5) = (-0.25, 0.75);
  expect_vertex(by_time[1], 4, -0.25f, 0.75f, 0);
  // the bottom row carries joint 0 alone and stays.
  expect_vertex(by_time[1], 0, -0.5f, 0.0f, 0);
  // t = 2.75: between two identity keys: the bind pose again.
  for (size_t v = 0; v < 10; ++v) expect_vertex(by_time[2], v, v % 2 ? 0.5f : -0.5f, 0.5f * static_cast<float>(v / 2), 0);
}

TEST(DumpSkinned, BadAnimationIndexIsAnError) {
  auto asset = scene::load_gltf(std::string(PENUMBRA_SHARED_DIR) + "/gltf-samples/SimpleSkin/glTF/SimpleSkin.gltf");
  ASSERT_TRUE(asset.ok());
  auto text = dump_skinned_json(asset.value(), {3, {0.0f}});
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find("--anim 3"), std::string::npos) << text.error().message;
}

}  // namespace
}  // namespace penumbra::tools

namespace penumbra::tools {
namespace {

// The committed demo content (made by penumbra-contentgen) goes through the
// importer: two skinned characters with clips, and the area light from extras.
TEST(DemoContent, LoadsWithAreaLightSkinsAndClips) {
  auto asset = scene::load_gltf(std::string(PENUMBRA_SOURCE_DIR) + "/content/scene_10k.gltf");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const scene::Asset& a = asset.value();
  EXPECT_TRUE(a.warnings.empty());
  EXPECT_EQ(a.skins.size(), 2u);
  EXPECT_EQ(a.animations.size(), 4u);
  ASSERT_EQ(a.area_lights.size(), 1u);
  EXPECT_GT(a.area_lights[0].width, 0.0f);
  EXPECT_GT(a.area_lights[0].intensity, 0.0f);
  int light_nodes = 0;
  for (const scene::Node& node : a.nodes) light_nodes += node.area_light != scene::kNone;
  EXPECT_EQ(light_nodes, 1);
  auto dump = dump_skinned_json(a, {0, {0.0f, 0.5f}});
  ASSERT_TRUE(dump.ok()) << dump.error().message;
}

}  // namespace
}  // namespace penumbra::tools
